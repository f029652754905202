/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    The cohesive terms of Gu et al. (2019), J. Fluid Mech. 860, added to
    OpenFOAM-12's kinetic theory (applications/modules/multiphaseEuler/
    momentumTransportModels/kineticTheoryModels), which is used unchanged
    (derived from, its header included at build time).
-------------------------------------------------------------------------------
Class
    Foam::RASModels::cohesiveKineticTheoryModel (OpenFOAM-12)

Description
    The cohesive kinetic theory of src/cohesiveKineticTheoryModels (v1912)
    for OpenFOAM-12's multiphaseEuler: OpenFOAM-12's kineticTheoryModel
    with the run-time selectable cohesion models (none, Gu) of the v1912
    library, compiled from the same sources (src/compat).

    What the cohesion adds, as in v1912 (docs/model.md):
    - the cohesive viscosity mu_coh to the shear viscosity of the momentum
      equation, limited with the frictional one by maxNut;
    - d p_coh/d eps_s (negative in tension) to pPrimef(), the only use of
      the particle pressure by multiphaseEuler (phase-pressure flux and
      the implicit phase-pressure diffusion of the phase-fraction equation);
    - in the granular-temperature equation (equilibrium off): the sink
      Gamma_coh = K sqrt(Theta), implicit as K Theta/(sqrt(Theta) +
      sqrt(ThetaSmall)), or the explicit source / nothing (dissipationTerm),
      the pressure work -p_coh tr(D), and with cohesiveHeating the work of
      the cohesive shear stress.

    How, since OpenFOAM-12's kineticTheoryModel keeps its data (Theta,
    lambda, gs0, nuFric, the sub-models, e, maxNut) private and builds and
    solves the Theta equation inside its one correct():
    - the viscosity: after the stock correct(), nu_coh is added to nut_
      (protected in eddyViscosity), which the stock divDevTau(), devTau()
      and sigma() use.  The stock correct() has already limited nu_KT and
      nu_fric by maxNut, so nu_coh is limited to what is left: the total
      min(nu_KT + nu_fric + nu_coh, maxNut) is v1912's, only where the limit
      acts does friction come before cohesion (v1912: the reverse).
    - pPrimef(): the stock value plus the interpolate of the cohesive part
      (same scheme name, zero on non-coupled patches); round-off from
      interpolating the sum.  Its non-negative part while the solver
      module cohesiveMultiphaseEuler solves the phase fractions
      (setPhasePressureDiffusivity; the tension-stable phase pressure),
      or in the twoPhaseEulerFoam form the face value that makes
      multiphaseEuler's operator v1912's: from the cell pPrime, which the
      stock model keeps private, rebuilt from copies of its radial and
      frictional sub-models (selected by the same entries; checked once
      against the stock pPrimef).
    - the Theta terms: the stock equation calls fvModels.source(alpha, rho,
      Theta) before it is relaxed and solved, so they are added by the
      fvModel cohesiveKineticTheorySource (constant/fvModels), which asks
      this model for them.  Without it a cohesive non-equilibrium run is a
      fatal error at the first correct(), not a silently different model.
    - nut() (heat transport, nuEff) returns nut_ without nu_coh, as v1912's
      mut() (project choice, see the v1912 class).

    With cohesionModel none nothing is added: every field is the stock
    kinetic theory's bit for bit.

    - the Gu switch scaleBulkViscosity: v1912 scales Lun's bulk viscosity
      lambda by (mu_KT + mu_coh)/mu_KT in the stress (not in the Theta
      equation, whose stress work uses the unscaled lambda on v1912 too).
      The stock lambda is private but registered (kineticTheory:lambda),
      so its cohesive part lambda mu_coh/mu_KT (lambdaCoh_, from this
      correct(), with the stock mu_KT after its maxNut limit) is added to
      the stress in sigma(), devTau() and divDevTau(), the same terms the
      stock functions hold for lambda.  With the switch off they are the
      stock functions.  The total lambda is written as the diagnostic
      lambda.<phase> (v1912 writes the same field for its restarts).

    Not available on OpenFOAM-12: the diagnostic ps (it needs the private
    frictional sub-model).  The diagnostics tauYield, pTensile, tauShear,
    Rtau, gammaDot and pCompressive (<field>.<phase>; pCompressive from a
    copy of the granular-pressure model selected by the same entry, with
    the stock gs0) are, and are registered for the function objects.

