/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Gu, Ozel, Kolehmainen & Sundaresan (2019), J. Fluid Mech. 860, 318-349:
    the cohesive closures, in the form restated by the public OpenFOAM
    code blastFoam (Heylmun, Vonk & Brewer 2019, Synthetik Applied
    Technologies; its kinetic theory's cohesion model Gu); Askarishahi,
    Salehi & Radl (2022), Ind. Eng. Chem. Res.: their use for Geldart A/C
    powders (capped jamming limit).
\*---------------------------------------------------------------------------*/

#include "GuCohesion.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"
#include "strictEntries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace cohesionModels
{
    defineTypeNameAndDebug(Gu, 0);
    addToRunTimeSelectionTable(cohesionModel, Gu, dictionary);
}
}
}

const Foam::compat::Enum
<
    Foam::kineticTheoryModels::cohesionModels::Gu::jammingLimitType
>
Foam::kineticTheoryModels::cohesionModels::Gu::jammingLimitTypeNames
({
    { jammingLimitType::capped, "capped" },
    { jammingLimitType::unlimited, "unlimited" },
});


const Foam::compat::Enum
<
    Foam::kineticTheoryModels::cohesionModels::Gu::yieldStressLimitType
>
Foam::kineticTheoryModels::cohesionModels::Gu::yieldStressLimitTypeNames
({
    { yieldStressLimitType::held, "held" },
    { yieldStressLimitType::capped, "capped" },
});


const Foam::scalar
Foam::kineticTheoryModels::cohesionModels::Gu::maxStrength = 1e15;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::dictionary&
Foam::kineticTheoryModels::cohesionModels::Gu::coeffsDict() const
{
    const word name(typeName + "Coeffs");
    const dictionary* coeffsPtr = compat::findDict(dict_, name);

    if (!coeffsPtr)
    {
        FatalIOErrorInFunction(dict_)
            << "cohesionModel " << typeName << " needs the sub-dictionary "
            << name << " (N_Bo or Fmax and the prefactors) in "
            << dict_.name() << "; it has no entry " << name;
        for (const entry& e : dict_)
        {
            if (compat::lower(e.keyword()) == compat::lower(name))
            {
                FatalIOError<< " (misspelled as '" << e.keyword() << "'?)";
            }
        }
        FatalIOError<< exit(FatalIOError);
    }

    return *coeffsPtr;
}


