/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Gu et al. (2019), J. Fluid Mech. 860: the set of cohesive closures.
-------------------------------------------------------------------------------
Class
    Foam::kineticTheoryModels::cohesionModel

Description
    Run-time selectable cohesive closures added to the kinetic theory of
    granular flow (KTGF) by Foam::RASModels::cohesiveKineticTheoryModel.

    A cohesion model supplies, from the solids fraction eps_s, the granular
    temperature Theta, the shear rate gammaDot and the cohesive stress scale
    sigma_c = F_coh,max/d_p^2:

        tauYield       yield stress tau_y                          [Pa]
        WbyX           W(x)/x of the agitation ratio x             [-]
        viscosity      cohesive shear viscosity mu_coh             [Pa s]
        pTensile       tensile part of the cohesive pressure       [Pa]
        pForceChain    force-chain (compressive) part              [Pa]
        pressurePrime  d p_coh/d eps_s                             [Pa]
        dissipation    sink of pseudo-thermal energy Gamma_coh     [W/m^3]
                       as a coefficient K with Gamma_coh = K sqrt(Theta)

    The kinetic-theory model adds these to the stock sub-models it selects;
    with "none" nothing is added and the stock KTGF is recovered exactly.

    Dictionary (inside kineticTheoryCoeffs):
    \verbatim
        cohesionModel   Gu;        // none | Gu (required)
        GuCoeffs { ... }           // see cohesionModels::Gu
    \endverbatim

SourceFiles
    cohesionModel.C

\*---------------------------------------------------------------------------*/

#ifndef cohesionModel_H
#define cohesionModel_H

#include "dictionary.H"
#include "volFields.H"
#include "dimensionedTypes.H"
#include "runTimeSelectionTables.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{

/*---------------------------------------------------------------------------*\
                        Class cohesionModel Declaration
\*---------------------------------------------------------------------------*/

class cohesionModel
{
public:

    //- Which viscosity defines the shear stress tau_shear = mu gammaDot of
    //  the diagnostic R_tau = tau_shear/tau_y (frictional viscosity is
    //  excluded in both)
    enum class shearStressType
    {
        kinetic,    //!< mu_KT alone (default; consistent with the study)
        total       //!< mu_KT + mu_coh
    };

    static const compat::Enum<shearStressType> shearStressTypeNames;

    //- What the alpha_coh,3 term does to the pseudo-thermal energy: a sink
    //  (Gu et al. as restated in docs/model.md, the default), a source (the
    //  sign of a public implementation, blastFoam's cohesionModel/Gu), the
    //  source bounded by the work of the cohesive shear stress (a broken
    //  bond cannot release more agitation than the work done to break it:
    //  the unbounded source makes Theta ~ tau_y/(rho_s eps_s), which runs
    //  away near jamming, docs/model-identification.md) or nothing; an
    //  unsettled reading (issue 13), hence a switch
    enum class dissipationTermType
    {
        sink,
        source,
        boundedSource,
        off
    };

    static const compat::Enum<dissipationTermType>
        dissipationTermTypeNames;


protected:

    // Protected Data

        //- The kinetic theory's coefficient dictionary
        const dictionary& dict_;

        //- Maximum packing of the kinetic theory (bounds eps_c)
        const dimensionedScalar alphaMax_;


public:

    //- Runtime type information
    TypeName("cohesionModel");

    // Declare runtime constructor selection table
    declareRunTimeSelectionTable
    (
        autoPtr,
        cohesionModel,
        dictionary,
        (
            const dictionary& dict,
            const dimensionedScalar& alphaMax
        ),
        (dict, alphaMax)
    );


    // Constructors

        //- Construct from the kinetic theory's coefficient dictionary
        cohesionModel
        (
            const dictionary& dict,
            const dimensionedScalar& alphaMax
        );

        //- No copy construct
        cohesionModel(const cohesionModel&) = delete;

        //- No copy assignment
        void operator=(const cohesionModel&) = delete;


    // Selectors

