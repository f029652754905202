/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    This file is derivative work of OpenFOAM: it follows, in OpenFOAM v1912,
        applications/solvers/multiphase/twoPhaseEulerFoam/
        phaseCompressibleTurbulenceModels/kineticTheoryModels/
        kineticTheoryModel/kineticTheoryModel.C
    (Copyright (C) 2011-2016 OpenFOAM Foundation, 2019 OpenCFD Ltd.).

Provenance
    The stock KTGF (Lun et al. 1984; Gidaspow 1994; van Wachem 2000, as in
    OpenFOAM v1912); the cohesive terms of Gu et al. (2019), J. Fluid Mech.
    860.
-------------------------------------------------------------------------------
    The KTGF expressions below are those of the stock v1912 kineticTheory
    model (van Wachem 2000, Lun et al. 1984, Gidaspow 1994), evaluated in the
    same order so that, without cohesion, results agree bit for bit.
\*---------------------------------------------------------------------------*/

#include "cohesiveKineticTheoryModel.H"
#include "mathematicalConstants.H"
#include "twoPhaseSystem.H"
#include "fvOptions.H"
#include "uniformDimensionedFields.H"
#include "strictEntries.H"
#include "frictionalCoeffsChecks.H"
#include "restartState.H"
#include "Rtau.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::volScalarField
Foam::RASModels::cohesiveKineticTheoryModel::phaseField
(
    const word& name,
    const dimensionSet& dims,
    const IOobject::writeOption wOpt,
    const bool readIfPresent,
    const char* consequence
) const
{
    IOobject io
    (
        IOobject::groupName(name, phase_.name()),
        U_.time().timeName(),
        U_.mesh(),
        readIfPresent ? IOobject::READ_IF_PRESENT : IOobject::NO_READ,
        wOpt
    );

    if (readIfPresent && io.typeHeaderOk<volScalarField>(true))
    {
        Info<< "Reading " << io.name() << " for an exact restart" << endl;
        return volScalarField(io, U_.mesh());
    }

    if (readIfPresent && restartState::writtenByRun(U_.time()))
    {
        restartState::warnMissing(io, consequence);
    }

    io.readOpt() = IOobject::NO_READ;
    return volScalarField(io, U_.mesh(), dimensionedScalar(dims, Zero));
}


