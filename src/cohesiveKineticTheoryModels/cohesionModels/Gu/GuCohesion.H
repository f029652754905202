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
-------------------------------------------------------------------------------
Class
    Foam::kineticTheoryModels::cohesionModels::Gu

Description
    Cohesive rheology of Gu, Ozel, Kolehmainen & Sundaresan (2019), as used
    by Askarishahi, Salehi & Radl (2022) for Geldart A/C powders.

    Notation: eps_s solids fraction, Theta granular temperature, rho_s and
    d_p particle density and diameter, gammaDot = sqrt(2 S:S), S = dev(D).

    Cohesive stress scale (F_coh,max = N_Bo m_p |g|, m_p = rho_s pi d_p^3/6):
    \f[
        sigma_c = F_{coh,max}/d_p^2 = (\pi/6) N_{Bo} \rho_s |g| d_p
    \f]

    Yield stress, with f_phi(e) = c1 e + c2 e^2 + c3 e^3 + c4 e^4:
    \f[
        tau_y = sigma_c max(f_\phi(eps_s), 0)/max(eps_c - eps_s, delta)
    \f]
    yieldStressLimit held (default): the formula above everywhere (tau_y
    rises to sigma_c f_phi/delta at eps_c and stays there); capped:
    tau_y = 0 for eps_s >= eps_c, as the capped p_coh (unsettled, issue 13:
    the study states the cap for the pressure only).

    Agitation ratio and Lambert-W weakening (Foam::lambertW):
    \f[
        x = a_w \rho_s \Theta / tau_y,   \qquad  W(x)/x \in (0, 1]
    \f]

    Cohesive shear viscosity (added to the kinetic one):
    \f[
        mu_coh = tau_y (W(x)/x) / max(gammaDot, gammaDot_{small})
    \f]

    Cohesive pressure, tensile plus force-chain parts:
    \f[
        p_coh = - alpha_1 sigma_c eps_s^2
                + alpha_2 sigma_c (eps_s - eps_a)_+^2
                  / max(eps_c - eps_s, delta)
    \f]
    jammingLimit capped (the study's choice): p_coh = 0 for eps_s >= eps_c;
    unlimited: the formula is kept beyond eps_c with the bounded denominator.

    Its derivative, q = (eps_s - eps_a)_+/(eps_c - eps_s):
    \f[
        dp_coh/deps_s = sigma_c [-2 alpha_1 eps_s + alpha_2 q (2 + q)]
    \f]
    Where the denominator is held at delta the derivative of the bounded
    expression, 2 alpha_2 sigma_c (eps_s - eps_a)/delta, is used (project
    choice: pPrime is then the exact derivative of the p_coh in use).  The
    jump of the capped p_coh at eps_c is not differentiated (pPrime = 0 above).

    Cohesive dissipation (a sink in the granular-temperature equation):
    \f[
        Gamma_coh = alpha_3 tau_y (W(x)/x) sqrt(Theta) / d_p
    \f]

    What is published and what is ours: the structure of every closure
    follows Gu et al. (2019) as restated by blastFoam's kinetic-theory
    cohesion model Gu (the paper itself was not consulted,
    see docs/model.md); the f_phi polynomial, the
    prefactor names and defaults are those of that restatement.  Project
    choices: the bounds delta and gammaDot_small, the derivative at the
    bound, W(x)/x at x = 0 and infinity, the implicit linearisation of
    Gamma_coh (in cohesiveKineticTheoryModel) and every default below.

Usage
    In RAS/kineticTheoryCoeffs of turbulenceProperties.<phase>:
    \verbatim
        cohesionModel   Gu;
        GuCoeffs
        {
            N_Bo            960;      // Bond number (0 <= N_Bo <= 1e15);
                                      // or Fmax [N] (same bounds), not both
            alphaCoh1       3e-3;     // tensile prefactor (>= 0)
            alphaCoh2       3e-3;     // force-chain prefactor (>= 0)
            alphaCoh3       1;        // dissipation prefactor (>= 0)
            aW              1;        // agitation prefactor (> 0)
            alphaA          0.5;      // force-chain onset eps_a
            alphaC          0.6;      // jamming eps_c
                                      // (eps_a < eps_c <= alphaMax)
            delta           1e-6;     // lower bound of eps_c - eps_s (> 0)
            gammaDotSmall   1e-6;     // lower bound of gammaDot [1/s] (> 0)
            fPhiCoeffs      (5e-4 4.8e-3 -2.15e-2 2.49e-2);
            lambertW        winitzki; // winitzki | exact
            jammingLimit    capped;   // capped | unlimited
            yieldStressLimit held;    // held | capped (tau_y above eps_c)
            shearStress     kinetic;  // kinetic | total  (diagnostic R_tau)
            scaleBulkViscosity off;   // scale Lun's bulk viscosity too
            cohesiveHeating off;      // cohesive shear stress heats Theta
            dissipationTerm sink;     // alpha_coh,3 term: sink | source |
                                      // boundedSource | off
            notes           { }       // anything: ignored (your notes)
        }
    \endverbatim
    GuCoeffs is required.  Any other entry in it is an error that lists the
    valid ones (Foam::strictEntries), so that a typo cannot silently leave a
    default in place; keep remarks in 'notes'.  Each range above is checked
    as written.

    References:
    \verbatim
        Gu, Y., Ozel, A., Kolehmainen, J., Sundaresan, S. (2019).
        Computationally generated constitutive models for particle phase
        rheology in gas-fluidized suspensions.
        Journal of Fluid Mechanics 860, 318-349.

        Askarishahi, M., Salehi, M.-S., Radl, S. (2022).
        Capability of the TFM approach to predict fluidization of cohesive
        powders. Industrial & Engineering Chemistry Research.
    \endverbatim

SourceFiles
    GuCohesion.C

\*---------------------------------------------------------------------------*/

#ifndef GuCohesion_H
#define GuCohesion_H

#include "cohesionModel.H"
#include "lambertW.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace cohesionModels
{

class Gu
:
    public cohesionModel
{
public:

    //- Treatment of the cohesive pressure at and above eps_c
    enum class jammingLimitType
    {
        capped,     //!< p_coh = 0 for eps_s >= eps_c (the study)
        unlimited   //!< formula kept, eps_c - eps_s bounded by delta
    };

    static const compat::Enum<jammingLimitType> jammingLimitTypeNames;

    //- Treatment of the yield stress at and above eps_c (unsettled: the
    //  study states the cap for the pressure only, issue 13)
    enum class yieldStressLimitType
    {
        held,       //!< formula kept, eps_c - eps_s bounded by delta
                    //   (default: tau_y keeps rising to sigma_c f/delta)
        capped      //!< tau_y = 0 for eps_s >= eps_c, like the capped
                    //   pressure (friction alone carries the jammed bed)
    };

    static const compat::Enum<yieldStressLimitType> yieldStressLimitTypeNames;

    //- Upper bound of N_Bo and of Fmax [N] (numerical: sigma_c and the
    //  closures stay finite; no powder comes near it)
    static const scalar maxStrength;


private:

    // Private Data

        //- Cohesion given as Bond number (true) or as Fmax (false)
        bool useBond_;

        //- Bond number N_Bo [-]
        scalar NBo_;

        //- Maximum cohesive force F_coh,max [N]
        dimensionedScalar Fmax_;

        scalar alphaCoh1_;
        scalar alphaCoh2_;
        scalar alphaCoh3_;
        scalar aW_;
        dimensionedScalar alphaA_;
        dimensionedScalar alphaC_;
        dimensionedScalar delta_;
        dimensionedScalar gammaDotSmall_;
        FixedList<scalar, 4> fPhiCoeffs_;
        lambertW::method lambertW_;
        jammingLimitType jammingLimit_;
        yieldStressLimitType yieldStressLimit_;
        shearStressType shearStress_;
        bool scaleBulkViscosity_;
        bool cohesiveHeating_;
        dissipationTermType dissipationTerm_;


    // Private Member Functions

        //- Read and check every coefficient
        void readCoeffs();

        //- The GuCoeffs sub-dictionary (required: a misspelled one is
        //  reported as missing, not read as the parent dictionary)
        const dictionary& coeffsDict() const;

        //- f_phi(eps_s)
        tmp<volScalarField> fPhi(const volScalarField& alpha) const;

        //- 1 below eps_c and 0 at and above it when capped, 1 everywhere
        //  otherwise
        tmp<volScalarField> jamFactor
        (
            const volScalarField& alpha,
            const bool capped
        ) const;

        //- Whether p_coh (and pPrime) vanish at and above eps_c
        bool pressureCapped() const
        {
            return jammingLimit_ == jammingLimitType::capped;
        }

        //- max(eps_c - eps_s, delta)
        tmp<volScalarField> distanceToJam(const volScalarField& alpha) const;


public:

    TypeName("Gu");

    Gu(const dictionary& dict, const dimensionedScalar& alphaMax);

    virtual ~Gu() = default;


    // Member Functions

        virtual bool active() const
        {
            return true;
        }

        virtual shearStressType shearStress() const
        {
            return shearStress_;
        }

        virtual bool scaleBulkViscosity() const
        {
            return scaleBulkViscosity_;
        }

        virtual bool cohesiveHeating() const
        {
            return cohesiveHeating_;
        }

        virtual dissipationTermType dissipationTerm() const
        {
            return dissipationTerm_;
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

        virtual bool read();
};


} // End namespace cohesionModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif

// ************************************************************************* //
