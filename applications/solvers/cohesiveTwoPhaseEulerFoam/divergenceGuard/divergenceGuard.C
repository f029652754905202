/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "divergenceGuard.H"
#include "twoPhaseSystem.H"
#include "Time.H"
#include "strictEntries.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::divergenceGuard::read()
{
    using namespace strictEntries;

    const dictionary& control = mesh_.time().controlDict();
    const dictionary dict(control.subOrEmptyDict("divergenceGuard"));
    if (control.isDict("divergenceGuard"))
    {
        checkKnownEntries
        (
            control.subDict("divergenceGuard"),
            {"active", "alphaTolerance", "maxNonConverged", "writeLastGood"},
            "the divergence guard of cohesiveTwoPhaseEulerFoam"
        );
    }

    active_ = dict.getOrDefault<bool>("active", true);
    writeLastGood_ = dict.getOrDefault<bool>("writeLastGood", true);
    alphaTolerance_ =
        readBounded(dict, "alphaTolerance", 1e-2, bounds::above(0));
    maxNonConverged_ = dict.getOrDefault<label>("maxNonConverged", 20);
    checkRange
    (
        dict, "maxNonConverged", maxNonConverged_, bounds::atLeast(1)
    );

    if (!writeLastGood_)
    {
        lastGood_.clear();
    }
}


template<class Type>
Foam::label Foam::divergenceGuard::firstNonFinite(const Field<Type>& f)
{
    forAll(f, i)
    {
        for (direction c = 0; c < pTraits<Type>::nComponents; ++c)
        {
            if (!std::isfinite(component(f[i], c)))
            {
                return i;
            }
        }
    }
    return -1;
}


template<class FieldType>
void Foam::divergenceGuard::copyWritten(PtrList<regIOobject>& copies) const
{
    for (const word& name : mesh_.sortedNames<FieldType>())
    {
        const FieldType& f = mesh_.lookupObject<FieldType>(name);
        if (f.writeOpt() == IOobject::AUTO_WRITE)
        {
            // From a tmp: the values and boundary conditions, without the
            // old-time levels (the copy constructor would copy those too)
            copies.append
            (
                new FieldType
                (
                    IOobject
                    (
                        name,
                        mesh_.time().timeName(),
                        mesh_,
                        IOobject::NO_READ,
                        IOobject::NO_WRITE,
                        false
                    ),
                    tmp<FieldType>(f)
                )
            );
        }
    }
}


void Foam::divergenceGuard::keep()
{
    const Time& runTime = mesh_.time();

    lastGoodValue_ = runTime.value();
    lastGoodIndex_ = runTime.timeIndex();
    lastGoodName_ = runTime.timeName();
    lastGoodDeltaT_ = runTime.deltaTValue();
    lastGoodDeltaT0_ = runTime.deltaT0Value();
    lastGoodOnDisk_ = runTime.writeTime();

    lastGood_.clear();
    if (writeLastGood_ && !lastGoodOnDisk_)
    {
        // Every field a write would write now, with its boundary conditions
        copyWritten<volScalarField>(lastGood_);
        copyWritten<volVectorField>(lastGood_);
        copyWritten<volSymmTensorField>(lastGood_);
        copyWritten<volTensorField>(lastGood_);
        copyWritten<surfaceScalarField>(lastGood_);
        copyWritten<surfaceVectorField>(lastGood_);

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
                    runTime.timeName(),
                    mesh_,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                fluid_.phase1().U() - fluid_.phase2().U()
            )
        );
    }
}


Foam::string Foam::divergenceGuard::writeLastGood()
{
    Time& runTime = const_cast<Time&>(mesh_.time());

    if (lastGoodIndex_ <= runTime.startTimeIndex())
    {
        // Leave the user's files alone
        return
            "the last good time step "
          + runTime.timeName(runTime.startTime().value())
          + " is the start time (on disk)";
    }

    if (lastGoodOnDisk_)
    {
        return
            "the last good time step " + lastGoodName_
          + " was written by the run (complete, on disk)";
    }

    if (!writeLastGood_)
    {
        return
            "the last good time step " + lastGoodName_ + " is not written"
            " (writeLastGood off): restart from the last time on disk";
    }

    runTime.setTime(lastGoodValue_, lastGoodIndex_);

    Info<< "divergenceGuard: writing the last good time step "
        << runTime.timeName() << endl;

    // What a write at that time would have written: the fields, ...
    for (const regIOobject& f : lastGood_)
    {
        f.write();
    }

    // ... uniform/time (as Time::writeTimeDict, with that step's deltaT) ...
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
    // last good step (they execute between time steps)
    IOdictionary& state =
        const_cast<IOdictionary&>(runTime.functionObjects().stateDict());
    state.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        runTime.writeCompression(),
        true
    );

    return
        "the last good time step " + lastGoodName_ + " is written (complete:"
        " fields, uniform/time and the function objects' state; restart"
        " from it with startFrom latestTime)";
}


