/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    This file is derivative work of OpenFOAM: it follows, in OpenFOAM v1912,
        applications/solvers/multiphase/twoPhaseEulerFoam/
        phaseCompressibleTurbulenceModels/kineticTheoryModels/
        kineticTheoryModel/kineticTheoryModel.H
    (Copyright (C) 2011-2016 OpenFOAM Foundation).

Provenance
    The stock KTGF (Lun et al. 1984; Gidaspow 1994; van Wachem 2000, as in
    OpenFOAM v1912); the cohesive terms of Gu et al. (2019), J. Fluid Mech.
    860.
-------------------------------------------------------------------------------
Class
    Foam::RASModels::cohesiveKineticTheoryModel

Description
    Kinetic theory of granular flow (KTGF) for the particle phase of
    twoPhaseEulerFoam, with run-time selectable cohesive closures
    (Foam::kineticTheoryModels::cohesionModel: none, Gu).

    The KTGF part uses the stock sub-models by name, from the same
    dictionary as the stock kineticTheory model: viscosityModel,
    conductivityModel, radialModel, granularPressureModel,
    frictionalStressModel, equilibrium, e, alphaMax, alphaMinFriction,
    residualAlpha, maxNut.  The coefficients are read from
    RAS/kineticTheoryCoeffs (not cohesiveKineticTheoryCoeffs) because the
    stock Johnson-Jackson wall conditions read alphaMax from there: a case
    switches between the two models by the RASModel name alone.

    With cohesion (Askarishahi et al. 2022, Gu et al. 2019):
    \f[
        p_s   = p_KT(eps_s, Theta) + p_coh(eps_s) + p_fric
        pPrime = dp_KT/deps_s + dp_coh/deps_s + dp_fric/deps_s  (may be < 0)
        mu_s  = mu_KT + mu_coh + mu_fric  (limited by maxNut as in stock)
    \f]
    and in the granular-temperature equation (non-equilibrium) the sink
    Gamma_coh and the pressure work -p_coh tr(D) are added to the stock
    terms.  Gamma_coh = K sqrt(Theta) is treated implicitly as
    K Theta/(sqrt(Theta) + sqrt(ThetaSmall)), ThetaSmall = 1e-6 m^2/s^2, the
    regularisation the stock model uses for its J2 term (project choice).
    The cohesive stress does not enter the viscous production tau:grad(U)
    of Theta (project choice: as in the stock model, only the collisional-
    kinetic stress produces pseudo-thermal energy).  With equilibrium on,
    Theta is the stock algebraic value: the cohesive viscosity and pressure
    still act, the cohesive dissipation and pressure work do not.

    Heat transport: twoPhaseEulerFoam gives the particle energy equation the
    eddy diffusivity mut/Prt of the phase's turbulence model.  mut() here
    is rho (nu_KT + nu_fric), without the cohesive viscosity (project
    choice): mu_coh is the plastic stress of contacts and agglomerates
    (large where the bed barely shears, mu_coh ~ tau_y/gammaDot), not a
    transport of enthalpy by velocity fluctuations.  Counting it made the
    particle energy equation so stiff that its solver needed 6 times the
    stock iterations (callgrind, liBed2D preview, N_Bo 960), which was most
    of the cost of cohesion.  The momentum equation uses the full nut.

    With cohesionModel none, or Gu at N_Bo = 0, every field is bit for bit
    that of the stock kineticTheory model (tests/cpp/test_exactReduction.py).

    Diagnostic fields (named <field>.<phase>, updated every time step, kept
    in the registry for function objects, written at write times when
    writeDiagnostics is on):
        ps            total solids pressure p_KT + p_coh + p_fric
        pTensile      -alpha_coh,1 sigma_c eps_s^2 (capped like p_coh)
        pCompressive  p_KT + force-chain pressure
        tauYield      tau_y
        tauShear      mu gammaDot, mu = mu_KT or mu_KT + mu_coh (shearStress)
        Rtau          tau_shear/tau_y, RtauLarge (Rtau.H) where tau_y = 0
        gammaDot      sqrt(2 S:S), S = dev(symm(grad U))