        //- Select by the 'cohesionModel' entry of dict (required)
        static autoPtr<cohesionModel> New
        (
            const dictionary& dict,
            const dimensionedScalar& alphaMax
        );


    //- Destructor
    virtual ~cohesionModel() = default;


    // Member Functions

        //- False when the model adds nothing (none)
        virtual bool active() const = 0;

        //- Which viscosity the diagnostic shear stress uses
        virtual shearStressType shearStress() const
        {
            return shearStressType::kinetic;
        }

        //- Scale the Lun bulk viscosity like the shear part
        virtual bool scaleBulkViscosity() const
        {
            return false;
        }

        //- Does the cohesive shear stress do work on the pseudo-thermal
        //  energy (as the kinetic-collisional stress does)?
        virtual bool cohesiveHeating() const
        {
            return false;
        }

        //- The alpha_coh,3 term: sink, source or off
        virtual dissipationTermType dissipationTerm() const
        {
            return dissipationTermType::sink;
        }

        //- Cohesive stress scale sigma_c = F_coh,max/d_p^2 [Pa]
        virtual tmp<volScalarField> sigmaC
        (
            const volScalarField& rho,
            const volScalarField& d,
            const dimensionedScalar& magG
        ) const = 0;

        //- Yield stress tau_y [Pa]
        virtual tmp<volScalarField> tauYield
        (
            const volScalarField& alpha,
            const volScalarField& sigmaC
        ) const = 0;

        //- W(x)/x of the agitation ratio x = a_w rho Theta/tau_y [-]
        virtual tmp<volScalarField> WbyX
        (
            const volScalarField& Theta,
            const volScalarField& rho,
            const volScalarField& tauY
        ) const = 0;

        //- Cohesive shear viscosity mu_coh [Pa s]
        virtual tmp<volScalarField> viscosity
        (
            const volScalarField& tauY,
            const volScalarField& WbyX,
            const volScalarField& gammaDot
        ) const = 0;

        //- Tensile part of the cohesive pressure [Pa] (<= 0)
        virtual tmp<volScalarField> pTensile
        (
            const volScalarField& alpha,
            const volScalarField& sigmaC
        ) const = 0;

        //- Force-chain part of the cohesive pressure [Pa] (>= 0)
        virtual tmp<volScalarField> pForceChain
        (
            const volScalarField& alpha,
            const volScalarField& sigmaC
        ) const = 0;

        //- Cohesive pressure p_coh = pTensile + pForceChain [Pa]
        tmp<volScalarField> pressure
        (
            const volScalarField& alpha,
            const volScalarField& sigmaC
        ) const;

        //- Derivative d p_coh/d eps_s [Pa]
        virtual tmp<volScalarField> pressurePrime
        (
            const volScalarField& alpha,
            const volScalarField& sigmaC
        ) const = 0;

        //- Coefficient K of the cohesive dissipation Gamma_coh = K sqrt(Theta)
        //  [kg/m^2/s^2] (with sqrt(Theta) in m/s, Gamma_coh in W/m^3)
        virtual tmp<volScalarField> dissipationCoeff
        (
            const volScalarField& tauY,
            const volScalarField& WbyX,
            const volScalarField& d
        ) const = 0;

        //- The cohesive terms of the granular-temperature equation, a
        //  source S = Sp Theta + Su on its right-hand side [W/m^3]:
        //  the alpha_coh,3 term K sqrt(Theta) as dissipationTerm() says
        //  (sink: in Sp, implicit, regularised like the stock J2 term;
        //  source: in Su, explicit, a positive source needs no
        //  linearisation; boundedSource: in Su, at most the cohesive shear
        //  stress's work; off: nothing), the work of the cohesive pressure
        //  -p_coh tr(D), and with cohesiveHeating() the cohesive shear
        //  stress's work rho nu_coh 2 dev(D):D (nuCoh: the cohesive
        //  viscosity the momentum equations used, after the maxNut limit).
        //  One definition for the Theta equations of both platforms; Sp is
        //  left empty unless the term is a sink.
        void thetaSource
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
        ) const;

        //- Re-read the coefficients
        virtual bool read()
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
