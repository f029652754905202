/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    The part that writes uniform/time follows, in OpenFOAM-12,
        src/OpenFOAM/db/Time/TimeIO.C (Time::writeTimeDict)
    (Copyright (C) 2011-2024 OpenFOAM Foundation).
-------------------------------------------------------------------------------
Description
    The platform hooks of divergenceGuard on the Foundation's OpenFOAM-12,
    for the solver module cohesiveMultiphaseEuler (multiphaseEuler's
    phaseSystem): its phases and OpenFOAM-12's uniform/time.  A write of
    the module holds the registered fields and uniform/time only.

\*---------------------------------------------------------------------------*/

#include "divergenceGuard.H"
#include "phaseSystem.H"
#include "Time.H"
#include "timeIOdictionary.H"

#ifndef COHESIVEFOAM_FOUNDATION
    #error "divergenceGuardFoundation.C is the OpenFOAM-12 build's"
#endif

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const char* const Foam::divergenceGuard::solverName_ =
    "cohesiveMultiphaseEuler";


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::UPtrList<const Foam::phaseModel> Foam::divergenceGuard::phases() const
{
    UPtrList<const phaseModel> list(fluid_.phases().size());
    forAll(fluid_.phases(), phasei)
    {
        list.set(phasei, &fluid_.phases()[phasei]);
    }
    return list;
}


void Foam::divergenceGuard::keepDerived()
{
    // Nothing: the module derives no field at a write
}


Foam::string Foam::divergenceGuard::writeTimeState(Time& runTime) const
{
    // uniform/time, as Time::writeTimeDict with that step's deltaT
    timeIOdictionary timeDict
    (
        IOobject
        (
            "time",
            runTime.name(),
            "uniform",
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    timeDict.add
    (
        "beginTime", runTime.timeToUserTime(runTime.beginTime().value())
    );
    timeDict.add
    (
        "value",
        // Time's maxPrecision_ (protected): the digits of a normal write
        runTime.timeName
        (
            runTime.timeToUserTime(lastGoodValue_), 3 - log10(small)
        )
    );
    timeDict.add("name", string(runTime.name()));
    timeDict.add("index", lastGoodIndex_);
    timeDict.add("deltaT", runTime.timeToUserTime(lastGoodDeltaT_));
    timeDict.add("deltaT0", runTime.timeToUserTime(lastGoodDeltaT0_));
    timeDict.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        IOstream::UNCOMPRESSED,
        true
    );

    return " and uniform/time";
}


// ************************************************************************* //
