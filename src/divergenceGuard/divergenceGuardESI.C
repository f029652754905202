/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Description
    The platform hooks of divergenceGuard on ESI v1912, for the solver
    cohesiveTwoPhaseEulerFoam (twoPhaseEulerFoam's twoPhaseSystem): what a
    write of that solver holds beyond the registered fields (Ur, the
    function objects' state) and v1912's uniform/time.

\*---------------------------------------------------------------------------*/

#include "divergenceGuard.H"
#include "twoPhaseSystem.H"
#include "Time.H"

#ifndef COHESIVEFOAM_ESI
    #error "divergenceGuardESI.C is the ESI v1912 build's (OPENFOAM defined)"
#endif

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const char* const Foam::divergenceGuard::solverName_ =
    "cohesiveTwoPhaseEulerFoam";


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::UPtrList<const Foam::phaseModel> Foam::divergenceGuard::phases() const
{
    UPtrList<const phaseModel> list(2);
    list.set(0, &fluid_.phase1());
    list.set(1, &fluid_.phase2());
    return list;
}


void Foam::divergenceGuard::keepDerived()
{
    // Ur = U1 - U2, which the stock write.H derives at each write time
    // for viewing (no restart reads it): written too, so that the last
    // good time holds exactly the files of a normal write
    lastGood_.append
    (
        new volVectorField
        (
            IOobject
            (
                "Ur",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            fluid_.phase1().U() - fluid_.phase2().U()
        )
    );
}


Foam::string Foam::divergenceGuard::writeTimeState(Time& runTime) const
{
    // uniform/time (as Time::writeTimeDict, with that step's deltaT) ...
    IOdictionary timeDict
    (
        IOobject
        (
            "time",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    timeDict.add("value", runTime.timeName(lastGoodValue_, 17));
    timeDict.add("name", string(runTime.timeName()));
    timeDict.add("index", lastGoodIndex_);
    timeDict.add("deltaT", lastGoodDeltaT_);
    timeDict.add("deltaT0", lastGoodDeltaT0_);
    timeDict.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        IOstream::UNCOMPRESSED,
        true
    );

    // ... and the function objects' state, which is that of the end of the
    // last good step (they execute between time steps), at the 16 digits
    // of v1912's functionObjectList::execute(), which writes it at a write
    // time: the same file as a normal write
    IOdictionary& state =
        const_cast<IOdictionary&>(runTime.functionObjects().stateDict());
    const unsigned int oldPrecision = IOstream::defaultPrecision(16);
    state.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        runTime.writeCompression(),
        true
    );
    IOstream::defaultPrecision(oldPrecision);

    return ", uniform/time and the function objects' state";
}


// ************************************************************************* //
