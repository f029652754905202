/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "cohesionModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
    defineTypeNameAndDebug(cohesionModel, 0);
    defineRunTimeSelectionTable(cohesionModel, dictionary);
}
}

const Foam::compat::Enum
<
    Foam::kineticTheoryModels::cohesionModel::shearStressType
>
Foam::kineticTheoryModels::cohesionModel::shearStressTypeNames
({
    { shearStressType::kinetic, "kinetic" },
    { shearStressType::total, "total" },
});


const Foam::compat::Enum
<
    Foam::kineticTheoryModels::cohesionModel::dissipationTermType
>
Foam::kineticTheoryModels::cohesionModel::dissipationTermTypeNames
({
    { dissipationTermType::sink, "sink" },
    { dissipationTermType::source, "source" },
    { dissipationTermType::boundedSource, "boundedSource" },
    { dissipationTermType::off, "off" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::cohesionModel::cohesionModel
(
    const dictionary& dict,
    const dimensionedScalar& alphaMax
)
:
    dict_(dict),
    alphaMax_(alphaMax)
{}


// * * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::kineticTheoryModels::cohesionModel>
Foam::kineticTheoryModels::cohesionModel::New
(
    const dictionary& dict,
    const dimensionedScalar& alphaMax
)
{
    // Required: a missing (or misspelled) entry must not quietly run the
    // case without cohesion
    if (!dict.found("cohesionModel"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'cohesionModel' is missing in " << dict.name()
            << ": the cohesive kinetic theory needs it; valid cohesionModel"
            << " types are "
            << compat::flatOutput(dictionaryConstructorTablePtr_->sortedToc())
            << " ('none': the stock kinetic theory, nothing added)"
            << exit(FatalIOError);
    }

    const word modelType(compat::get<word>(dict, "cohesionModel"));

    Info<< "Selecting cohesionModel " << modelType << endl;

    if (!dictionaryConstructorTablePtr_->found(modelType))
    {
        FatalIOErrorInLookupCompat
        (
            dict,
            "cohesionModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<cohesionModel>
    (
        (*dictionaryConstructorTablePtr_)[modelType](dict, alphaMax)
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModel::pressure
(
    const volScalarField& alpha,
    const volScalarField& sigmaC
) const
{
    return pTensile(alpha, sigmaC) + pForceChain(alpha, sigmaC);
}


void Foam::kineticTheoryModels::cohesionModel::thetaSource
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volScalarField& Theta,
    const volScalarField& sigmaC,
    const volScalarField& d,
    const volSymmTensorField& D,
    const volScalarField& nuCoh,
    tmp<volScalarField>& Sp,
    tmp<volScalarField>& Su
) const
{
    const dimensionedScalar ThetaSmall("ThetaSmall", Theta.dimensions(), 1e-6);
    const volScalarField ThetaSqrt("sqrtTheta", sqrt(Theta));

    // The alpha_coh,3 term's coefficient (not formed when the term is off)
    const auto K = [&]()
    {
        const volScalarField tauY(tauYield(alpha, sigmaC));
        return dissipationCoeff(tauY, WbyX(Theta, rho, tauY), d);
    };

    // The work of the cohesive shear stress (>= 0): the mean flow's loss to
    // it, which becomes pseudo-thermal energy as the kinetic-collisional
    // stress's does; in a bed that does not deform no bond is broken.
    // Formed once, when a reading uses it
    tmp<volScalarField> tWork;
    if
    (
        cohesiveHeating()
     || dissipationTerm() == dissipationTermType::boundedSource
    )
    {
        tWork = (2.0*rho*nuCoh)*(dev(D) && D);
    }

    // The work of the cohesive pressure
    Su = -pressure(alpha, sigmaC)*tr(D);
    Sp.clear();

    switch (dissipationTerm())
    {
        case dissipationTermType::sink:
        {
            Sp = -K()/(ThetaSqrt + sqrt(ThetaSmall));
            break;
        }
        case dissipationTermType::source:
        {
            Su.ref() += K()*ThetaSqrt;
            break;
        }
        case dissipationTermType::boundedSource:
        {
            Su.ref() += min(K()*ThetaSqrt, tWork());
            break;
        }
        case dissipationTermType::off:
        {
            break;
        }
    }

    if (cohesiveHeating())
    {
        Su.ref() += tWork();
    }
}


// ************************************************************************* //
