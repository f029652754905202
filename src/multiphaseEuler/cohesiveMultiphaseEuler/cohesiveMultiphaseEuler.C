/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    prePredictor() follows, in OpenFOAM-12,
        applications/modules/multiphaseEuler/multiphaseEuler.C
    (Copyright (C) 2022-2024 OpenFOAM Foundation); maxDeltaT() follows
        applications/modules/fluidSolver/fluidSolver.C
    for the names of the stock limits.
\*---------------------------------------------------------------------------*/

#include "cohesiveMultiphaseEuler.H"
#include "cohesiveKineticTheoryModel.H"
#include "phaseCompressibleMomentumTransportModel.H"
#include "fvcSurfaceIntegrate.H"
#include "surfaceInterpolate.H"
#include "strictEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solvers
{
    defineTypeNameAndDebug(cohesiveMultiphaseEuler, 0);
    addToRunTimeSelectionTable(solver, cohesiveMultiphaseEuler, fvMesh);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::solvers::cohesiveMultiphaseEuler::readTimeControls()
{
    using namespace strictEntries;

    const dictionary& controls = runTime.controlDict();

    maxTensionCo_ =
        readBounded(controls, "maxTensionCo", 0.5, bounds::above(0));

    // The ranges of the stock controls: a zero or negative value would
    // stall the run, run it backwards or divide by zero
    checkRange
    (
        controls, "deltaT", controls.lookup<scalar>("deltaT"),
        bounds::above(0)
    );
    for (const word key : {"maxCo", "maxDeltaT"})
    {
        if (controls.found(key))
        {
            checkRange
            (
                controls, key, controls.lookup<scalar>(key), bounds::above(0)
            );
        }
    }
    const word writeControl
    (
        controls.lookupOrDefault<word>("writeControl", "timeStep")
    );
    if (writeControl != "writeNow" && writeControl != "none")
    {
        checkRange
        (
            controls, "writeInterval", controls.lookup<scalar>("writeInterval"),
            bounds::above(0)
        );
    }

    // v1912's phase-fraction Courant number limit: OpenFOAM-12's maxCo is
    // already the largest of the mixture's and each moving phase's
    if (controls.found("maxAlphaCo"))
    {
        FatalIOErrorInFunction(controls)
            << "Entry 'maxAlphaCo' in " << controls.name() << " is not used"
            << " by cohesiveMultiphaseEuler: OpenFOAM-12's maxCo limits the"
            << " Courant number of each moving phase's flux (remove it, or"
            << " set maxCo)" << exit(FatalIOError);
    }
}


Foam::scalar Foam::solvers::cohesiveMultiphaseEuler::tensionCoNum
(
    scalar& minPPrimef
) const
{
    // Per cell the largest speed sqrt(-pPrimef/rho_f) of its faces (a
    // scatter to owner and neighbour: no field operation takes a maximum
    // over a cell's faces); non-coupled patches carry no phase pressure
    scalarField cellSpeed(mesh.nCells(), 0);
    minPPrimef = 0;

    forAll(movingPhases, movingPhasei)
    {
        const phaseModel& phase = movingPhases[movingPhasei];
        const surfaceScalarField pPrimef(phase.pPrimef());
        minPPrimef = min(minPPrimef, gMin(pPrimef.primitiveField()));

        const surfaceScalarField speed
        (
            sqrt
            (
                max(-pPrimef, dimensionedScalar(pPrimef.dimensions(), 0))
               /fvc::interpolate(phase.rho())
            )
        );

        const labelUList& owner = mesh.owner();
        const labelUList& neighbour = mesh.neighbour();
        forAll(owner, facei)
        {
            const scalar s = speed[facei];
            cellSpeed[owner[facei]] = max(cellSpeed[owner[facei]], s);
            cellSpeed[neighbour[facei]] = max(cellSpeed[neighbour[facei]], s);
        }
        forAll(speed.boundaryField(), patchi)
        {
            const fvsPatchScalarField& ps = speed.boundaryField()[patchi];
            if (ps.coupled())
            {
                minPPrimef =
                    min(minPPrimef, min(pPrimef.boundaryField()[patchi]));
                const labelUList& cells = mesh.boundary()[patchi].faceCells();
                forAll(cells, i)
                {
                    cellSpeed[cells[i]] = max(cellSpeed[cells[i]], ps[i]);
                }
            }
        }
    }
    reduce(minPPrimef, minOp<scalar>());

    // v1912's 1/|d| of a cell: half the sum of its face areas over its
    // volume (2/dx on a square 2D cell)
    const scalarField cellInvDelta
    (
        0.5*fvc::surfaceSum(mesh.magSf())().primitiveField()
       /mesh.V().primitiveField()
    );

    return gMax(cellSpeed*cellInvDelta)*runTime.deltaTValue();
}


void Foam::solvers::cohesiveMultiphaseEuler::readPhasePressureForms()
{
    typedef RASModels::cohesiveKineticTheoryModel model;

    forAll(cohesiveModels_, i)
    {
        if (!cohesiveModels_[i])
        {
            continue;
        }
        const phaseModel& phase = movingPhases[i];
        const dictionary& dict =
            mesh.solution().solverDict(phase.volScalarField::name());

        phasePressureForms_[i] = strictEntries::readChoice
        (
            dict, "implicitPhasePressureForm", model::phasePressureFormNames,
            model::phasePressureForm::multiphaseEuler
        );

        // A form without the implicit operator would be silently unused
        if
        (
            dict.found("implicitPhasePressureForm")
         && !dict.lookupOrDefault<Switch>("implicitPhasePressure", false)
        )
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'implicitPhasePressureForm' in " << dict.name()
                << " has no effect without 'implicitPhasePressure yes' for "
                << phase.volScalarField::name()
                << " (remove it, or switch the implicit phase pressure on)"
                << exit(FatalIOError);
        }
    }
}


