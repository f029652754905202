/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::divergenceGuard

Description
    Stops a diverging two-fluid run cleanly: one class for both platforms,
    the solver cohesiveTwoPhaseEulerFoam (ESI v1912, twoPhaseSystem) and
    the OpenFOAM-12 solver module cohesiveMultiphaseEuler (multiphaseEuler's
    phaseSystem, any number of phases).  The API differences are spelt
    through src/compat; what each platform writes for the last good time
    is in divergenceGuardESI.C and divergenceGuardFoundation.C.

    The solver calls checkPhaseFractions() after each alpha solve,
    checkFinite() after each pressure corrector and check() (both, plus the
    p_rgh convergence) after each time step (the module: in postSolve(),
    before foamRun's runTime.write()); together they look for
      - a phase fraction outside [-alphaTolerance, alphaMax + alphaTolerance]
        (alphaMax of each phase; 1 for the gas),
      - a NaN or Inf in the phase fractions, velocities, p, p_rgh, the
        granular temperatures and each phase's energy (he),
      - a temperature (T) or thermodynamic density (thermo:rho) that is not
        finite or not > 0: the next inversion he -> T would abort on it
        ("Negative initial temperature") instead of reporting,
      - the pressure solver (p_rgh) not converging on maxNonConverged
        consecutive time steps,
    and, when it finds one, reports the field, cell, position and time,
    writes the last good time step and exits non-zero.

    The last good time step is the previous one.  After every sound step the
    guard keeps a copy of every field a write would write (each AUTO_WRITE
    field of the mesh, with its boundary conditions; on v1912 also Ur, which
    the stock write.H derives at a write) and the time's state; on a failure
    it writes these under the previous time's name with uniform/time, the
    state of the statistics function objects (their state fields and
    snapshots, through each object's restartStateWriter, and their entries
    of uniform/functionObjects; on v1912 that file holds every function
    object's state), so that the time holds what a normal write holds and
    is restartable (startFrom latestTime continues from it, and the
    statistics continue as if the run had been written there).  When the
    previous step was itself a write time, or the start time, it is on disk
    already and nothing is written.  Nothing written before is touched, and
    the broken step is never written.  The copy costs one set of the
    written fields in memory and one copy of them per step; writeLastGood
    off avoids both (the failure then names the last time on disk).

    alphaTolerance defaults to 1e-2: MULES bounds alpha by alphaMax, but the
    implicit phase-pressure correction after it may overshoot a little in a
    compacting bed.  Measured on liBed2D (preview) at (N_Bo, alpha_coh,1) =
    (960, 10): max alpha 0.6308 at dt 1e-4 (alphaMax 0.63), and 0.6343 for
    stock twoPhaseEulerFoam at dt 5e-4; a diverging run leaves [0, 1] within
    a few steps, so 1e-2 loses nothing and does not stop sound runs for a
    tenth of a percent of overpacking (1e-3 did).

    controlDict (all optional; any other entry is an error):
    \verbatim
        divergenceGuard
        {
            active          yes;
            alphaTolerance  1e-2;   // > 0
            maxNonConverged 20;     // consecutive time steps, >= 1
            writeLastGood   yes;    // write the previous step on failure
        }
    \endverbatim

SourceFiles
    divergenceGuard.C
    divergenceGuardESI.C (v1912) or divergenceGuardFoundation.C (OpenFOAM-12)

\*---------------------------------------------------------------------------*/

#ifndef divergenceGuard_H
#define divergenceGuard_H

#include "cohesiveFoamCompat.H"
#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"
#include "UPtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class phaseModel;

#ifdef COHESIVEFOAM_ESI
class twoPhaseSystem;
#else
class phaseSystem;
#endif

/*---------------------------------------------------------------------------*\
                       Class divergenceGuard Declaration
\*---------------------------------------------------------------------------*/

class divergenceGuard
{
public:

    // Public Typedefs

        //- The phases' system: v1912 twoPhaseEulerFoam's two phases, or
        //  OpenFOAM-12 multiphaseEuler's any number
        #ifdef COHESIVEFOAM_ESI
        typedef twoPhaseSystem fluidSystem;
        #else
        typedef phaseSystem fluidSystem;
        #endif


private:

    // Private Data

        const fvMesh& mesh_;
        const fluidSystem& fluid_;

        bool active_;
        scalar alphaTolerance_;
        label maxNonConverged_;

        bool writeLastGood_;

        //- Consecutive time steps with a non-converged p_rgh solve
        label nNonConverged_;

        // The last sound time step (after check())

            //- Copies of the fields a write would write
            PtrList<regIOobject> lastGood_;

            //- Its time value, index, name and time steps
            scalar lastGoodValue_;
            label lastGoodIndex_;
            word lastGoodName_;
            scalar lastGoodDeltaT_;
            scalar lastGoodDeltaT0_;

            //- Was it written by the run (a write time)?
            bool lastGoodOnDisk_;


    // Private Member Functions

        //- Read the controls from controlDict
        void read();

        //- First cell of a field with a non-finite value, -1 if none
        template<class Type>
        static label firstNonFinite(const Field<Type>& f);

        //- Fail if the named scalar field is not finite, or (positive) not
        //  > 0, anywhere
        void checkScalar(const word& name, const bool positive);

        //- Report the failure, write the last good time step and exit
        void fail
        (
            const word& field,
            const label celli,
            const std::string& what
        );

        //- Write the last good time step; the sentence for the message
        string writeLastGood();

        //- Keep the state of the current (sound) time step as the last good
        void keep();

        //- Copies of every AUTO_WRITE field of a type
        template<class FieldType>
        void copyWritten(PtrList<regIOobject>& copies) const;


    // Platform hooks (divergenceGuardESI.C, divergenceGuardFoundation.C):
    // what differs in structure, not in spelling

        //- The solver that owns the guard, for the messages
        static const char* const solverName_;

        //- The phases, in the system's order
        UPtrList<const phaseModel> phases() const;

        //- Keep the fields a write derives (not registered AUTO_WRITE) too
        void keepDerived();

        //- Write the time's state for the last good time step (the current
        //  time once set to it): uniform/time and whatever else a normal
        //  write holds; what was written, for the message
        string writeTimeState(Time& runTime) const;


public:

    // Constructors

        divergenceGuard(const fvMesh& mesh, const fluidSystem& fluid);


    // Member Functions

        //- Stop if p, p_rgh, an alpha, a Theta, a U or a he is not finite,
        //  or a T or thermo:rho not finite and > 0 (after each pressure
        //  corrector and each time step)
        void checkFinite();

        //- Check the phase fractions (after each alpha solve, before the
        //  drag and momentum of a broken alpha raise a floating-point trap)
        void checkPhaseFractions();

        //- Check the state after a time step; stops the run if it is broken,
        //  else keeps it as the last good one
        void check();
};


} // End namespace Foam

#endif

// ************************************************************************* //
