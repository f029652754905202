/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
-------------------------------------------------------------------------------
Class
    Foam::divergenceGuard

Description
    Stops a diverging two-fluid run cleanly.  The solver calls
    checkPhaseFractions() after each alpha solve, checkFinite() after each
    pressure corrector and check() (both, plus the p_rgh convergence) after each
    time step; together they look for
      - a phase fraction outside [-alphaTolerance, alphaMax + alphaTolerance]
        (alphaMax of each phase; 1 for the gas),
      - a NaN or Inf in the phase fractions, velocities, p, p_rgh and the
        granular temperatures,
      - the pressure solver (p_rgh) not converging on maxNonConverged
        consecutive time steps,
    and, when it finds one, writes the last good time step (the previous
    one: the fields' stored old-time values, under the previous time name),
    reports the field, cell, position and time, and exits non-zero.
    Nothing written before is touched.

    alphaTolerance defaults to 1e-2: MULES bounds alpha by alphaMax, but the
    implicit phase-pressure correction after it may overshoot a little in a
    compacting bed.  Measured on liBed2D (preview) at (N_Bo, alpha_coh,1) =
    (960, 10): max alpha 0.6308 at dt 1e-4 (alphaMax 0.63), and 0.6343 for
    stock twoPhaseEulerFoam at dt 5e-4; a diverging run leaves [0, 1] within
    a few steps, so 1e-2 loses nothing and does not stop sound runs for a
    tenth of a percent of overpacking (1e-3 did).

    controlDict (all optional):
    \verbatim
        divergenceGuard
        {
            active          yes;
            alphaTolerance  1e-2;   // > 0
            maxNonConverged 20;     // consecutive time steps, > 0
        }
    \endverbatim

SourceFiles
    divergenceGuard.C

\*---------------------------------------------------------------------------*/

#ifndef divergenceGuard_H
#define divergenceGuard_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class twoPhaseSystem;

/*---------------------------------------------------------------------------*\
                       Class divergenceGuard Declaration
\*---------------------------------------------------------------------------*/

class divergenceGuard
{
    // Private Data

        const fvMesh& mesh_;
        const twoPhaseSystem& fluid_;

        bool active_;
        scalar alphaTolerance_;
        label maxNonConverged_;

        //- Consecutive time steps with a non-converged linear solve
        label nNonConverged_;


    // Private Member Functions

        //- Read the controls from controlDict
        void read();

        //- First cell of a field with a non-finite value, -1 if none
        template<class Type>
        static label firstNonFinite(const Field<Type>& f);

        //- Report the failure, write the last good time step and exit
        void fail
        (
            const word& field,
            const label celli,
            const std::string& what
        );

        //- Write the old-time values of the primary fields under the
        //  previous time name; false when that is the start time
        bool writeLastGood();

        //- Copies of the old-time levels of the named fields
        template<class FieldType>
        void snapshotOldTime
        (
            const wordList& names,
            PtrList<regIOobject>& snapshots
        ) const;


public:

    // Constructors

        divergenceGuard(const fvMesh& mesh, const twoPhaseSystem& fluid);


    // Member Functions

        //- Stop if p, p_rgh, an alpha, a Theta or a U is not finite (after
        //  each pressure corrector and each time step)
        void checkFinite();

        //- Check the phase fractions (after each alpha solve, before the
        //  drag and momentum of a broken alpha raise a floating-point trap)
        void checkPhaseFractions();

        //- Check the state after a time step; stops the run if it is broken
        void check();
};


} // End namespace Foam

#endif

// ************************************************************************* //
