/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::kineticTheoryModels::cohesionModels::none

Description
    No cohesion: cohesiveKineticTheory then performs exactly the operations
    of the stock kineticTheory model (tests/cpp/test_exactReduction.py
    checks it).

SourceFiles
    noneCohesion.C

\*---------------------------------------------------------------------------*/

#ifndef noneCohesion_H
#define noneCohesion_H

#include "cohesionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace cohesionModels
{

class none
:
    public cohesionModel
{
    //- A zero field of the given dimensions on the mesh of f
    static tmp<volScalarField> zero
    (
        const volScalarField& f,
        const word& name,
        const dimensionSet& dims
    );

public:

    TypeName("none");

    none(const dictionary& dict, const dimensionedScalar& alphaMax);

    virtual ~none() = default;

    virtual bool active() const
    {
        return false;
    }

    virtual tmp<volScalarField> sigmaC
    (
        const volScalarField& rho,
        const volScalarField& d,
        const dimensionedScalar& magG
    ) const;

    virtual tmp<volScalarField> tauYield
    (
        const volScalarField& alpha,
        const volScalarField& sigmaC
    ) const;

    virtual tmp<volScalarField> WbyX
    (
        const volScalarField& Theta,
        const volScalarField& rho,
        const volScalarField& tauY
    ) const;

    virtual tmp<volScalarField> viscosity
    (
        const volScalarField& tauY,
        const volScalarField& WbyX,
        const volScalarField& gammaDot
    ) const;

    virtual tmp<volScalarField> pTensile
    (
        const volScalarField& alpha,
        const volScalarField& sigmaC
    ) const;

    virtual tmp<volScalarField> pForceChain
    (
        const volScalarField& alpha,
        const volScalarField& sigmaC
    ) const;

    virtual tmp<volScalarField> pressurePrime
    (
        const volScalarField& alpha,
        const volScalarField& sigmaC
    ) const;

    virtual tmp<volScalarField> dissipationCoeff
    (
        const volScalarField& tauY,
        const volScalarField& WbyX,
        const volScalarField& d
    ) const;
};


} // End namespace cohesionModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif

// ************************************************************************* //