Usage
    constant/momentumTransport.particles:
    \verbatim
        simulationType RAS;
        RAS
        {
            model           cohesiveKineticTheory;
            turbulence      on;
            printCoeffs     on;
            cohesiveKineticTheoryCoeffs
            {
                ... the stock kineticTheoryCoeffs entries ...
                cohesionModel    Gu;
                writeDiagnostics on;
                GuCoeffs { N_Bo 960; alphaCoh1 5e-2; }
            }
        }
    \endverbatim
    constant/fvModels:
    \verbatim
        cohesiveTheta
        {
            type    cohesiveKineticTheorySource;
            libs    ("libcohesiveKineticTheoryModels.so");
            phase   particles;
        }
    \endverbatim

SourceFiles
    cohesiveKineticTheoryModel.C

\*---------------------------------------------------------------------------*/

#ifndef cohesiveKineticTheoryModelOF12_H
#define cohesiveKineticTheoryModelOF12_H

#include "kineticTheoryModel.H"
#include "cohesionModel.H"
#include "radialModel.H"
#include "frictionalStressModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

/*---------------------------------------------------------------------------*\
                 Class cohesiveKineticTheoryModel Declaration
\*---------------------------------------------------------------------------*/

class cohesiveKineticTheoryModel
:
    public kineticTheoryModel
{
public:

    //- How pPrimef() forms the diffusivity of the implicit phase-pressure
    //  operator, so that multiphaseEuler's alphaDByAf = alpha_f rA_f
    //  pPrimef() is
    //  - multiphaseEuler:   alpha_f rA_f max(pPrimef, 0), OpenFOAM-12's
    //                       operator with the tensile part taken out;
    //  - twoPhaseEulerFoam: alpha_f (1 - alpha)_f (rA max(pPrime, 0))_f,
    //                       v1912's cohesiveTwoPhaseEulerFoam operator
    //                       (twoPhaseSystem::solve: alpha1_f alpha2_f
    //                       pPrimeByA, pPrimeByA interpolated from cells)
    enum class phasePressureForm
    {
        multiphaseEuler,
        twoPhaseEulerFoam
    };

    static const compat::Enum<phasePressureForm> phasePressureFormNames;


private:

    // Private Data

        //- The particle phase (kineticTheoryModel's reference is private)
        const phaseModel& phase_;

        //- Cohesive closures
        autoPtr<kineticTheoryModels::cohesionModel> cohesionModel_;

        // Stock coefficients this class needs too (private in the base),
        // read from the same dictionary

            Switch equilibrium_;
            dimensionedScalar maxNut_;

            //- Coefficient of restitution and granular-pressure model,
            //  for the diagnostic pCompressive (the base's are private):
            //  the same entries, so the same model and value
            dimensionedScalar e_;
            autoPtr<kineticTheoryModels::granularPressureModel>
                granularPressureModel_;

        Switch writeDiagnostics_;

        //- The part of nut_ that is the cohesive viscosity (after maxNut)
        volScalarField nuCoh_;

        //- Cohesive stress scale sigma_c [Pa]
        volScalarField sigmaC_;

        //- The cohesive part of the bulk viscosity, lambda mu_coh/mu_KT
        //  (scaleBulkViscosity on; else zero and unused)
        volScalarField lambdaCoh_;

        //- Was the Theta source applied in this correct()?
        mutable bool thetaSourceApplied_;

        //- Is pPrimef() the diffusivity of the implicit phase-pressure
        //  operator (its non-negative part) rather than the force's?
        mutable bool phasePressureDiffusivity_;

        //- The diffusivity's form, and this phase's 1/A of the momentum
        //  equation (twoPhaseEulerFoam form), while it is on
        mutable phasePressureForm phasePressureForm_;
        mutable const volScalarField* rAPtr_;

        //- Copies of the stock radial-distribution and frictional models
        //  selected by the same entries (the base's are private), and the
        //  stock alphaMinFriction, for the cell pPrime of the
        //  twoPhaseEulerFoam form; made at its first use
        mutable autoPtr<kineticTheoryModels::radialModel> radialModel_;
        mutable autoPtr<kineticTheoryModels::frictionalStressModel>
            frictionalStressModel_;
        dimensionedScalar alphaMinFriction_;

        // Diagnostics

            volScalarField tauYield_;
            volScalarField pTensile_;
            volScalarField tauShear_;
            volScalarField Rtau_;
            volScalarField gammaDot_;

            //- The total bulk viscosity, the stock lambda + lambdaCoh_
            //  (written with the diagnostics when scaleBulkViscosity is on)
            volScalarField lambdaTotal_;

            //- p_kt + p_fc: the compressive part of v1912's p_s (the
            //  function objects' tensile cells are pTensile + pCompressive
            //  < 0); registered always, written with the diagnostics
            volScalarField pCompressive_;


    // Private Member Functions

        //- The cell d p_s/d eps_s the stock pPrimef() interpolates (the
        //  base's pPrime() is private): from the copied sub-models, checked
        //  once against the stock pPrimef()
        tmp<volScalarField> stockPPrime() const;

        //- The cohesive part of the cell d p_s/d eps_s, zero on
        //  non-coupled patches (no particle-pressure flux through them)
        tmp<volScalarField> cohesivePPrime() const;

        //- A zero field of this phase named <name>.<phase>
        volScalarField phaseField
        (
            const word& name,
            const dimensionSet& dims,
            const IOobject::readOption rOpt = IOobject::NO_READ,
            const IOobject::writeOption wOpt = IOobject::NO_WRITE
        ) const;

        //- The user's coefficient dictionary
        const dictionary& userCoeffs() const;

        //- Fatal for unknown entries and coefficients out of range
        void checkCoeffs() const;

        //- |g| from the registry
        dimensionedScalar magG() const;

        //- Recompute sigma_c from the phase's density and diameter
        void updateSigmaC();

        //- A field the stock model registers, kineticTheory:<name>.<phase>
        const volScalarField& stockField(const word& name) const;

        //- Is scaleBulkViscosity on (and the cohesion active)?
        bool scaleBulkViscosity() const;

        //- The diagnostic fields from the current state
        void updateDiagnostics
        (
            const volScalarField& alpha,
            const volScalarField& muKT,
            const volScalarField& muCoh
        );


public:

    //- Runtime type information
    TypeName("cohesiveKineticTheory");


    // Constructors

        cohesiveKineticTheoryModel
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            const volVectorField& U,
            const surfaceScalarField& alphaRhoPhi,
            const surfaceScalarField& phi,
            const viscosity& viscosity,
            const word& type = typeName
        );

        //- No copy construct
        cohesiveKineticTheoryModel(const cohesiveKineticTheoryModel&) = delete;


    //- Destructor
    virtual ~cohesiveKineticTheoryModel() = default;


    // Member Functions

        //- The cohesion model
        const kineticTheoryModels::cohesionModel& cohesion() const
        {
            return *cohesionModel_;
        }

        //- Granular temperature (the stock model's field)
        const volScalarField& Theta() const;

        //- Add the cohesive terms of the granular-temperature equation to
        //  eqn, a source on its right-hand side (cohesiveKineticTheorySource)
        void addThetaSource
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            const volScalarField& Theta,
            fvMatrix<scalar>& eqn
        ) const;

        //- Re-read the coefficients
        virtual bool read();

        //- Eddy viscosity without the cohesive part (heat transport)
        virtual tmp<volScalarField> nut() const;

        //- nut() on a patch
        virtual tmp<scalarField> nut(const label patchi) const;

        //- Face d p_s/d eps_s including the cohesive part; while
        //  setPhasePressureDiffusivity, the diffusivity of that form
        virtual tmp<surfaceScalarField> pPrimef() const;

        //- Stress (kinematic), with the cohesive part of the bulk viscosity
        virtual tmp<volSymmTensorField> sigma() const;

        //- Effective stress, with the cohesive part of the bulk viscosity
        virtual tmp<volSymmTensorField> devTau() const;

        //- Divergence of the effective stress, with the cohesive part of
        //  the bulk viscosity
        virtual tmp<fvVectorMatrix> divDevTau(volVectorField& U) const;

        //- Make pPrimef() the diffusivity of the implicit phase-pressure
        //  operator in the given form (on), or the phase-pressure force's
        //  full value (unset, the default).  rA, this phase's 1/A, is
        //  needed by the twoPhaseEulerFoam form and must outlive the
        //  unset.  multiphaseEuler takes both from the one pPrimef(): the
        //  solver module cohesiveMultiphaseEuler sets it around its
        //  phase-fraction solve (the only use of the diffusivity), so that
        //  tension stays explicit in the flux and the implicit operator
        //  diagonally dominant.
        void setPhasePressureDiffusivity
        (
            const phasePressureForm form,
            const volScalarField* rA
        ) const
        {
            phasePressureDiffusivity_ = true;
            phasePressureForm_ = form;
            rAPtr_ = rA;
        }

        //- Back to the force's pPrimef()
        void unsetPhasePressureDiffusivity() const
        {
            phasePressureDiffusivity_ = false;
            rAPtr_ = nullptr;
        }

        //- The stock correct(), then the cohesive viscosity and diagnostics
        virtual void correct();


    // Member Operators

        //- No copy assignment
        void operator=(const cohesiveKineticTheoryModel&) = delete;
};


} // End namespace RASModels
} // End namespace Foam

#endif

// ************************************************************************* //
