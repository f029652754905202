/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::fv::cohesiveKineticTheorySource (OpenFOAM-12)

Description
    The cohesive terms of the granular-temperature equation of the RAS
    model cohesiveKineticTheory (OpenFOAM-12), as an fvModel: OpenFOAM-12's
    kineticTheoryModel builds and solves that equation inside its one
    correct() and offers no other hook than fvModels.source(alpha, rho,
    Theta).  The terms are those of the v1912 model (cohesive dissipation,
    cohesive pressure work, optional cohesive heating); the model computes
    them (cohesiveKineticTheoryModel::addThetaSource), this class only
    hands them to the equation.  The model makes a cohesive run without
    this entry a fatal error.

Usage
    constant/fvModels:
    \verbatim
        cohesiveTheta
        {
            type    cohesiveKineticTheorySource;
            libs    ("libcohesiveKineticTheoryModels.so");
            phase   particles;  // its RAS model must be cohesiveKineticTheory
        }
    \endverbatim

SourceFiles
    cohesiveKineticTheorySource.C

\*---------------------------------------------------------------------------*/

#ifndef cohesiveKineticTheorySource_H
#define cohesiveKineticTheorySource_H

#include "fvModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                 Class cohesiveKineticTheorySource Declaration
\*---------------------------------------------------------------------------*/

class cohesiveKineticTheorySource
:
    public fvModel
{
    // Private Data

        //- The particle phase
        word phaseName_;


public:

    //- Runtime type information
    TypeName("cohesiveKineticTheorySource");


    // Constructors

        cohesiveKineticTheorySource
        (
            const word& name,
            const word& modelType,
            const fvMesh& mesh,
            const dictionary& dict
        );

        //- No copy construct
        cohesiveKineticTheorySource
        (
            const cohesiveKineticTheorySource&
        ) = delete;


    //- Destructor
    virtual ~cohesiveKineticTheorySource() = default;


    // Member Functions

        //- Theta.<phase>
        virtual wordList addSupFields() const;

        //- Add the cohesive terms to the phase's Theta equation
        virtual void addSup
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            const volScalarField& field,
            fvMatrix<scalar>& eqn
        ) const;

        // Mesh changes: nothing is stored on the mesh

            virtual void topoChange(const polyTopoChangeMap&)
            {}

            virtual void mapMesh(const polyMeshMap&)
            {}

            virtual void distribute(const polyDistributionMap&)
            {}

            virtual bool movePoints()
            {
                return true;
            }


    // Member Operators

        //- No copy assignment
        void operator=(const cohesiveKineticTheorySource&) = delete;
};


} // End namespace fv
} // End namespace Foam

#endif

// ************************************************************************* //