void Foam::solvers::cohesiveMultiphaseEuler::phasePressureDiffusivity
(
    const bool on
) const
{
    forAll(cohesiveModels_, i)
    {
        if (!cohesiveModels_[i])
        {
            continue;
        }
        if (on)
        {
            // rAs is empty before the first pressure corrector; then the
            // stock phase-fraction solve forms no implicit operator
            const label phasei = movingPhases[i].index();
            cohesiveModels_[i]->setPhasePressureDiffusivity
            (
                phasePressureForms_[i],
                rAs.size() > phasei && rAs.set(phasei) ? &rAs[phasei] : nullptr
            );
        }
        else
        {
            cohesiveModels_[i]->unsetPhasePressureDiffusivity();
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solvers::cohesiveMultiphaseEuler::cohesiveMultiphaseEuler(fvMesh& mesh)
:
    multiphaseEuler(mesh),
    maxTensionCo_(0.5),
    cohesiveModels_(movingPhases.size(), nullptr),
    phasePressureForms_
    (
        movingPhases.size(),
        RASModels::cohesiveKineticTheoryModel::phasePressureForm::
            multiphaseEuler
    ),
    guard_(mesh, fluid)
{
    readTimeControls();

    forAll(movingPhases, movingPhasei)
    {
        const phaseCompressible::momentumTransportModel& transport =
            mesh.lookupType<phaseCompressible::momentumTransportModel>
            (
                movingPhases[movingPhasei].name()
            );
        if (isA<RASModels::cohesiveKineticTheoryModel>(transport))
        {
            cohesiveModels_[movingPhasei] =
                &refCast<const RASModels::cohesiveKineticTheoryModel>
                (
                    transport
                );
        }
    }

    readPhasePressureForms();

    forAll(cohesiveModels_, i)
    {
        if (cohesiveModels_[i])
        {
            Info<< "cohesiveMultiphaseEuler: tension-stable phase pressure"
                << " of phase " << movingPhases[i].name()
                << ", implicit operator form "
                << RASModels::cohesiveKineticTheoryModel::
                   phasePressureFormNames[phasePressureForms_[i]] << endl;
        }
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::solvers::cohesiveMultiphaseEuler::~cohesiveMultiphaseEuler()
{}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

Foam::scalar Foam::solvers::cohesiveMultiphaseEuler::maxDeltaT() const
{
    // The stock limits: maxDeltaT, maxCo and the fvModels'
    const scalar stockDeltaT = multiphaseEuler::maxDeltaT();
    const scalar deltaT0 = runTime.deltaTValue();

    scalar minPPrimef = 0;
    const scalar CoT = tensionCoNum(minPPrimef);
    Info<< "Tension Courant Number max: " << CoT
        << "  min(pPrimef): " << minPPrimef << endl;

    // Which stock limit it is (the same expressions as fluidSolver's)
    const dictionary& controls = runTime.controlDict();
    word limiter("fvModels");
    if
    (
        controls.found("maxDeltaT")
     && stockDeltaT
     == controls.lookup<scalar>("maxDeltaT", runTime.userUnits())
    )
    {
        limiter = "maxDeltaT";
    }
    else
    {
        const scalar maxCo =
            controls.lookupOrDefault<scalar>("maxCo", vGreat);
        if (maxCo < vGreat && CoNum > small)
        {
            if (stockDeltaT == maxCo/CoNum*deltaT0)
            {
                limiter = "maxCo";
            }
        }
    }

    scalar deltaT = stockDeltaT;
    if (CoT > small)
    {
        const scalar tensionDeltaT = maxTensionCo_/CoT*deltaT0;
        if (tensionDeltaT < deltaT)
        {
            deltaT = tensionDeltaT;
            limiter = "maxTensionCo";
        }
    }

    // foamRun takes min(deltaTFactor deltaT0, this)
    if (deltaTFactor*deltaT0 < deltaT)
    {
        limiter = "growth";
    }

    if (deltaT < rootVGreat)
    {
        Info<< "deltaT limited by " << limiter << endl;
    }

    return deltaT;
}


void Foam::solvers::cohesiveMultiphaseEuler::preSolve()
{
    readTimeControls();
    readPhasePressureForms();
    multiphaseEuler::preSolve();
}


void Foam::solvers::cohesiveMultiphaseEuler::prePredictor()
{
    if (pimple.thermophysics() || pimple.flow())
    {
        // alphaDByAf, the implicit phase-pressure diffusivity, from the
        // non-negative part of pPrimef; the force keeps the full one
        phasePressureDiffusivity(true);
        fluid_.solve(rAs);
        phasePressureDiffusivity(false);

        guard_.checkPhaseFractions();

        fluid_.correct();
        fluid_.correctContinuityError();
    }

    if (pimple.flow() && pimple.predictTransport())
    {
        fluid_.predictMomentumTransport();
    }
}


void Foam::solvers::cohesiveMultiphaseEuler::pressureCorrector()
{
    multiphaseEuler::pressureCorrector();
    guard_.checkFinite();
}


void Foam::solvers::cohesiveMultiphaseEuler::postSolve()
{
    multiphaseEuler::postSolve();

    // Before foamRun writes the time: a broken step is never written
    guard_.check();
}


// ************************************************************************* //
