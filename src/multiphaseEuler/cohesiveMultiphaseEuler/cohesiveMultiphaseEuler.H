/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    prePredictor() follows, in OpenFOAM-12,
        applications/modules/multiphaseEuler/multiphaseEuler.C
    (Copyright (C) 2022-2024 OpenFOAM Foundation); the class is derived
    from OpenFOAM-12's solvers::multiphaseEuler, its header included from
    the tree at build time.
-------------------------------------------------------------------------------
Class
    Foam::solvers::cohesiveMultiphaseEuler (OpenFOAM-12)

Description
    OpenFOAM-12's solver module multiphaseEuler for cohesive powders, as
    cohesiveTwoPhaseEulerFoam is v1912's twoPhaseEulerFoam (docs/solver.md):
    the same equations, dictionaries and sub-models, plus

    - the tension-stable phase pressure: with implicitPhasePressure, the
      implicit phase-pressure operator of the phase-fraction equation
      (multiphaseEuler's alphaDByAf, laplacian(alphaDByAf, alpha)) gets
      only the non-negative part of each cohesiveKineticTheory phase's
      pPrimef, while the phase-pressure force of the pressure corrector
      keeps the full value, tension included.  multiphaseEuler takes both
      from the one pPrimef(), so the RAS model is told which one is asked
      for (setPhasePressureDiffusivity) around the phase-fraction solve.
      The tensile part stays explicit, in the flux, bounded by MULES and
      by the time step (maxTensionCo).  Where pPrimef >= 0 (no cohesion,
      compressed beds, the gas) this is the stock scheme bit for bit.
    - the tension Courant number
          CoT = deltaT sqrt(max(-pPrimef, 0)/rho_f) |d|^-1
      (per cell: its largest face value of the speed, times v1912's 1/|d|,
      half the sum of its face areas over its volume), kept below
      maxTensionCo (controlDict, default 0.5) with the stock maxCo,
      maxDeltaT and fvModels limits; each step logs its criterion,
      "deltaT limited by maxTensionCo" (or maxCo, maxDeltaT, fvModels,
      growth: foamRun's deltaTFactor).
    - the divergence guard (src/divergenceGuard, one class with v1912's
      solver): a phase fraction out of bounds, a non-finite field or a
      non-positive T or rho, or p_rgh not converging on maxNonConverged
      consecutive steps ends the run, after writing the last good time
      step, with a fatal error naming the field, cell, position and time.
    - the time controls checked before the first step and each step:
      deltaT, maxCo, maxDeltaT, maxTensionCo and writeInterval must be > 0,
      an error names the entry, system/controlDict and the range.

    - the implicit operator's form, per cohesive phase, from the entry
      implicitPhasePressureForm of its phase-fraction solver dictionary:
      multiphaseEuler (default, alpha_f rA_f max(pPrimef, 0)) or
      twoPhaseEulerFoam (v1912's cohesiveTwoPhaseEulerFoam operator,
      alpha_f (1 - alpha)_f (rA max(pPrime, 0))_f, for comparisons with
      v1912: docs/openfoam-12.md).  Both give the same total flux; they
      differ in how much of it is implicit.

    Usage: foamRun -solver cohesiveMultiphaseEuler (loads
    libcohesiveMultiphaseEuler.so); controlDict as for multiphaseEuler plus
    \verbatim
        maxTensionCo    0.5;    // > 0
        divergenceGuard { alphaTolerance 1e-2; maxNonConverged 20; }
    \endverbatim
    and system/fvSolution
    \verbatim
        solvers
        {
            "alpha.*"
            {
                implicitPhasePressure     yes;
                implicitPhasePressureForm multiphaseEuler; // or
                                                // twoPhaseEulerFoam
                ...
            }
        }
    \endverbatim

SourceFiles
    cohesiveMultiphaseEuler.C

\*---------------------------------------------------------------------------*/

#ifndef cohesiveMultiphaseEuler_H
#define cohesiveMultiphaseEuler_H

#include "multiphaseEuler.H"
#include "divergenceGuard.H"
#include "cohesiveKineticTheoryModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solvers
{

/*---------------------------------------------------------------------------*\
                  Class cohesiveMultiphaseEuler Declaration
\*---------------------------------------------------------------------------*/

class cohesiveMultiphaseEuler
:
    public multiphaseEuler
{
    // Private Data

        //- Tension Courant number limit
        scalar maxTensionCo_;

        //- The moving phases' cohesive kinetic theories (the others: none)
        List<const RASModels::cohesiveKineticTheoryModel*> cohesiveModels_;

        //- Their implicit phase-pressure operators' forms (fvSolution)
        List<RASModels::cohesiveKineticTheoryModel::phasePressureForm>
            phasePressureForms_;

        //- The divergence guard
        divergenceGuard guard_;


    // Private Member Functions

        //- Read and check the time controls of controlDict
        void readTimeControls();

        //- The tension Courant number of the current time step, and the
        //  smallest pPrimef
        scalar tensionCoNum(scalar& minPPrimef) const;

        //- Read and check each cohesive phase's implicitPhasePressureForm
        //  (its phase-fraction solver dictionary of fvSolution)
        void readPhasePressureForms();

        //- Switch the cohesive models' pPrimef to the diffusivity (on) or
        //  the force (off)
        void phasePressureDiffusivity(const bool on) const;


public:

    //- Runtime type information
    TypeName("cohesiveMultiphaseEuler");


    // Constructors

        //- Construct from region mesh
        cohesiveMultiphaseEuler(fvMesh& mesh);

        //- Disallow default bitwise copy construction
        cohesiveMultiphaseEuler(const cohesiveMultiphaseEuler&) = delete;


    //- Destructor
    virtual ~cohesiveMultiphaseEuler();


    // Member Functions

        //- The stock limits and the tension Courant number's; logs which
        //  one sets the step
        virtual scalar maxDeltaT() const;

        //- Re-read the time controls, then the stock preSolve()
        virtual void preSolve();

        //- The phase fractions with the tension-stable implicit phase
        //  pressure, checked by the guard
        virtual void prePredictor();

        //- The stock pressure corrector, checked by the guard
        virtual void pressureCorrector();

        //- The stock postSolve(), then the guard's check of the time step
        //  (before foamRun writes it)
        virtual void postSolve();


    // Member Operators

        //- Disallow default bitwise assignment
        void operator=(const cohesiveMultiphaseEuler&) = delete;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solvers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
