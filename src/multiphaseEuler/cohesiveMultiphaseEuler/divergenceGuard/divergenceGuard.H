/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::divergenceGuard (OpenFOAM-12)

Description
    The divergence guard of cohesiveTwoPhaseEulerFoam (v1912,
    applications/solvers/cohesiveTwoPhaseEulerFoam/divergenceGuard) for the
    OpenFOAM-12 solver module cohesiveMultiphaseEuler: the same checks,
    controls, messages and last good time step, on multiphaseEuler's
    phaseSystem (any number of phases) and OpenFOAM-12's API.

    The module calls checkPhaseFractions() after each phase-fraction solve,
    checkFinite() after each pressure corrector and check() (both, plus the
    p_rgh convergence) in postSolve(), before the time is written; together
    they look for
      - a phase fraction outside [-alphaTolerance, alphaMax + alphaTolerance]
        (alphaMax of each phase; 1 for the gas),
      - a NaN or Inf in the phase fractions, the moving phases' velocities,
        p, p_rgh, the granular temperatures and each phase's energy (he),
      - a temperature or thermodynamic density (the phase's rho) that is not
        finite or not > 0,
      - the pressure solver (p_rgh) not converging on maxNonConverged
        consecutive time steps,
    and, when it finds one, reports the field, cell, position and time,
    writes the last good time step and exits non-zero.

    The last good time step is the previous one.  After every sound step
    the guard keeps a copy of every field a write would write (each
    AUTO_WRITE field of the mesh) and the time's state; on a failure it
    writes these under the previous time's name with uniform/time, so that
    the time holds what a normal write holds and is restartable
    (startFrom latestTime).  When the previous step was a write time or the
    start time it is on disk already and nothing is written; nothing
    written before is touched and the broken step is never written (the
    module checks in postSolve(), before foamRun's runTime.write()).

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

\*---------------------------------------------------------------------------*/

#ifndef divergenceGuardOF12_H
#define divergenceGuardOF12_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class phaseSystem;

/*---------------------------------------------------------------------------*\
                       Class divergenceGuard Declaration
\*---------------------------------------------------------------------------*/

class divergenceGuard
{
    // Private Data

        const fvMesh& mesh_;
        const phaseSystem& fluid_;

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

        //- Copies of every AUTO_WRITE object of a type
        template<class FieldType>
        void copyWritten(PtrList<regIOobject>& copies) const;


public:

    // Constructors

        divergenceGuard(const fvMesh& mesh, const phaseSystem& fluid);


    // Member Functions

        //- Stop if p, p_rgh, an alpha, a Theta, a U or a he is not finite,
        //  or a T or rho not finite and > 0
        void checkFinite();

        //- Check the phase fractions (after each phase-fraction solve)
        void checkPhaseFractions();

        //- Check the state after a time step; stops the run if it is
        //  broken, else keeps it as the last good one
        void check();
};


} // End namespace Foam

#endif

// ************************************************************************* //
