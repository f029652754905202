/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    The part that writes uniform/time follows, in OpenFOAM-12,
        src/OpenFOAM/db/Time/TimeIO.C (Time::writeTimeDict)
    (Copyright (C) 2011-2024 OpenFOAM Foundation).
\*---------------------------------------------------------------------------*/

#include "divergenceGuard.H"
#include "phaseSystem.H"
#include "Time.H"
#include "timeIOdictionary.H"
#include "Residuals.H"
#include "OStringStream.H"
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
            "the divergence guard of cohesiveMultiphaseEuler"
        );
    }

    active_ = dict.lookupOrDefault<bool>("active", true);
    writeLastGood_ = dict.lookupOrDefault<bool>("writeLastGood", true);
    alphaTolerance_ =
        readBounded(dict, "alphaTolerance", 1e-2, bounds::above(0));
    maxNonConverged_ =
        readBoundedLabel(dict, "maxNonConverged", 20, bounds::atLeast(1));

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
    // Not strict: the phase fractions are phaseModels, derived from
    // volScalarField
    const HashTable<const FieldType*> fields
    (
        mesh_.lookupClass<FieldType>()
    );

    for (const word& name : fields.sortedToc())
    {
        const FieldType& f = *fields[name];
        if (f.writeOpt() == IOobject::AUTO_WRITE)
        {
            // From a tmp: the values and boundary conditions, without the
            // old-time levels
            copies.append
            (
                new FieldType
                (
                    IOobject
                    (
                        name,
                        mesh_.time().name(),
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
    lastGoodName_ = runTime.name();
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
        << runTime.name() << endl;

    // What a write at that time would have written: the fields ...
    for (const regIOobject& f : lastGood_)
    {
        f.write();
    }

    // ... and uniform/time, as Time::writeTimeDict with that step's deltaT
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

    return
        "the last good time step " + lastGoodName_ + " is written (complete:"
        " fields and uniform/time; restart from it with startFrom"
        " latestTime)";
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

    // Every rank has reached here (the checks reduce over all of them):
    // wait until each has written its part of the last good time, since
    // the first fatal exit aborts the other ranks (MPI_Abort), mid-write
    returnReduce(true, andOp<bool>());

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
    const phaseSystem& fluid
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
    lastGoodName_(mesh.time().name()),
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

    forAll(fluid_.phases(), phasei)
    {
        const phaseModel& phase = fluid_.phases()[phasei];
        const label celli = firstNonFinite(phase.primitiveField());
        if (returnReduce(celli >= 0, orOp<bool>()))
        {
            fail
            (
                phase.volScalarField::name(),
                celli,
                "is not finite (NaN or Inf)"
            );
        }
    }

    // Within their bounds
    forAll(fluid_.phases(), phasei)
    {
        const phaseModel& phase = fluid_.phases()[phasei];
        const scalarField& alpha = phase.primitiveField();
        const scalar upper = phase.alphaMax() + alphaTolerance_;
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
            fail(phase.volScalarField::name(), bad, what.str());
        }
    }
}


void Foam::divergenceGuard::checkScalar(const word& name, const bool positive)
{
    if (!mesh_.foundObject<volScalarField>(name))
    {
        return;
    }
    const scalarField& f =
        mesh_.lookupObject<volScalarField>(name).primitiveField();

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

    // Non-finite values in the primary fields (after every pressure
    // corrector too: a NaN from the pressure equation shows in p and U
    // first, and the phase fractions are clipped after their solution)
    wordList scalars{"p", "p_rgh"};
    wordList vectors;
    forAll(fluid_.phases(), phasei)
    {
        const phaseModel& phase = fluid_.phases()[phasei];
        scalars.append(phase.volScalarField::name());
        scalars.append(IOobject::groupName("Theta", phase.name()));
        scalars.append(phase.thermo().he().name());
        vectors.append(IOobject::groupName("U", phase.name()));
    }
    for (const word& name : scalars)
    {
        checkScalar(name, false);
    }

    // The thermodynamic state: the next he -> T inversion starts from T
    forAll(fluid_.phases(), phasei)
    {
        const phaseModel& phase = fluid_.phases()[phasei];
        checkScalar(phase.thermo().T().name(), true);
        checkScalar(phase.rho().name(), true);
    }

    for (const word& name : vectors)
    {
        if (!mesh_.foundObject<volVectorField>(name))
        {
            continue;
        }
        const label celli = firstNonFinite
        (
            mesh_.lookupObject<volVectorField>(name).primitiveField()
        );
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
    if (Residuals<scalar>::found(mesh_, stuck))
    {
        const DynamicList<SolverPerformance<scalar>>& sp =
            Residuals<scalar>::field(mesh_, stuck);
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
