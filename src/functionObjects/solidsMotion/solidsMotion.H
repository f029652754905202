/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::solidsMotion

Description
    How the function objects that report how fast the solids move
    (bedStatistics and fluidizationRegime: meanSolidsSpeed, liftVelocity)
    measure the solids' volume flux density J = eps_s u_s [m/s] of each
    cell (entry \c solidsMotion):

    - \c flux (default): J = fvc::reconstruct(alphaPhi.<phase>), from the
      solids' volume flux through the faces (entry \c alphaPhi, default
      alphaPhi.<phase>), the flux that moves eps_s.  In a run it is the
      solver's registered field (both platforms, stock solvers too); in
      postProcess on saved times it is read from the time directory, where
      cohesiveTwoPhaseEulerFoam writes it at every write time.
    - \c velocity: J = eps_s U.<phase>, the momentum equation's velocity.

    Why the flux: in a packed bed the two differ.  The phase-fraction
    solution (MULES limited at alphaMax, plus the implicit phase-pressure
    flux) holds the solids back where U.<phase> still points into the
    packed cells: the packed (960, 10) bed of the screening study read
    U.particles -0.10 to -0.08 m/s in its 1890 cells at eps_s > 0.6 while
    its centre of mass rose by 7e-5 of the bed height in 2 s
    (docs/model-identification.md).  With the flux, liftVelocity =
    sum(J . e_up V)/sum(eps_s V) is the centre of mass's velocity exactly
    (up to the boundary fluxes), whatever the packing.

    The choice is part of the stored state: a restart with the other one
    is a FatalIOError (the averages would mix the two measures), unless
    restartOnRestart is true.  A state without the entry predates it:
    velocity.

    Entries:
    \table
        Property     | Description                         | Default
        solidsMotion | flux or velocity                    | flux
        alphaPhi     | the solids' volume flux (flux only) | alphaPhi.<phase>
    \endtable

SourceFiles
    solidsMotion.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_solidsMotion_H
#define functionObjects_solidsMotion_H

#include "volFields.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class cohesivePhaseFunctionObject;

/*---------------------------------------------------------------------------*\
                         Class solidsMotion Declaration
\*---------------------------------------------------------------------------*/

class solidsMotion
{
public:

    //- What J = eps_s u_s is taken from
    enum class source
    {
        flux,
        velocity
    };

    //- Names of the sources (entry solidsMotion)
    static const compat::Enum<source> sourceNames;


private:

    // Private Data

        //- The source
        source source_;

        //- Name of the solids' volume flux (flux)
        word alphaPhiName_;

        //- Name of the solids' velocity (velocity)
        word UName_;

        //- Name of the dictionary read (for the error messages)
        fileName dictName_;


public:

    // Constructors

        //- Construct with the default source
        solidsMotion();


    // Static Member Functions

        //- The entries read by read()
        static wordList entries();


    // Member Functions

        //- Read solidsMotion, alphaPhi and U of fo's dictionary; another
        //  word than flux or velocity is a FatalIOError naming the entry
        void read
        (
            const cohesivePhaseFunctionObject& fo,
            const dictionary& dict
        );

        source motionSource() const
        {
            return source_;
        }

        //- FatalIOError when fo's stored state (being restarted from) was
        //  sampled with the other source
        void checkStored
        (
            const cohesivePhaseFunctionObject& fo,
            const dictionary& dict
        ) const;

        //- The entry of fo's state that records the source
        static const word& stateKey();

        //- J = eps_s u_s of the cells at the current time [m/s], given
        //  eps_s; FatalIOError naming the entry when the field is missing
        tmp<vectorField> fluxDensity
        (
            const cohesivePhaseFunctionObject& fo,
            const scalarField& alpha
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
