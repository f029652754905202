/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    This file is derivative work of OpenFOAM: it follows, in OpenFOAM v1912,
        applications/solvers/multiphase/twoPhaseEulerFoam/twoPhaseEulerFoam.C
    (Copyright (C) 2011-2017 OpenFOAM Foundation).
-------------------------------------------------------------------------------
Application
    cohesiveTwoPhaseEulerFoam

Group
    grpMultiphaseSolvers

Description
    twoPhaseEulerFoam (OpenFOAM v1912) for cohesive powders: the same
    equations, dictionaries and sub-models, with a treatment of the particle
    pressure that stays stable where the cohesive solids-pressure derivative
    pPrime = dp_s/deps_s is negative (tension), a time-step control that
    knows about it, a divergence guard and exact restarts.

    The stock solver's files are included from the SDK at build time
    (createFields.H, pU/UEqns.H, pU/pEqn.H, ...); what changes is here.

    Particle pressure (the scheme; see also docs/solver.md):
    - The momentum equations carry the full particle-pressure flux
      pPrime grad(eps_s) explicitly, exactly as the stock pEqn.H does, so
      tension (pPrime < 0) pulls solids together: the physical clustering
      mechanism is kept, and momentum and phase-fraction fluxes stay one
      consistent face flux (no cell-centred pressure gradient, hence no
      checkerboarding of alpha at tension fronts).
    - With implicitPhasePressure, the implicit phase-pressure operator of
      the alpha equation, laplacian(alpha1 alpha2 pPrimeByA, alpha1), gets
      only the non-negative part:
          pPrimeByA = (rAU1 (D + posPart(pPrime1)))_f
                    + (rAU2 (D + posPart(pPrime2)))_f
      so its matrix stays diagonally dominant.  The tensile part remains
      explicit, in the flux, bounded twice: MULES keeps alpha1 within
      [0, alphaMax], and the time step keeps the tension Courant number
          CoT = deltaT sqrt(max(-pPrime, 0)/rho) |d|^-1
      below maxTensionCo, which bounds the explicit anti-diffusion number
      rAU |pPrime-| deltaT/|d|^2 <= CoT^2 (rAU <= deltaT/rho).
      Without cohesion pPrime >= 0 and this is the stock scheme bit for bit.
    - pPrimeByA is written with the fields and read back on restart, so
      that 0 -> T and 0 -> T/2 -> T give the same result.

    Isothermal beds: PIMPLE { solveEnergy no; } skips the two energy
    equations; T stays the initial one exactly and the densities follow p
    at it (createIsothermalState.H says for which equations of state this
    is exact); default yes, the stock behaviour.

    Time step (adjustTimeStep yes): the smallest of the limits of maxCo (the
    stock mixture and relative-velocity Courant number), maxAlphaCo (the
    Courant number of each phase's own flux; default off), maxTensionCo
    (default 0.5) and maxDeltaT, with the stock growth damping; each step
    logs which one limited it.

    End of the run (controlDict writeAtEnd, default yes): the step that
    reaches endTime is written with the function objects' restart state
    even when it is not a write time, so a run that started off the write
    grid (a restart) or that writes by time step does not lose its end.

    Divergence guard (controlDict, optional sub-dictionary divergenceGuard):
    alpha outside [-alphaTolerance, alphaMax + alphaTolerance], a NaN/Inf in
    alpha, U, p, p_rgh or Theta, or the p_rgh solver failing to converge on
    maxNonConverged consecutive time steps ends the run with the field,
    cell, position and time, after writing the last good time step (the
    previous one); the exit status is non-zero.  The phase fractions are
    checked after every alpha solve, the other fields after every pressure
    corrector and every step.

    Parallel: the solver links libcohesiveInterpolationSchemes, whose
    consistent* TVD schemes make a decomposed run assemble the serial
    matrices (OpenFOAM's limiters disagree across a processor face where
    the field is flat); see src/interpolationSchemes and docs/parallel.md.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "twoPhaseSystem.H"
#include "PhaseCompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "fixedValueFvsPatchFields.H"
#include "divergenceGuard.H"
#include "carriedState.H"
#include "cohesiveInputChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Solver for two compressible fluid phases with one dispersed phase,"
        " for cohesive powders (twoPhaseEulerFoam with tension-stable"
        " particle pressure, tension-aware time stepping and a divergence"
        " guard)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "checkControlDict.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "createFieldRefs.H"
    #include "createCohesiveTimeControls.H"
    #include "CourantNos.H"
    #include "setInitialDeltaT.H"

    bool faceMomentum
    (
        pimple.dict().lookupOrDefault("faceMomentum", false)
    );

    bool implicitPhasePressure
    (
        mesh.solverDict(alpha1.name()).lookupOrDefault
        (
            "implicitPhasePressure", false
        )
    );

    #include "pUf/createDDtU.H"
    #include "pU/createDDtU.H"
    #include "createIsothermalState.H"
    #include "createRestartState.H"

    divergenceGuard guard(mesh, fluid);

    // The dispersed phase's volume flux is written with the fields: it is
    // the flux that moved eps_s (MULES-limited at alphaMax, with the
    // implicit phase-pressure correction), which U.<phase> is not in a
    // packed bed, and the function objects' solidsMotion flux reads it on
    // saved times.  v1912 never reads it back (NO_READ): restarts are
    // unchanged
    phase1.alphaPhi().writeOpt() = IOobject::AUTO_WRITE;

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readCohesiveTimeControls.H"
        #include "CourantNos.H"
        #include "setCohesiveDeltaT.H"
        #include "writeAtEnd.H"

        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            fluid.solve();
            guard.checkPhaseFractions();
            fluid.correct();

            #include "contErrs.H"

            if (faceMomentum)
            {
                #include "pUf/UEqns.H"
                #include "solveEnergy.H"
                #include "pUf/pEqn.H"
                #include "pUf/DDtU.H"
                #include "limitPhasePressureUf.H"
            }
            else
            {
                #include "pU/UEqns.H"
                #include "solveEnergy.H"
                #include "pU/pEqn.H"
                #include "pU/DDtU.H"
                #include "limitPhasePressureU.H"
            }
            guard.checkFinite();

            if (pimple.turbCorr())
            {
                fluid.correctTurbulence();
            }
        }

        // Stops the run, after writing the previous time step, when the
        // new one is broken
        guard.check();

        #include "write.H"

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