void Foam::divergenceGuard::fail
(
    const word& field,
    const label celli,
    const std::string& what
)
{
    // Every rank reports its own first bad cell
    const scalar t = mesh_.time().value();
    if (celli >= 0)
    {
        Pout<< "divergenceGuard: field " << field << ' ' << what.c_str()
            << " in cell " << celli << " at " << mesh_.C()[celli]
            << " at time " << t << " (time step "
            << mesh_.time().timeIndex() << ')' << endl;
    }

    const string lastGood(writeLastGood());

    FatalErrorInFunction
        << "Divergence: " << field << ' ' << what.c_str() << " at time " << t
        << "; " << lastGood.c_str()
        << ".  Reduce the time step (maxCo, maxTensionCo, maxDeltaT) or"
        << " check the case."
        << exit(FatalError);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::divergenceGuard::divergenceGuard
(
    const fvMesh& mesh,
    const twoPhaseSystem& fluid
)
:
    mesh_(mesh),
    fluid_(fluid),
    active_(true),
    alphaTolerance_(1e-2),
    maxNonConverged_(20),
    writeLastGood_(true),
    nNonConverged_(0),
    lastGood_(),
    lastGoodValue_(mesh.time().value()),
    lastGoodIndex_(mesh.time().timeIndex()),
    lastGoodName_(mesh.time().timeName()),
    lastGoodDeltaT_(mesh.time().deltaTValue()),
    lastGoodDeltaT0_(mesh.time().deltaT0Value()),
    lastGoodOnDisk_(true)
{
    read();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::divergenceGuard::checkPhaseFractions()
{
    if (!active_)
    {
        return;
    }

    for (const phaseModel* phasePtr : {&fluid_.phase1(), &fluid_.phase2()})
    {
        const label celli = firstNonFinite(phasePtr->primitiveField());
        if (returnReduce(celli >= 0, orOp<bool>()))
        {
            fail
            (
                IOobject::groupName("alpha", phasePtr->name()),
                celli,
                "is not finite (NaN or Inf)"
            );
        }
    }

    // Within their bounds
    for (const phaseModel* phasePtr : {&fluid_.phase1(), &fluid_.phase2()})
    {
        const scalarField& alpha = phasePtr->primitiveField();
        const scalar upper = phasePtr->alphaMax() + alphaTolerance_;
        const scalar lower = -alphaTolerance_;

        label bad = -1;
        scalar value = 0;
        forAll(alpha, celli)
        {
            if (alpha[celli] < lower || alpha[celli] > upper)
            {
                bad = celli;
                value = alpha[celli];
                break;
            }
        }
        if (returnReduce(bad >= 0, orOp<bool>()))
        {
            OStringStream what;
            what<< "= " << value << " is outside [" << lower << ", "
                << upper << "] (alphaMax + alphaTolerance)";
            fail
            (
                IOobject::groupName("alpha", phasePtr->name()),
                bad,
                what.str()
            );
        }
    }

}


void Foam::divergenceGuard::checkScalar(const word& name, const bool positive)
{
    const auto* fPtr = mesh_.findObject<volScalarField>(name);
    if (!fPtr)
    {
        return;
    }
    const scalarField& f = fPtr->primitiveField();

    const label celli = firstNonFinite(f);
    if (returnReduce(celli >= 0, orOp<bool>()))
    {
        fail(name, celli, "is not finite (NaN or Inf)");
    }

    if (positive)
    {
        label bad = -1;
        forAll(f, i)
        {
            if (f[i] <= 0)
            {
                bad = i;
                break;
            }
        }
        if (returnReduce(bad >= 0, orOp<bool>()))
        {
            OStringStream what;
            what<< "= " << (bad >= 0 ? f[bad] : scalar(0))
                << " is not > 0 (a non-physical thermodynamic state)";
            fail(name, bad, what.str());
        }
    }
}


void Foam::divergenceGuard::checkFinite()
{
    if (!active_)
    {
        return;
    }

    // Non-finite values in the primary fields.  Called after every pressure
    // corrector too: the phase fractions are clipped to [0, 1] after their
    // solution (max(NaN, 0) is 0), so a NaN from the pressure equation shows
    // in p and U first, and PIMPLE's next convergence check would otherwise
    // fail on reading 'nan' back from the solver performance
    wordList scalars{"p", "p_rgh"};
    wordList vectors;
    for (const phaseModel* phasePtr : {&fluid_.phase1(), &fluid_.phase2()})
    {
        scalars.append(IOobject::groupName("alpha", phasePtr->name()));
        scalars.append(IOobject::groupName("Theta", phasePtr->name()));
        vectors.append(IOobject::groupName("U", phasePtr->name()));
    }

    for (const phaseModel* phasePtr : {&fluid_.phase1(), &fluid_.phase2()})
    {
        scalars.append(phasePtr->thermo().he().name());
    }
    for (const word& name : scalars)
    {
        checkScalar(name, false);
    }

    // The thermodynamic state: the next he -> T inversion starts from T
    // and aborts on a negative one
    for (const phaseModel* phasePtr : {&fluid_.phase1(), &fluid_.phase2()})
    {
        checkScalar(phasePtr->thermo().T().name(), true);
        checkScalar(phasePtr->thermo().rho()().name(), true);
    }
    for (const word& name : vectors)
    {
        const auto* fPtr = mesh_.findObject<volVectorField>(name);
        if (!fPtr) continue;
        const label celli = firstNonFinite(fPtr->primitiveField());
        if (returnReduce(celli >= 0, orOp<bool>()))
        {
            fail(name, celli, "is not finite (NaN or Inf)");
        }
    }
}


void Foam::divergenceGuard::check()
{
    read();
    if (!active_)
    {
        return;
    }

    checkFinite();
    checkPhaseFractions();

    // The pressure solver converging (p_rgh: the equation that fails
    // first when a two-fluid run diverges)
    bool converged = true;
    const word stuck("p_rgh");
    const dictionary& perf = mesh_.data::solverPerformanceDict();
    if (perf.found(stuck))
    {
        const List<SolverPerformance<scalar>> sp(perf.lookup(stuck));
        converged = sp.empty() || sp.last().converged();
    }

    nNonConverged_ = converged ? 0 : nNonConverged_ + 1;
    if (nNonConverged_ >= maxNonConverged_)
    {
        fail
        (
            stuck,
            -1,
            "did not converge on " + Foam::name(nNonConverged_)
          + " consecutive time steps"
        );
    }

    keep();
}


// ************************************************************************* //