void Foam::kineticTheoryModels::cohesionModels::Gu::readCoeffs()
{
    using namespace strictEntries;

    const dictionary& coeffs = coeffsDict();

    checkKnownEntries
    (
        coeffs,
        {
            "N_Bo", "Fmax", "alphaCoh1", "alphaCoh2", "alphaCoh3", "aW",
            "alphaA", "alphaC", "delta", "gammaDotSmall", "fPhiCoeffs",
            "lambertW", "jammingLimit", "yieldStressLimit", "shearStress",
            "scaleBulkViscosity", "cohesiveHeating", "dissipationTerm"
        },
        "cohesionModel " + typeName
    );

    const bool hasBond = coeffs.found("N_Bo");
    const bool hasFmax = coeffs.found("Fmax");

    if (hasBond == hasFmax)
    {
        FatalIOErrorInFunction(coeffs)
            << "Give exactly one of 'N_Bo' (Bond number, >= 0) or 'Fmax'"
            << " (maximum cohesive force [N], >= 0) in " << coeffs.name()
            << (hasBond ? "; both are given" : "; neither is given")
            << exit(FatalIOError);
    }

    // The cohesion strength has a numerical upper bound, far above every
    // powder (the study's N_Bo are <= 3840), so that sigma_c and the
    // closures built on it stay finite (tested at the bound)
    const bounds strength(0, false, maxStrength, false);
    const string strengthReason("the upper bound is numerical");

    useBond_ = hasBond;
    if (useBond_)
    {
        NBo_ = readBounded(coeffs, "N_Bo", strength, strengthReason);
    }
    else
    {
        Fmax_.value() = readBounded(coeffs, "Fmax", strength, strengthReason);
    }

    alphaCoh1_ = readBounded(coeffs, "alphaCoh1", 3e-3, bounds::atLeast(0));
    alphaCoh2_ = readBounded(coeffs, "alphaCoh2", 3e-3, bounds::atLeast(0));
    alphaCoh3_ = readBounded(coeffs, "alphaCoh3", 1, bounds::atLeast(0));
    aW_ = readBounded(coeffs, "aW", 1, bounds::above(0));

    alphaC_.value() = 0.6;
    if (coeffs.readIfPresent("alphaC", alphaC_.value()))
    {
        checkRange
        (
            coeffs, "alphaC", alphaC_.value(),
            bounds(0, true, alphaMax_.value(), false), "", " (alphaMax)"
        );
    }

    alphaA_.value() = 0.5;
    if (coeffs.readIfPresent("alphaA", alphaA_.value()))
    {
        checkRange(coeffs, "alphaA", alphaA_.value(), bounds::above(0));
    }
    if (!(alphaA_.value() < alphaC_.value()))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'alphaA' = " << alphaA_.value() << " in "
            << coeffs.name() << " is out of range: valid is"
            << " 0 < alphaA < alphaC (alphaC = " << alphaC_.value()
            << ", alphaMax = " << alphaMax_.value() << ')'
            << exit(FatalIOError);
    }
    delta_.value() =
        readBounded(coeffs, "delta", 1e-6, bounds(0, true, 0.1, false));
    gammaDotSmall_.value() =
        readBounded(coeffs, "gammaDotSmall", 1e-6, bounds::above(0));

    fPhiCoeffs_ = compat::getOrDefault<FixedList<scalar, 4>>
    (
        coeffs,
        "fPhiCoeffs",
        FixedList<scalar, 4>({5e-4, 4.8e-3, -2.15e-2, 2.49e-2})
    );

    lambertW_ = lambertW::methodNames.getOrDefault
    (
        "lambertW", coeffs, lambertW::method::winitzki
    );
    jammingLimit_ = jammingLimitTypeNames.getOrDefault
    (
        "jammingLimit", coeffs, jammingLimitType::capped
    );
    yieldStressLimit_ = yieldStressLimitTypeNames.getOrDefault
    (
        "yieldStressLimit", coeffs, yieldStressLimitType::held
    );
    shearStress_ = shearStressTypeNames.getOrDefault
    (
        "shearStress", coeffs, shearStressType::kinetic
    );
    scaleBulkViscosity_ = strictEntries::readSwitch
    (
        coeffs, "scaleBulkViscosity", false
    );
    cohesiveHeating_ =
        strictEntries::readSwitch(coeffs, "cohesiveHeating", false);
    dissipationTerm_ = dissipationTermTypeNames.getOrDefault
    (
        "dissipationTerm", coeffs, dissipationTermType::sink
    );
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::fPhi
(
    const volScalarField& alpha
) const
{
    // Horner form of c1 e + c2 e^2 + c3 e^3 + c4 e^4
    const FixedList<scalar, 4>& c = fPhiCoeffs_;
    return alpha*(c[0] + alpha*(c[1] + alpha*(c[2] + alpha*c[3])));
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::jamFactor
(
    const volScalarField& alpha,
    const bool capped
) const
{
    if (capped)
    {
        return pos(alphaC_ - alpha);
    }

    // not capped: a field of ones
    return volScalarField::New
    (
        "jamFactor",
        alpha.mesh(),
        dimensionedScalar("one", dimless, 1.0)
    );
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::distanceToJam
(
    const volScalarField& alpha
) const
{
    return max(alphaC_ - alpha, delta_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::cohesionModels::Gu::Gu
(
    const dictionary& dict,
    const dimensionedScalar& alphaMax
)
:
    cohesionModel(dict, alphaMax),
    useBond_(true),
    NBo_(0),
    Fmax_("Fmax", dimForce, Zero),
    alphaCoh1_(0),
    alphaCoh2_(0),
    alphaCoh3_(0),
    aW_(1),
    alphaA_("alphaA", dimless, 0.5),
    alphaC_("alphaC", dimless, 0.6),
    delta_("delta", dimless, 1e-6),
    gammaDotSmall_("gammaDotSmall", inv(dimTime), 1e-6),
    fPhiCoeffs_(Zero),
    lambertW_(lambertW::method::winitzki),
    jammingLimit_(jammingLimitType::capped),
    yieldStressLimit_(yieldStressLimitType::held),
    shearStress_(shearStressType::kinetic),
    scaleBulkViscosity_(false),
    cohesiveHeating_(false),
    dissipationTerm_(dissipationTermType::sink)
{
    readCoeffs();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::sigmaC
(
    const volScalarField& rho,
    const volScalarField& d,
    const dimensionedScalar& magG
) const
{
    if (useBond_)
    {
        // F_coh,max/d^2 = N_Bo (rho pi d^3/6) |g| / d^2
        return (constant::mathematical::pi/6.0*NBo_)*rho*magG*d;
    }

    return Fmax_/sqr(d);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::tauYield
(
    const volScalarField& alpha,
    const volScalarField& sigmaC
) const
{
    const volScalarField tauY
    (
        "tauY",
        sigmaC*max(fPhi(alpha), scalar(0))/distanceToJam(alpha)
    );

    if (yieldStressLimit_ == yieldStressLimitType::capped)
    {
        return tauY*jamFactor(alpha, true);
    }

    return compat::tmpNew<volScalarField>(tauY);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::WbyX
(
    const volScalarField& Theta,
    const volScalarField& rho,
    const volScalarField& tauY
) const
{
    // Where tau_y = 0 (no cohesion) x is huge and W(x)/x -> 0; the product
    // tau_y W(x)/x is then exactly 0.
    const dimensionedScalar tauSmall("tauSmall", dimPressure, compat::vSmall);
    const volScalarField x("x", aW_*rho*Theta/max(tauY, tauSmall));

    return lambertW::WbyX(x, lambertW_);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::viscosity
(
    const volScalarField& tauY,
    const volScalarField& WbyX,
    const volScalarField& gammaDot
) const
{
    return tauY*WbyX/max(gammaDot, gammaDotSmall_);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::pTensile
(
    const volScalarField& alpha,
    const volScalarField& sigmaC
) const
{
    return
        (-alphaCoh1_)*sigmaC*sqr(alpha)*jamFactor(alpha, pressureCapped());
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::pForceChain
(
    const volScalarField& alpha,
    const volScalarField& sigmaC
) const
{
    return
        alphaCoh2_*sigmaC*sqr(max(alpha - alphaA_, scalar(0)))
       /distanceToJam(alpha)
       *jamFactor(alpha, pressureCapped());
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::pressurePrime
(
    const volScalarField& alpha,
    const volScalarField& sigmaC
) const
{
    // q = (eps_s - eps_a)_+/max(eps_c - eps_s, delta).  Off the bound the
    // derivative of the force-chain term is q(2 + q); on it (denominator held
    // at delta) it is 2 q.  'free' switches between the two.
    const volScalarField q
    (
        "q",
        max(alpha - alphaA_, scalar(0))/distanceToJam(alpha)
    );
    const volScalarField free("free", pos(alphaC_ - alpha - delta_));

    return
        sigmaC
       *(
          - 2*alphaCoh1_*alpha
          + alphaCoh2_*q*(2 + free*q)
        )
       *jamFactor(alpha, pressureCapped());
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::cohesionModels::Gu::dissipationCoeff
(
    const volScalarField& tauY,
    const volScalarField& WbyX,
    const volScalarField& d
) const
{
    return alphaCoh3_*tauY*WbyX/d;
}


bool Foam::kineticTheoryModels::cohesionModels::Gu::read()
{
    readCoeffs();
    return true;
}


// ************************************************************************* //