Usage
    turbulenceProperties.particles:
    \verbatim
        simulationType RAS;
        RAS
        {
            RASModel        cohesiveKineticTheory;
            turbulence      on;
            printCoeffs     on;
            kineticTheoryCoeffs
            {
                ... stock entries ...
                cohesionModel    Gu;
                writeDiagnostics on;
                GuCoeffs { N_Bo 960; alphaCoh1 5e-2; }
            }
        }
    \endverbatim
    and libs ("libcohesiveKineticTheoryModels.so"); in controlDict.
    An annotated dictionary is etc/caseDicts/cohesiveKineticTheory.

    Input checks (Foam::strictEntries): cohesionModel is required; an entry
    of kineticTheoryCoeffs other than the stock ones, cohesionModel,
    writeDiagnostics, the sub-models' <model>Coeffs sub-dictionaries and
    'notes' (ignored, for users' notes) is a fatal error listing the valid
    ones; and, on construction and on every re-read,
        0 <= e <= 1,  0 < alphaMax < 1,  0 <= alphaMinFriction < alphaMax,
        0 < residualAlpha < alphaMax,  maxNut > 0,
    and in the selected frictional model's coefficients (when present)
        0 < phi < 90 [degrees],  0 < alphaDeltaMin < 1,  Fr >= 0,  eta > 0,
        p >= 0.

    Restarts: lambda, gs0 and nuCoh are read back when present; a start
    from a time written by a run (uniform/time) without them warns, naming
    the file and what changes (Foam::restartState).

SourceFiles
    cohesiveKineticTheoryModel.C

\*---------------------------------------------------------------------------*/

#ifndef cohesiveKineticTheoryModel_H
#define cohesiveKineticTheoryModel_H

#include "RASModel.H"
#include "eddyViscosity.H"
#include "phaseCompressibleTurbulenceModel.H"
#include "EddyDiffusivity.H"
#include "phaseModel.H"
#include "dragModel.H"
#include "viscosityModel.H"
#include "conductivityModel.H"
#include "radialModel.H"
#include "granularPressureModel.H"
#include "frictionalStressModel.H"
#include "cohesionModel.H"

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
    public eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >
{
    typedef eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    > baseModel;

    // Private Data

        const phaseModel& phase_;

        // Stock KTGF sub-models

            autoPtr<kineticTheoryModels::viscosityModel> viscosityModel_;
            autoPtr<kineticTheoryModels::conductivityModel>
                conductivityModel_;
            autoPtr<kineticTheoryModels::radialModel> radialModel_;
            autoPtr<kineticTheoryModels::granularPressureModel>
                granularPressureModel_;
            autoPtr<kineticTheoryModels::frictionalStressModel>
                frictionalStressModel_;

        //- Cohesive closures
        autoPtr<kineticTheoryModels::cohesionModel> cohesionModel_;

        // Coefficients

            Switch equilibrium_;
            dimensionedScalar e_;
            dimensionedScalar alphaMax_;
            dimensionedScalar alphaMinFriction_;
            dimensionedScalar residualAlpha_;
            dimensionedScalar maxNut_;
            Switch writeDiagnostics_;

        // Fields (names as the stock model's: the Johnson-Jackson wall
        // conditions look up gs0, kappa, nut and Theta of the phase)

            volScalarField Theta_;
            volScalarField lambda_;
            volScalarField gs0_;
            volScalarField kappa_;
            volScalarField nuFric_;

            //- The part of nut that is the cohesive viscosity mu_coh/rho
            //  (after the maxNut limit): excluded from mut()
            volScalarField nuCoh_;

        // pPrime() cache: twoPhaseEulerFoam's pEqn.H and the solver's
        // implicit-operator limiter ask for it at the same state, and it
        // is a tenth of a time step's cost on a small mesh

            //- The last pPrime computed
            mutable autoPtr<volScalarField> pPrimeCache_;

            //- Its inputs when it was computed: alpha, Theta, rho, sigma_c
            mutable PtrList<volScalarField> pPrimeInputs_;

            //- Cohesive stress scale sigma_c [Pa]
            volScalarField sigmaC_;

        // Diagnostics

            volScalarField ps_;
            volScalarField pTensile_;
            volScalarField pCompressive_;
            volScalarField tauYield_;
            volScalarField tauShear_;
            volScalarField Rtau_;
            volScalarField gammaDot_;


    // Private Member Functions

        //- A field of this phase named <name>.<phase>, zero or, with
        //  readIfPresent, read from the time directory when there; a
        //  restart without it warns, saying the consequence
        volScalarField phaseField
        (
            const word& name,
            const dimensionSet& dims,
            const IOobject::writeOption wOpt,
            const bool readIfPresent = false,
            const char* consequence = ""
        ) const;

        //- Fatal for unknown entries and coefficients out of range
        void checkCoeffs() const;

        //- |g| from the registry
        dimensionedScalar magG() const;

        //- pPrime from the current state (pPrime() caches it)
        tmp<volScalarField> calcPPrime() const;

        //- The inputs of pPrime, in the order of pPrimeInputs_
        FixedList<const volScalarField*, 4> pPrimeInputFields() const;

        //- Bulk viscosity lambda (Lun et al. 1984) from Theta and gs0
        tmp<volScalarField> bulkViscosity
        (
            const volScalarField& alpha,
            const volScalarField& da
        ) const;

        //- Recompute sigma_c from the phase's density and diameter
        void updateSigmaC();

        //- Solve the granular-temperature transport equation
        void solveTheta
        (
            const volScalarField& alpha,
            const volScalarField& da,
            const volTensorField& gradU,
            const volSymmTensorField& D
        );

        //- Algebraic (equilibrium) granular temperature
        void equilibriumTheta
        (
            const volScalarField& alpha,
            const volScalarField& da,
            const volSymmTensorField& D
        );

        //- Viscosities from the current Theta: kinetic, cohesive, frictional
        void updateViscosities
        (
            const volScalarField& alpha,
            const volScalarField& da,
            const volSymmTensorField& D
        );

        //- The diagnostic fields from the current state
        void updateDiagnostics
        (
            const volScalarField& alpha,
            const volScalarField& muKT,
            const volScalarField& muCoh
        );

        void correctNut()
        {}

        //- No copy construct
        cohesiveKineticTheoryModel(const cohesiveKineticTheoryModel&) = delete;

        //- No copy assignment
        void operator=(const cohesiveKineticTheoryModel&) = delete;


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
            const phaseModel& transport,
            const word& propertiesName = turbulenceModel::propertiesName,
            const word& type = typeName
        );


    //- Destructor
    virtual ~cohesiveKineticTheoryModel() = default;


    // Member Functions

        //- The cohesion model
        const kineticTheoryModels::cohesionModel& cohesion() const
        {
            return *cohesionModel_;
        }

        //- Granular temperature
        const volScalarField& Theta() const
        {
            return Theta_;
        }

        //- Re-read the coefficients
        virtual bool read();

        virtual tmp<volScalarField> nuEff() const
        {
            return this->nut();
        }

        virtual tmp<scalarField> nuEff(const label patchi) const
        {
            return this->nut(patchi);
        }

        //- Dynamic eddy viscosity of the heat transport (EEqns):
        //  rho (nut - nu_coh), see the description
        virtual tmp<volScalarField> mut() const;

        //- mut() on a patch
        virtual tmp<scalarField> mut(const label patchi) const;

        //- Not defined for the particle phase
        virtual tmp<volScalarField> k() const;

        //- Not defined for the particle phase
        virtual tmp<volScalarField> epsilon() const;

        //- Reynolds stress
        virtual tmp<volSymmTensorField> R() const;

        //- d p_s/d eps_s including the cohesive part (negative in tension)
        virtual tmp<volScalarField> pPrime() const;

        //- Face interpolate of pPrime
        virtual tmp<surfaceScalarField> pPrimef() const;

        virtual tmp<volSymmTensorField> devRhoReff() const;

        virtual tmp<fvVectorMatrix> divDevRhoReff(volVectorField& U) const;

        //- Solve for Theta and update the viscosities and diagnostics
        virtual void correct();
};


} // End namespace RASModels
} // End namespace Foam

#endif

// ************************************************************************* //
