/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
\*---------------------------------------------------------------------------*/

#include "divergenceGuard.H"
#include "twoPhaseSystem.H"
#include "Time.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::divergenceGuard::read()
{
    const dictionary dict
    (
        mesh_.time().controlDict().subOrEmptyDict("divergenceGuard")
    );

    active_ = dict.getOrDefault<bool>("active", true);
    alphaTolerance_ = dict.getOrDefault<scalar>("alphaTolerance", 1e-2);
    maxNonConverged_ = dict.getOrDefault<label>("maxNonConverged", 20);

    if (alphaTolerance_ <= 0 || maxNonConverged_ <= 0)
    {
        FatalIOErrorInFunction(mesh_.time().controlDict())
            << "divergenceGuard: alphaTolerance (= " << alphaTolerance_
            << ") must be > 0 and maxNonConverged (= " << maxNonConverged_
            << ") > 0 in " << mesh_.time().controlDict().name()
            << exit(FatalIOError);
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
void Foam::divergenceGuard::snapshotOldTime
(
    const wordList& names,
    PtrList<regIOobject>& snapshots
) const
{
    for (const word& name : names)
    {
        const FieldType* fPtr = mesh_.findObject<FieldType>(name);
        if (fPtr && fPtr->nOldTimes())
        {
            snapshots.append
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
                    fPtr->oldTime()
                )
            );
        }
    }
}


bool Foam::divergenceGuard::writeLastGood()
{
    Time& runTime = const_cast<Time&>(mesh_.time());
    const label indexPrev = runTime.timeIndex() - 1;

    if (indexPrev <= runTime.startTimeIndex())
    {
        // The last good state is the start time, which is on disk already:
        // leave the user's files alone
        runTime.setTime(runTime.startTime(), runTime.startTimeIndex());
        return false;
    }

    wordList scalars{"p", "p_rgh"};
    wordList vectors;
    wordList faceScalars;
    for (const phaseModel* phasePtr : {&fluid_.phase1(), &fluid_.phase2()})
    {
        const word& phaseName = phasePtr->name();
        scalars.append(IOobject::groupName("alpha", phaseName));
        scalars.append(IOobject::groupName("Theta", phaseName));
        scalars.append(IOobject::groupName("T", phaseName));
        vectors.append(IOobject::groupName("U", phaseName));
        faceScalars.append(IOobject::groupName("phi", phaseName));
    }

    // Copy the old-time levels before the time changes: setting the time
    // back would make the fields shift their levels
    PtrList<regIOobject> snapshots;
    snapshotOldTime<volScalarField>(scalars, snapshots);
    snapshotOldTime<volVectorField>(vectors, snapshots);
    snapshotOldTime<surfaceScalarField>(faceScalars, snapshots);

    runTime.setTime(runTime.value() - runTime.deltaTValue(), indexPrev);

    Info<< "divergenceGuard: writing the last good time step "
        << runTime.timeName() << endl;

    for (regIOobject& f : snapshots)
    {
        f.instance() = runTime.timeName();
        f.write();
    }

    return true;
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

    const bool written = writeLastGood();

    FatalErrorInFunction
        << "Divergence: " << field << ' ' << what.c_str() << " at time " << t
        << "; the last good time step " << mesh_.time().timeName()
        << (written ? " is written" : " is the start time (on disk)")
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
    nNonConverged_(0)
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

    for (const word& name : scalars)
    {
        const auto* fPtr = mesh_.findObject<volScalarField>(name);
        if (!fPtr) continue;
        const label celli = firstNonFinite(fPtr->primitiveField());
        if (returnReduce(celli >= 0, orOp<bool>()))
        {
            fail(name, celli, "is not finite (NaN or Inf)");
        }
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
}


// ************************************************************************* //
