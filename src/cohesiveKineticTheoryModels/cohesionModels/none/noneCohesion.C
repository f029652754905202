/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "noneCohesion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace cohesionModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(cohesionModel, none, dictionary);
}
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::none::zero
(
    const volScalarField& f,
    const word& name,
    const dimensionSet& dims
)
{
    return compat::tmpNew<volScalarField>
    (
        IOobject(name, compat::timeName(f.time()), f.mesh()),
        f.mesh(),
        dimensionedScalar(dims, Zero)
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::cohesionModels::none::none
(
    const dictionary& dict,
    const dimensionedScalar& alphaMax
)
:
    cohesionModel(dict, alphaMax)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::none::sigmaC
(
    const volScalarField& rho,
    const volScalarField&,
    const dimensionedScalar&
) const
{
    return zero(rho, "sigmaC", dimPressure);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::none::tauYield
(
    const volScalarField& alpha,
    const volScalarField&
) const
{
    return zero(alpha, "tauYield", dimPressure);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::none::WbyX
(
    const volScalarField& Theta,
    const volScalarField&,
    const volScalarField&
) const
{
    return zero(Theta, "WbyX", dimless);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::none::viscosity
(
    const volScalarField& tauY,
    const volScalarField&,
    const volScalarField&
) const
{
    return zero(tauY, "muCoh", dimPressure*dimTime);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::none::pTensile
(
    const volScalarField& alpha,
    const volScalarField&
) const
{
    return zero(alpha, "pTensile", dimPressure);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::none::pForceChain
(
    const volScalarField& alpha,
    const volScalarField&
) const
{
    return zero(alpha, "pForceChain", dimPressure);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::none::pressurePrime
(
    const volScalarField& alpha,
    const volScalarField&
) const
{
    return zero(alpha, "pCohPrime", dimPressure);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::none::dissipationCoeff
(
    const volScalarField& tauY,
    const volScalarField&,
    const volScalarField&
) const
{
    return zero(tauY, "GammaCohCoeff", dimDensity*dimVelocity/dimTime);
}


// ************************************************************************* //
