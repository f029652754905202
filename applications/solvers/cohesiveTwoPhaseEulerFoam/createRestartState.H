/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

// The implicit phase-pressure diffusivity pPrimeByA of the alpha equation is
// carried from one time step to the next (it is built in pEqn and used by
// the next fluid.solve()); it is written with the fields and read back so
// that a restart continues exactly.
surfaceScalarField pPrimeByA
(
    IOobject
    (
        "pPrimeByA",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimViscosity, Zero)
);

if (implicitPhasePressure)
{
    pPrimeByA.writeOpt() = IOobject::AUTO_WRITE;

    if (pPrimeByA.headerOk())
    {
        Info<< "Reading pPrimeByA for the implicit phase pressure" << nl
            << endl;
        fluid.pPrimeByA() =
            tmp<surfaceScalarField>(new surfaceScalarField(pPrimeByA));
    }
}

// State carried from one time step to the next that the stock solver does
// not write: the energy he (T is derived from it by an iterative inversion,
// so he(T) of a written T differs at the inversion's tolerance), the
// densities (updated incrementally by pEqn, so not equal to psi*p) and dpdt
// (the previous step's, used by the energy equations) and the mixture flux
// phi.  They are written with the fields and read back when present
// (carriedState.H), so that 0 -> T equals 0 -> T/2 -> T.
{
    bool restarted = pPrimeByA.headerOk();

    restarted = carryField(phase1.thermo().he()) || restarted;
    restarted = carryField(phase2.thermo().he()) || restarted;
    restarted = carryField(phase1.thermo().rho()) || restarted;
    restarted = carryField(phase2.thermo().rho()) || restarted;
    restarted = carryField(dpdt) || restarted;

    // The mixture flux, which the stock solver rebuilds from the phase
    // fluxes with alpha2 interpolated rather than as 1 - alpha1 (round-off);
    // only on a restart, so a fresh start is the stock one
    if (restarted)
    {
        carryField(phi);
    }
    else
    {
        phi.writeOpt() = IOobject::AUTO_WRITE;
    }

    // A restart without part of the carried state continues, but not
    // exactly: say which file is missing and what it changes
    if (restarted || restartState::writtenByRun(runTime))
    {
        if (implicitPhasePressure)
        {
            warnIfNotCarried
            (
                pPrimeByA,
                "the implicit phase pressure of the first alpha equation"
                " starts from zero"
            );
        }
        for (phaseModel* phasePtr : {&phase1, &phase2})
        {
            warnIfNotCarried
            (
                phasePtr->thermo().he(),
                "the energy is recomputed from the temperature (at the"
                " tolerance of its inversion)"
            );
            warnIfNotCarried
            (
                phasePtr->thermo().rho(),
                "the density is recomputed from the equation of state"
                " (the solver updates it incrementally)"
            );
            warnIfNotCarried
            (
                phasePtr->phi(),
                "the phase flux is rebuilt from the cell velocities"
            );
        }
        warnIfNotCarried
        (
            dpdt, "the first energy equations start with dp/dt = 0"
        );
        warnIfNotCarried
        (
            phi, "the mixture flux is rebuilt from the phase fluxes"
        );
    }

    // A field's old-time level is made when it is first asked for, as a copy
    // of the field at that moment.  In a continuing run every level already
    // holds the previous time step; on a restart, make them now, from the
    // state read, before the first time step modifies any field.
    if (restarted)
    {
        for (const word& name : mesh.sortedNames<volScalarField>())
        {
            mesh.lookupObjectRef<volScalarField>(name).oldTime();
        }
        for (const word& name : mesh.sortedNames<volVectorField>())
        {
            mesh.lookupObjectRef<volVectorField>(name).oldTime();
        }
        for (const word& name : mesh.sortedNames<surfaceScalarField>())
        {
            mesh.lookupObjectRef<surfaceScalarField>(name).oldTime();
        }
    }
}
