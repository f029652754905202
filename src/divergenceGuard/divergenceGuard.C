/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "divergenceGuard.H"
#include "restartStateWriter.H"
#ifdef COHESIVEFOAM_ESI
    #include "twoPhaseSystem.H"
#else
    #include "phaseSystem.H"
#endif
#include "Time.H"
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
            string("the divergence guard of ") + solverName_
        );
    }

    active_ = strictEntries::readSwitch(dict, "active", true);
    writeLastGood_ = strictEntries::readSwitch(dict, "writeLastGood", true);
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
            // old-time levels (the copy constructor would copy those too)
            copies.append
            (
                new FieldType
                (
                    IOobject
                    (
                        name,
                        compat::timeName(mesh_.time()),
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
    lastGoodName_ = compat::timeName(runTime);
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

        keepDerived();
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
        << compat::timeName(runTime) << endl;

    // What a write at that time would have written: the fields, ...
    for (const regIOobject& f : lastGood_)
    {
        f.write();
    }

    // ... the statistics objects' state fields and snapshots (written by
    // each object after its sample of a write time, not by the case's
    // write; their state in memory is the last good step's), in the run's
    // order of the objects, which is the order of a normal write ...
    label nStateWriters = 0;
    const functionObjectList& functions = runTime.functionObjects();
    forAll(functions, i)
    {
        const word handle
        (
            functionObjects::restartStateWriter::objectName
            (
                functions[i].name()
            )
        );
        const regIOobject* writer =
            compat::findObject<regIOobject>(mesh_, handle);
        if (writer && writer->write())
        {
            ++nStateWriters;
        }
    }

    // ... and the time's state
    const string timeState(writeTimeState(runTime));

    const string statistics
    (
        nStateWriters == 0
      ? ""
      : ", with the state of " + Foam::name(nStateWriters)
      + " statistics objects"
    );

    return
        "the last good time step " + lastGoodName_ + " is written (complete:"
        " fields" + timeState + statistics + "; restart from it with"
        " startFrom latestTime)";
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

    #ifdef COHESIVEFOAM_FOUNDATION
    // Every rank has reached here (the checks reduce over all of them):
    // wait until each has written its part of the last good time, since
    // the first fatal exit aborts the other ranks (MPI_Abort), mid-write
    returnReduce(true, andOp<bool>());
    #endif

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
    const fluidSystem& fluid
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
    lastGoodName_(compat::timeName(mesh.time())),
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

    const UPtrList<const phaseModel> phases(this->phases());

    forAll(phases, phasei)
    {
        const phaseModel& phase = phases[phasei];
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
    forAll(phases, phasei)
    {
        const phaseModel& phase = phases[phasei];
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
    const volScalarField* fPtr =
        compat::findObject<volScalarField>(mesh_, name);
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

    const UPtrList<const phaseModel> phases(this->phases());

    // Non-finite values in the primary fields.  Called after every pressure
    // corrector too: the phase fractions are clipped to [0, 1] after their
    // solution (max(NaN, 0) is 0), so a NaN from the pressure equation shows
    // in p and U first, and PIMPLE's next convergence check would otherwise
    // fail on reading 'nan' back from the solver performance
    wordList scalars{"p", "p_rgh"};
    wordList vectors;
    forAll(phases, phasei)
    {
        const phaseModel& phase = phases[phasei];
        scalars.append(phase.volScalarField::name());
        scalars.append(IOobject::groupName("Theta", phase.name()));
        #ifdef COHESIVEFOAM_FOUNDATION
        scalars.append(phase.thermo().he().name());
        #endif
        vectors.append(IOobject::groupName("U", phase.name()));
    }
    #ifdef COHESIVEFOAM_ESI
    // v1912's order (the first broken field is the one named): the
    // energies after all the phase fractions and granular temperatures
    forAll(phases, phasei)
    {
        scalars.append(phases[phasei].thermo().he().name());
    }
    #endif

    for (const word& name : scalars)
    {
        checkScalar(name, false);
    }

    // The thermodynamic state: the next he -> T inversion starts from T
    // and aborts on a negative one
    forAll(phases, phasei)
    {
        const phaseModel& phase = phases[phasei];
        checkScalar(phase.thermo().T().name(), true);
        checkScalar(phase.rho().name(), true);
    }

    for (const word& name : vectors)
    {
        const volVectorField* fPtr =
            compat::findObject<volVectorField>(mesh_, name);
        if (!fPtr)
        {
            continue;
        }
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
    const word stuck("p_rgh");
    const bool converged = compat::lastSolveConverged(mesh_, stuck);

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