Foam::dimensionedScalar
Foam::RASModels::cohesiveKineticTheoryModel::magG() const
{
    const auto* gPtr =
        mesh_.time().findObject<uniformDimensionedVectorField>("g");
    if (!gPtr)
    {
        gPtr = mesh_.findObject<uniformDimensionedVectorField>("g");
    }
    if (!gPtr)
    {
        FatalErrorInFunction
            << "No gravity field 'g' registered: the cohesive stress scale"
            << " sigma_c = (pi/6) N_Bo rho |g| d needs constant/g"
            << exit(FatalError);
    }

    return mag(*gPtr);
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::bulkViscosity
(
    const volScalarField& alpha,
    const volScalarField& da
) const
{
    // Lun et al. (1984), from the current Theta and gs0
    const volScalarField ThetaSqrt("sqrtTheta", sqrt(Theta_));
    return
        (4.0/3.0)*sqr(alpha)*da*gs0_*(1.0 + e_)*ThetaSqrt
       /sqrt(constant::mathematical::pi);
}


void Foam::RASModels::cohesiveKineticTheoryModel::checkCoeffs() const
{
    using namespace strictEntries;

    // The user's dictionary, not coeffDict_: RASModel::read() merges the
    // whole RAS dictionary into coeffDict_ (it looks for
    // cohesiveKineticTheoryCoeffs, finds none and takes RAS itself)
    const dictionary& dict =
        this->subDict("RAS").subDict(word("kineticTheory") + "Coeffs");

    checkKnownEntries
    (
        dict,
        {
            // the stock kinetic theory's
            "equilibrium", "e", "alphaMax", "alphaMinFriction",
            "residualAlpha", "maxNut", "viscosityModel", "conductivityModel",
            "radialModel", "granularPressureModel", "frictionalStressModel",
            // the cohesion entries
            "cohesionModel", "writeDiagnostics"
        },
        "RASModel " + typeName,
        wordRes({wordRe(".*Coeffs", wordRe::REGEX)}),
        "the sub-models' <model>Coeffs sub-dictionaries"
    );

    // Restitution: 0 (perfectly inelastic) to 1 (elastic)
    checkRange(dict, "e", e_.value(), bounds(0, false, 1, false));
    checkRange
    (
        dict, "alphaMax", alphaMax_.value(), bounds(0, true, 1, true)
    );
    checkRange
    (
        dict, "alphaMinFriction", alphaMinFriction_.value(),
        bounds(0, false, alphaMax_.value(), true), "", " (alphaMax)"
    );
    checkRange
    (
        dict, "residualAlpha", residualAlpha_.value(),
        bounds(0, true, alphaMax_.value(), true), "", " (alphaMax)"
    );
    checkRange(dict, "maxNut", maxNut_.value(), bounds::above(0));

    // The selected frictional model's coefficients that have a physical
    // range (JohnsonJackson, Schaeffer, JohnsonJacksonSchaeffer)
    checkFrictionalCoeffs(dict);
}


void Foam::RASModels::cohesiveKineticTheoryModel::updateSigmaC()
{
    if (cohesionModel_->active())
    {
        sigmaC_ = cohesionModel_->sigmaC(phase_.rho(), phase_.d(), magG());
    }
}


void Foam::RASModels::cohesiveKineticTheoryModel::solveTheta
(
    const volScalarField& alpha,
    const volScalarField& da,
    const volTensorField& gradU,
    const volSymmTensorField& D
)
{
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const volScalarField& rho = phase_.rho();
    const volVectorField& Uc = fluid.otherPhase(phase_).U();

    const scalar sqrtPi = sqrt(constant::mathematical::pi);
    const dimensionedScalar ThetaSmall("ThetaSmall", Theta_.dimensions(), 1e-6);
    const dimensionedScalar ThetaSmallSqrt(sqrt(ThetaSmall));

    // Kinetic-collisional shear viscosity (viscosityModel)
    nut_ = viscosityModel_->nu(alpha, Theta_, gs0_, rho, da, e_);

    const volScalarField ThetaSqrt("sqrtTheta", sqrt(Theta_));

    lambda_ = bulkViscosity(alpha, da);

    // Collisional-kinetic stress whose work produces pseudo-thermal energy
    const volSymmTensorField tau
    (
        rho*(2.0*nut_*D + (lambda_ - (2.0/3.0)*nut_)*tr(D)*I)
    );

    // Collisional dissipation (Gidaspow 1994)
    const volScalarField gammaCoeff
    (
        "gammaCoeff",
        12.0*(1.0 - sqr(e_))
       *max(sqr(alpha), residualAlpha_)
       *rho*gs0_*(1.0/da)*ThetaSqrt/sqrtPi
    );

    // Drag: damping J1 and production J2 of fluctuations by the gas
    const volScalarField beta
    (
        fluid.lookupSubModel<dragModel>(phase_, fluid.otherPhase(phase_)).K()
    );
    const volScalarField J1("J1", 3.0*beta);
    const volScalarField J2
    (
        "J2",
        0.25*sqr(beta)*da*magSqr(U_ - Uc)
       /(
           max(alpha, residualAlpha_)*rho
          *sqrtPi*(ThetaSqrt + ThetaSmallSqrt)
        )
    );

    // Granular pressure over Theta
    const volScalarField PsCoeff
    (
        granularPressureModel_->granularPressureCoeff(alpha, gs0_, rho, e_)
    );

    // Pseudo-thermal conductivity
    kappa_ = conductivityModel_->kappa(alpha, Theta_, gs0_, rho, da, e_);

    fv::options& fvOptions(fv::options::New(mesh_));

    // (3/2) [d(alpha rho Theta)/dt + div(alpha rho U Theta)]
    //   = div(kappa grad Theta) - p_KT tr(grad U) + tau:grad U
    //     - gamma - J1 Theta + J2
    fvScalarMatrix ThetaEqn
    (
        1.5*
        (
            fvm::ddt(alpha, rho, Theta_)
          + fvm::div(alphaRhoPhi_, Theta_)
          - fvc::Sp(fvc::ddt(alpha, rho) + fvc::div(alphaRhoPhi_), Theta_)
        )
      - fvm::laplacian(kappa_, Theta_, "laplacian(kappa,Theta)")
     ==
      - fvm::SuSp((PsCoeff*I) && gradU, Theta_)
      + (tau && gradU)
      + fvm::Sp(-gammaCoeff, Theta_)
      + fvm::Sp(-J1, Theta_)
      + fvm::Sp(J2/(Theta_ + ThetaSmall), Theta_)
      + fvOptions(alpha, rho, Theta_)
    );

    if (cohesionModel_->active())
    {
        // The cohesive terms, on the right-hand side (hence subtracted
        // from the matrix); nuCoh_ is the cohesive viscosity this step's
        // momentum equations used (the previous correct())
        tmp<volScalarField> Sp, Su;
        cohesionModel_->thetaSource
        (
            alpha, rho, Theta_, sigmaC_, da, D, nuCoh_, Sp, Su
        );
        if (Sp.valid())
        {
            ThetaEqn -= fvm::Sp(Sp(), Theta_);
        }
        ThetaEqn -= Su().internalField();
    }

    ThetaEqn.relax();
    fvOptions.constrain(ThetaEqn);
    ThetaEqn.solve();
    fvOptions.correct(Theta_);
}


void Foam::RASModels::cohesiveKineticTheoryModel::equilibriumTheta
(
    const volScalarField& alpha,
    const volScalarField& da,
    const volSymmTensorField& D
)
{
    // Production equals dissipation (van Wachem 2000, Eq. 4.14)
    const volScalarField& rho = phase_.rho();
    const scalar sqrtPi = sqrt(constant::mathematical::pi);

    const volScalarField K1("K1", 2.0*(1.0 + e_)*rho*gs0_);
    const volScalarField K3
    (
        "K3",
        0.5*da*rho*
        (
            (sqrtPi/(3.0*(3.0 - e_)))
           *(1.0 + 0.4*(1.0 + e_)*(3.0*e_ - 1.0)*alpha*gs0_)
           +1.6*alpha*gs0_*(1.0 + e_)/sqrtPi
        )
    );
    const volScalarField K2
    (
        "K2",
        4.0*da*rho*(1.0 + e_)*alpha*gs0_/(3.0*sqrtPi) - 2.0*K3/3.0
    );
    const volScalarField K4("K4", 12.0*(1.0 - sqr(e_))*rho*gs0_/(da*sqrtPi));

    const volScalarField trD
    (
        "trD",
        alpha/(alpha + residualAlpha_)*fvc::div(phi_)
    );
    const volScalarField tr2D("tr2D", sqr(trD));
    const volScalarField trD2("trD2", tr(D & D));

    const volScalarField t1("t1", K1*alpha + rho);
    const volScalarField l1("l1", -t1*trD);
    const volScalarField l2("l2", sqr(t1)*tr2D);
    const volScalarField l3("l3", 4.0*K4*alpha*(2.0*K3*trD2 + K2*tr2D));

    Theta_ = sqr((l1 + sqrt(l2 + l3))/(2.0*max(alpha, residualAlpha_)*K4));

    kappa_ = conductivityModel_->kappa(alpha, Theta_, gs0_, rho, da, e_);
}


void Foam::RASModels::cohesiveKineticTheoryModel::updateViscosities
(
    const volScalarField& alpha,
    const volScalarField& da,
    const volSymmTensorField& D
)
{
    const volScalarField& rho = phase_.rho();

    nut_ = viscosityModel_->nu(alpha, Theta_, gs0_, rho, da, e_);
    lambda_ = bulkViscosity(alpha, da);

    // Kinetic-collisional viscosity, kept for the diagnostics and for the
    // heat transport (mut)
    const volScalarField nuKT("nuKT", nut_);
    const volScalarField muKT("muKT", rho*nut_);

    // Shear rate sqrt(2 S:S), S = dev(D)
    gammaDot_ = sqrt(2.0*magSqr(dev(D)));

    volScalarField muCoh("muCoh", 0*muKT);
    nuCoh_ = dimensionedScalar(dimViscosity, Zero);
    if (cohesionModel_->active())
    {
        const volScalarField tauY(cohesionModel_->tauYield(alpha, sigmaC_));
        const volScalarField WbyX(cohesionModel_->WbyX(Theta_, rho, tauY));
        muCoh = cohesionModel_->viscosity(tauY, WbyX, gammaDot_);

        if (cohesionModel_->scaleBulkViscosity())
        {
            // lambda scaled by mu_s/mu_KT, the shear viscosity's growth
            const dimensionedScalar muSmall
            (
                "muSmall",
                muKT.dimensions(),
                VSMALL
            );
            lambda_ *= (muKT + muCoh)/max(muKT, muSmall);
        }

        nut_ += muCoh/rho;
    }

    // Frictional pressure and viscosity
    const volScalarField pf
    (
        frictionalStressModel_->frictionalPressure
        (
            phase_,
            alphaMinFriction_,
            alphaMax_
        )
    );

    nuFric_ = frictionalStressModel_->nu
    (
        phase_,
        alphaMinFriction_,
        alphaMax_,
        pf/rho,
        D
    );

    // Limit viscosity and add frictional viscosity
    nut_.min(maxNut_);
    if (cohesionModel_->active())
    {
        // What of mu_coh survived the limit (exactly 0 where mu_coh is 0)
        nuCoh_ = nut_ - min(nuKT, maxNut_);
    }
    nuFric_ = min(nuFric_, maxNut_ - nut_);
    nut_ += nuFric_;

    updateDiagnostics(alpha, muKT, muCoh);
    ps_ += pf;
}


void Foam::RASModels::cohesiveKineticTheoryModel::updateDiagnostics
(
    const volScalarField& alpha,
    const volScalarField& muKT,
    const volScalarField& muCoh
)
{
    const volScalarField& rho = phase_.rho();

    const volScalarField pKT
    (
        "pKT",
        granularPressureModel_->granularPressureCoeff(alpha, gs0_, rho, e_)
       *Theta_
    );

    tauYield_ = cohesionModel_->tauYield(alpha, sigmaC_);
    pTensile_ = cohesionModel_->pTensile(alpha, sigmaC_);
    pCompressive_ = pKT + cohesionModel_->pForceChain(alpha, sigmaC_);
    ps_ = pTensile_ + pCompressive_;

    if
    (
        cohesionModel_->shearStress()
     == kineticTheoryModels::cohesionModel::shearStressType::total
    )
    {
        tauShear_ = (muKT + muCoh)*gammaDot_;
    }
    else
    {
        tauShear_ = muKT*gammaDot_;
    }

    // tau_shear/tau_y, RtauLarge where there is no yield stress (Rtau.H)
    Rtau_ = Foam::Rtau(tauShear_, tauYield_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::RASModels::cohesiveKineticTheoryModel::cohesiveKineticTheoryModel
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volVectorField& U,
    const surfaceScalarField& alphaRhoPhi,
    const surfaceScalarField& phi,
    const transportModel& phase,
    const word& propertiesName,
    const word& type
)
:
    // "kineticTheory": the coefficients live in kineticTheoryCoeffs
    baseModel
    (
        word("kineticTheory"),
        alpha,
        rho,
        U,
        alphaRhoPhi,
        phi,
        phase,
        propertiesName
    ),

    phase_(phase),

    viscosityModel_(kineticTheoryModels::viscosityModel::New(coeffDict_)),
    conductivityModel_
    (
        kineticTheoryModels::conductivityModel::New(coeffDict_)
    ),
    radialModel_(kineticTheoryModels::radialModel::New(coeffDict_)),
    granularPressureModel_
    (
        kineticTheoryModels::granularPressureModel::New(coeffDict_)
    ),
    frictionalStressModel_
    (
        kineticTheoryModels::frictionalStressModel::New(coeffDict_)
    ),

    equilibrium_(coeffDict_.lookup("equilibrium")),
    e_("e", dimless, coeffDict_),
    alphaMax_("alphaMax", dimless, coeffDict_),
    alphaMinFriction_("alphaMinFriction", dimless, coeffDict_),
    residualAlpha_("residualAlpha", dimless, coeffDict_),
    maxNut_("maxNut", dimViscosity, 1000, coeffDict_),
    writeDiagnostics_
    (
        strictEntries::readSwitch(coeffDict_, "writeDiagnostics", false)
    ),

    Theta_
    (
        IOobject
        (
            IOobject::groupName("Theta", phase.name()),
            U.time().timeName(),
            U.mesh(),
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh()
    ),
    // lambda and gs0 are what correct() leaves for the next time step's
    // momentum equations and wall conditions: written, and read back when
    // present, so that a restart continues exactly (a fresh start has none
    // and begins, as the stock model does, with zero)
    lambda_
    (
        phaseField
        (
            "lambda", dimViscosity, IOobject::AUTO_WRITE, true,
            "the first momentum equations have no bulk viscosity"
        )
    ),
    gs0_
    (
        phaseField
        (
            "gs0", dimless, IOobject::AUTO_WRITE, true,
            "the first wall conditions see a zero radial distribution"
        )
    ),
    kappa_
    (
        phaseField("kappa", dimensionSet(1, -1, -1, 0, 0), IOobject::NO_WRITE)
    ),
    nuFric_(phaseField("nuFric", dimViscosity, IOobject::AUTO_WRITE)),
    // the heat transport of the first step after a restart needs it (mut)
    nuCoh_
    (
        phaseField
        (
            "nuCoh", dimViscosity, IOobject::AUTO_WRITE, true,
            "the first heat transport counts the cohesive viscosity"
        )
    ),
    sigmaC_(phaseField("sigmaC", dimPressure, IOobject::NO_WRITE)),

    ps_(phaseField("ps", dimPressure, IOobject::NO_WRITE)),
    pTensile_(phaseField("pTensile", dimPressure, IOobject::NO_WRITE)),
    pCompressive_(phaseField("pCompressive", dimPressure, IOobject::NO_WRITE)),
    tauYield_(phaseField("tauYield", dimPressure, IOobject::NO_WRITE)),
    tauShear_(phaseField("tauShear", dimPressure, IOobject::NO_WRITE)),
    Rtau_(phaseField("Rtau", dimless, IOobject::NO_WRITE)),
    gammaDot_(phaseField("gammaDot", inv(dimTime), IOobject::NO_WRITE))
{
    // Unknown entries (typos) first, then the ranges: a misspelled
    // 'cohesionModel' is reported as such, not as a missing entry
    checkCoeffs();

    cohesionModel_ =
        kineticTheoryModels::cohesionModel::New(coeffDict_, alphaMax_);

    if (cohesionModel_->active())
    {
        const dimensionedScalar dMin(min(phase_.d()));
        if (dMin.value() <= 0)
        {
            FatalErrorInFunction
                << "Particle diameter of phase " << phase_.name()
                << " must be > 0 (d_p > 0); minimum is " << dMin.value()
                << exit(FatalError);
        }
    }

    read();
    updateSigmaC();

    if (type == typeName)
    {
        printCoeffs(word("kineticTheory"));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::RASModels::cohesiveKineticTheoryModel::read()
{
    if (!baseModel::read())
    {
        return false;
    }

    // new coefficients: a new pPrime
    pPrimeCache_.clear();

    coeffDict().readEntry("equilibrium", equilibrium_);
    e_.readIfPresent(coeffDict());
    alphaMax_.readIfPresent(coeffDict());
    alphaMinFriction_.readIfPresent(coeffDict());
    writeDiagnostics_ =
        strictEntries::readSwitch(coeffDict(), "writeDiagnostics", false);
    checkCoeffs();

    viscosityModel_->read();
    conductivityModel_->read();
    radialModel_->read();
    granularPressureModel_->read();
    frictionalStressModel_->read();
    if (cohesionModel_.valid())
    {
        cohesionModel_->read();
    }

    const IOobject::writeOption wOpt =
        writeDiagnostics_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;
    for
    (
        volScalarField* f
      : {&ps_, &pTensile_, &pCompressive_, &tauYield_, &tauShear_, &Rtau_,
         &gammaDot_}
    )
    {
        f->writeOpt() = wOpt;
    }

    return true;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::mut() const
{
    // Without cohesion nuCoh_ is 0 and this is the stock rho*nut exactly
    return this->rho_*(this->nut_ - nuCoh_);
}


Foam::tmp<Foam::scalarField>
Foam::RASModels::cohesiveKineticTheoryModel::mut(const label patchi) const
{
    return
        this->rho_.boundaryField()[patchi]
       *(this->nut_.boundaryField()[patchi] - nuCoh_.boundaryField()[patchi]);
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::k() const
{
    NotImplemented;
    return nut_;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::epsilon() const
{
    NotImplemented;
    return nut_;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::cohesiveKineticTheoryModel::R() const
{
    return tmp<volSymmTensorField>::New
    (
        IOobject
        (
            IOobject::groupName("R", U_.group()),
            runTime_.timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
      - (nut_)*dev(twoSymm(fvc::grad(U_)))
      - (lambda_*fvc::div(phi_))*symmTensor::I
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::calcPPrime() const
{
    const volScalarField& rho = phase_.rho();

    tmp<volScalarField> tpPrime
    (
        Theta_
       *granularPressureModel_->granularPressureCoeffPrime
        (
            alpha_,
            radialModel_->g0(alpha_, alphaMinFriction_, alphaMax_),
            radialModel_->g0prime(alpha_, alphaMinFriction_, alphaMax_),
            rho,
            e_
        )
     +  frictionalStressModel_->frictionalPressurePrime
        (
            phase_,
            alphaMinFriction_,
            alphaMax_
        )
    );

    if (cohesionModel_->active())
    {
        // The cohesive part: negative where tension dominates
        tpPrime.ref() += cohesionModel_->pressurePrime
        (
            max(alpha_, scalar(0)),
            sigmaC_
        );
    }

    // No particle-pressure flux through non-coupled boundaries
    volScalarField::Boundary& bpPrime = tpPrime.ref().boundaryFieldRef();
    forAll(bpPrime, patchi)
    {
        if (!bpPrime[patchi].coupled())
        {
            bpPrime[patchi] == 0;
        }
    }

    return tpPrime;
}


Foam::FixedList<const Foam::volScalarField*, 4>
Foam::RASModels::cohesiveKineticTheoryModel::pPrimeInputFields() const
{
    return {&alpha_, &Theta_, &phase_.rho(), &sigmaC_};
}


namespace
{
    // Bit for bit the same values, internal and on every patch (NaN never
    // equals, so a broken state is recomputed)
    bool sameValues
    (
        const Foam::volScalarField& a,
        const Foam::volScalarField& b
    )
    {
        if (a.primitiveField() != b.primitiveField())
        {
            return false;
        }
        forAll(a.boundaryField(), patchi)
        {
            if (a.boundaryField()[patchi] != b.boundaryField()[patchi])
            {
                return false;
            }
        }
        return true;
    }
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::pPrime() const
{
    const FixedList<const volScalarField*, 4> inputs(pPrimeInputFields());

    bool valid = pPrimeCache_.valid() && pPrimeInputs_.size() == 4;
    for (label i = 0; valid && i < 4; ++i)
    {
        valid = sameValues(*inputs[i], pPrimeInputs_[i]);
    }
    // pPrime is local to each cell and its coupled-patch values, so the
    // check is local too; every rank takes its own decision

    if (!valid)
    {
        pPrimeCache_.reset(calcPPrime().ptr());
        pPrimeInputs_.setSize(4);
        forAll(inputs, i)
        {
            pPrimeInputs_.set
            (
                i,
                new volScalarField
                (
                    IOobject
                    (
                        inputs[i]->name() + ":pPrimeInput",
                        inputs[i]->instance(),
                        inputs[i]->db(),
                        IOobject::NO_READ,
                        IOobject::NO_WRITE,
                        false
                    ),
                    *inputs[i]
                )
            );
        }
    }

    return tmp<volScalarField>::New(pPrimeCache_());
}


Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::pPrimef() const
{
    return fvc::interpolate(pPrime());
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::cohesiveKineticTheoryModel::devRhoReff() const
{
    return tmp<volSymmTensorField>::New
    (
        IOobject
        (
            IOobject::groupName("devRhoReff", U_.group()),
            runTime_.timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
      - (rho_*nut_)
       *dev(twoSymm(fvc::grad(U_)))
      - ((rho_*lambda_)*fvc::div(phi_))*symmTensor::I
    );
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::RASModels::cohesiveKineticTheoryModel::divDevRhoReff
(
    volVectorField& U
) const
{
    return
    (
      - fvm::laplacian(rho_*nut_, U)
      - fvc::div
        (
            (rho_*nut_)*dev2(T(fvc::grad(U)))
          + ((rho_*lambda_)*fvc::div(phi_))
           *dimensioned<symmTensor>("I", dimless, symmTensor::I)
        )
    );
}


void Foam::RASModels::cohesiveKineticTheoryModel::correct()
{
    const volScalarField alpha(max(alpha_, scalar(0)));

    tmp<volScalarField> tda(phase_.d());
    const volScalarField& da = tda();

    tmp<volTensorField> tgradU(fvc::grad(U_));
    const volTensorField& gradU = tgradU();
    const volSymmTensorField D(symm(gradU));

    updateSigmaC();

    gs0_ = radialModel_->g0(alpha, alphaMinFriction_, alphaMax_);

    if (equilibrium_)
    {
        equilibriumTheta(alpha, da, D);
    }
    else
    {
        solveTheta(alpha, da, gradU, D);
    }

    Theta_.max(0);
    Theta_.min(100);

    updateViscosities(alpha, da, D);

    if (debug)
    {
        Info<< typeName << ':' << nl
            << "    max(Theta) = " << max(Theta_).value() << nl
            << "    max(nut) = " << max(nut_).value() << nl
            << "    min(ps) = " << min(ps_).value() << endl;
    }
}


// ************************************************************************* //
