/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    The cohesive terms of Gu et al. (2019), J. Fluid Mech. 860, as in
    src/cohesiveKineticTheoryModels/cohesiveKineticTheoryModel (v1912).
\*---------------------------------------------------------------------------*/

#include "cohesiveKineticTheoryModel.H"
#include "phaseSystem.H"
#include "fvcGrad.H"
#include "fvmSup.H"
#include "surfaceInterpolate.H"
#include "uniformDimensionedFields.H"
#include "strictEntries.H"
#include "frictionalCoeffsChecks.H"
#include "Rtau.H"
#include "addToRunTimeSelectionTable.H"
#include "makePhaseCompressibleMomentumTransportModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeMomentumTransportModel
(
    phaseCompressibleMomentumTransportModel,
    RAS,
    cohesiveKineticTheoryModel
);


const Foam::compat::Enum
<
    Foam::RASModels::cohesiveKineticTheoryModel::phasePressureForm
>
Foam::RASModels::cohesiveKineticTheoryModel::phasePressureFormNames
({
    { phasePressureForm::multiphaseEuler, "multiphaseEuler" },
    { phasePressureForm::twoPhaseEulerFoam, "twoPhaseEulerFoam" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace
{
    //- As the stock pPrime(): no particle-pressure flux through
    //  non-coupled boundaries
    void zeroOnNonCoupledPatches(Foam::volScalarField& pPrime)
    {
        Foam::volScalarField::Boundary& bpPrime = pPrime.boundaryFieldRef();
        forAll(bpPrime, patchi)
        {
            if (!bpPrime[patchi].coupled())
            {
                bpPrime[patchi] == 0;
            }
        }
    }
}


Foam::volScalarField
Foam::RASModels::cohesiveKineticTheoryModel::phaseField
(
    const word& name,
    const dimensionSet& dims,
    const IOobject::readOption rOpt,
    const IOobject::writeOption wOpt
) const
{
    IOobject io
    (
        IOobject::groupName(name, phase_.name()),
        compat::timeName(U_.time()),
        U_.mesh(),
        rOpt,
        wOpt
    );

    if (rOpt == IOobject::READ_IF_PRESENT && io.headerOk())
    {
        Info<< "Reading " << io.name() << " for an exact restart" << endl;
        return volScalarField(io, U_.mesh());
    }

    io.readOpt() = IOobject::NO_READ;
    return volScalarField(io, U_.mesh(), dimensionedScalar(dims, 0));
}


const Foam::dictionary&
Foam::RASModels::cohesiveKineticTheoryModel::userCoeffs() const
{
    // The user's dictionary, not coeffDict_: RASModel::read() merges into
    // coeffDict_ whatever it finds
    return this->subDict("RAS").subDict(typeName + "Coeffs");
}


void Foam::RASModels::cohesiveKineticTheoryModel::checkCoeffs() const
{
    using namespace strictEntries;

    const dictionary& dict = userCoeffs();

    checkKnownEntries
    (
        dict,
        {
            // OpenFOAM-12's kinetic theory's
            "equilibrium", "e", "alphaMinFriction", "residualAlpha",
            "maxNut", "continuousPhase", "granularViscosityModel",
            "granularConductivityModel", "granularPressureModel",
            "frictionalStressModel", "radialModel",
            // the cohesion entries
            "cohesionModel", "writeDiagnostics"
        },
        "RAS model " + typeName,
        compat::wordRes({wordRe(".*Coeffs", compat::regexMatch)}),
        "the sub-models' <model>Coeffs sub-dictionaries"
    );

    // alphaMax is the phase's (phaseProperties) on OpenFOAM-12
    const scalar alphaMax = phase_.alphaMax();
    const string maxNote(" (alphaMax of phase " + phase_.name() + ')');

    checkRange
    (
        dict, "e", compat::get<scalar>(dict, "e"), bounds(0, false, 1, false)
    );
    checkRange
    (
        dict, "alphaMinFriction",
        compat::get<scalar>(dict, "alphaMinFriction"),
        bounds(0, false, alphaMax, true), "", maxNote
    );
    checkRange
    (
        dict, "residualAlpha", compat::get<scalar>(dict, "residualAlpha"),
        bounds(0, true, alphaMax, true), "", maxNote
    );
    checkRange(dict, "maxNut", maxNut_.value(), bounds::above(0));

    // The selected frictional model's coefficients that have a physical
    // range (JohnsonJackson, Schaeffer, JohnsonJacksonSchaeffer)
    checkFrictionalCoeffs(dict);
}


Foam::dimensionedScalar
Foam::RASModels::cohesiveKineticTheoryModel::magG() const
{
    const auto* gPtr =
        compat::findObject<uniformDimensionedVectorField>(mesh_, "g");
    if (!gPtr)
    {
        gPtr = compat::findObject<uniformDimensionedVectorField>
        (
            mesh_.time(), "g"
        );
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


void Foam::RASModels::cohesiveKineticTheoryModel::updateSigmaC()
{
    if (cohesionModel_->active())
    {
        sigmaC_ = cohesionModel_->sigmaC(phase_.rho(), phase_.d(), magG());
    }
}


const Foam::volScalarField&
Foam::RASModels::cohesiveKineticTheoryModel::stockField
(
    const word& name
) const
{
    return mesh_.lookupObject<volScalarField>
    (
        IOobject::groupName
        (
            Foam::typedName<kineticTheoryModel>(name),
            phase_.name()
        )
    );
}


void Foam::RASModels::cohesiveKineticTheoryModel::updateDiagnostics
(
    const volScalarField& alpha,
    const volScalarField& muKT,
    const volScalarField& muCoh
)
{
    tauYield_ = cohesionModel_->tauYield(alpha, sigmaC_);
    pTensile_ = cohesionModel_->pTensile(alpha, sigmaC_);

    // As v1912's: the kinetic granular pressure (the stock model's
    // coefficient with its gs0 and this Theta) plus the force chains
    pCompressive_ =
        granularPressureModel_->granularPressureCoeff
        (
            alpha, stockField("gs0"), phase_.rho(), e_
        )*Theta()
      + cohesionModel_->pForceChain(alpha, sigmaC_);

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


Foam::tmp<Foam::volScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::stockPPrime() const
{
    const bool first = !radialModel_.valid();
    if (first)
    {
        radialModel_ = kineticTheoryModels::radialModel::New(coeffDict_);
        frictionalStressModel_ =
            kineticTheoryModels::frictionalStressModel::New(coeffDict_);
    }

    // OpenFOAM-12's kineticTheoryModel::pPrime(), term for term
    const volScalarField& alpha = alpha_;
    const dimensionedScalar alphaMax("alphaMax", dimless, phase_.alphaMax());
    tmp<volScalarField> tpPrime
    (
        volScalarField::New
        (
            IOobject::groupName("pPrime", U_.group()),
            Theta()
           *granularPressureModel_->granularPressureCoeffPrime
            (
                alpha,
                radialModel_->g0(alpha, alphaMinFriction_, alphaMax),
                radialModel_->g0prime(alpha, alphaMinFriction_, alphaMax),
                phase_.rho(),
                e_
            )
          + frictionalStressModel_->frictionalPressurePrime
            (
                phase_, alphaMinFriction_, alphaMax
            )
        )
    );
    zeroOnNonCoupledPatches(tpPrime.ref());

    if (first)
    {
        // The copies are selected by the same entries, so they are the
        // stock sub-models; that the cell value is the one the stock
        // pPrimef() interpolates is checked rather than assumed
        const surfaceScalarField stockf(kineticTheoryModel::pPrimef());
        const surfaceScalarField rebuiltf(fvc::interpolate(tpPrime()));
        const scalar diff =
            gMax(mag(rebuiltf - stockf)().primitiveField());
        const scalar scale =
            max(gMax(mag(stockf)().primitiveField()), compat::vSmall);
        Info<< "cohesiveKineticTheory: phase " << phase_.name()
            << ", twoPhaseEulerFoam phase-pressure diffusivity: the rebuilt"
            << " pPrime interpolates to the stock pPrimef within "
            << diff/scale << " of max |pPrimef|" << endl;
        if (diff > 1e-10*scale)
        {
            FatalErrorInFunction
                << "The cell pPrime of phase " << phase_.name()
                << " rebuilt from copies of the stock sub-models differs"
                << " from the stock pPrimef by " << diff << " (max |pPrimef| "
                << scale << "): cannot form the twoPhaseEulerFoam"
                << " phase-pressure diffusivity" << exit(FatalError);
        }
    }

    return tpPrime;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::cohesivePPrime() const
{
    // Named as the stock pPrime so that the same interpolation scheme
    // applies
    tmp<volScalarField> tpPrimeCoh
    (
        volScalarField::New
        (
            IOobject::groupName("pPrime", U_.group()),
            cohesionModel_->pressurePrime(max(alpha_, scalar(0)), sigmaC_)
        )
    );
    zeroOnNonCoupledPatches(tpPrimeCoh.ref());
    return tpPrimeCoh;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::RASModels::cohesiveKineticTheoryModel::cohesiveKineticTheoryModel
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volVectorField& U,
    const surfaceScalarField& alphaRhoPhi,
    const surfaceScalarField& phi,
    const viscosity& viscosity,
    const word& type
)
:
    kineticTheoryModel(alpha, rho, U, alphaRhoPhi, phi, viscosity, type),

    phase_(refCast<const phaseModel>(viscosity)),

    equilibrium_(coeffDict_.lookup("equilibrium")),
    maxNut_
    (
        "maxNut",
        dimArea/dimTime,
        compat::getOrDefault<scalar>(coeffDict_, "maxNut", 1000)
    ),
    e_("e", dimless, compat::get<scalar>(coeffDict_, "e")),
    granularPressureModel_
    (
        kineticTheoryModels::granularPressureModel::New(coeffDict_)
    ),
    writeDiagnostics_
    (
        strictEntries::readSwitch(coeffDict_, "writeDiagnostics", false)
    ),

    // the momentum equations of the first step after a restart need it
    nuCoh_
    (
        phaseField
        (
            "nuCoh", dimArea/dimTime, IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        )
    ),
    sigmaC_(phaseField("sigmaC", dimPressure)),
    lambdaCoh_(phaseField("lambdaCoh", dimArea/dimTime)),
    thetaSourceApplied_(false),
    phasePressureDiffusivity_(false),
    phasePressureForm_(phasePressureForm::multiphaseEuler),
    rAPtr_(nullptr),
    radialModel_(),
    frictionalStressModel_(),
    alphaMinFriction_
    (
        "alphaMinFriction",
        dimless,
        compat::get<scalar>(coeffDict_, "alphaMinFriction")
    ),

    tauYield_(phaseField("tauYield", dimPressure)),
    pTensile_(phaseField("pTensile", dimPressure)),
    tauShear_(phaseField("tauShear", dimPressure)),
    Rtau_(phaseField("Rtau", dimless)),
    gammaDot_(phaseField("gammaDot", inv(dimTime))),
    lambdaTotal_(phaseField("lambda", dimArea/dimTime)),
    pCompressive_(phaseField("pCompressive", dimPressure))
{
    // Unknown entries (typos) first, then the ranges: a misspelled
    // 'cohesionModel' is reported as such, not as a missing entry
    checkCoeffs();

    cohesionModel_ = kineticTheoryModels::cohesionModel::New
    (
        coeffDict_,
        dimensionedScalar("alphaMax", dimless, phase_.alphaMax())
    );

    if (!cohesionModel_->active())
    {
        // Nothing to restart from: write nothing the stock model does not
        nuCoh_.writeOpt() = IOobject::NO_WRITE;
    }
    else
    {
        const scalar dMin = min(phase_.d()()).value();
        if (dMin <= 0)
        {
            FatalErrorInFunction
                << "Particle diameter of phase " << phase_.name()
                << " must be > 0 (d_p > 0); minimum is " << dMin
                << exit(FatalError);
        }
    }

    read();
    updateSigmaC();

    if (type == typeName)
    {
        printCoeffs(type);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::volScalarField&
Foam::RASModels::cohesiveKineticTheoryModel::Theta() const
{
    return mesh_.lookupObject<volScalarField>
    (
        IOobject::groupName("Theta", phase_.name())
    );
}


void Foam::RASModels::cohesiveKineticTheoryModel::addThetaSource
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volScalarField& Theta,
    fvMatrix<scalar>& eqn
) const
{
    thetaSourceApplied_ = true;

    if (!cohesionModel_->active())
    {
        return;
    }

    // eqn is a source of the right-hand side (fvModels): v1912's
    // "ThetaEqn -= S" is "eqn += S" here
    tmp<volScalarField> Sp, Su;
    cohesionModel_->thetaSource
    (
        alpha, rho, Theta, sigmaC_, phase_.d(), symm(fvc::grad(U_)), nuCoh_,
        Sp, Su
    );
    if (Sp.valid())
    {
        eqn += fvm::Sp(Sp(), Theta);
    }
    eqn += Su();
}


bool Foam::RASModels::cohesiveKineticTheoryModel::read()
{
    if (!kineticTheoryModel::read())
    {
        return false;
    }

    coeffDict().lookup("equilibrium") >> equilibrium_;
    maxNut_.value() =
        compat::getOrDefault<scalar>(coeffDict(), "maxNut", 1000);
    e_.value() = compat::get<scalar>(coeffDict(), "e");
    writeDiagnostics_ =
        strictEntries::readSwitch(coeffDict(), "writeDiagnostics", false);
    checkCoeffs();

    if (cohesionModel_.valid())
    {
        cohesionModel_->read();
    }

    const IOobject::writeOption wOpt =
        writeDiagnostics_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;
    for
    (
        volScalarField* f
      : {&tauYield_, &pTensile_, &tauShear_, &Rtau_, &gammaDot_,
         &pCompressive_}
    )
    {
        f->writeOpt() = wOpt;
    }
    lambdaTotal_.writeOpt() =
        scaleBulkViscosity() ? wOpt : IOobject::NO_WRITE;

    return true;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::nut() const
{
    if (!cohesionModel_->active())
    {
        return nut_;
    }
    return volScalarField::New(nut_.name(), nut_ - nuCoh_);
}


Foam::tmp<Foam::scalarField>
Foam::RASModels::cohesiveKineticTheoryModel::nut(const label patchi) const
{
    if (!cohesionModel_->active())
    {
        return nut_.boundaryField()[patchi];
    }
    return nut_.boundaryField()[patchi] - nuCoh_.boundaryField()[patchi];
}


Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::cohesiveKineticTheoryModel::pPrimef() const
{
    if
    (
        phasePressureDiffusivity_
     && phasePressureForm_ == phasePressureForm::twoPhaseEulerFoam
    )
    {
        // v1912's operator: alpha1_f alpha2_f (rA max(pPrime, 0))_f, with
        // the cell pPrime interpolated after the product with 1/A; given
        // as pPrimef to multiphaseEuler's alpha_f rA_f pPrimef (rA > 0)
        if (!rAPtr_)
        {
            FatalErrorInFunction
                << "The twoPhaseEulerFoam phase-pressure diffusivity of phase "
                << phase_.name() << " was asked for without 1/A"
                << abort(FatalError);
        }
        const volScalarField& rA = *rAPtr_;
        tmp<volScalarField> tpPrime(stockPPrime());
        if (cohesionModel_->active())
        {
            tpPrime.ref() += cohesivePPrime();
        }
        const volScalarField alphac
        (
            IOobject::groupName("alphac", U_.group()),
            max(scalar(1) - alpha_, scalar(0))
        );
        return surfaceScalarField::New
        (
            IOobject::groupName("pPrimef", U_.group()),
            fvc::interpolate(alphac)
           *fvc::interpolate
            (
                rA*max(tpPrime(), dimensionedScalar(tpPrime().dimensions(), 0))
            )
           /fvc::interpolate(rA)
        );
    }

    tmp<surfaceScalarField> tpPrimef(kineticTheoryModel::pPrimef());

    if (!cohesionModel_->active())
    {
        return tpPrimef;
    }

    tpPrimef.ref() += fvc::interpolate(cohesivePPrime());

    if (phasePressureDiffusivity_)
    {
        // The implicit operator's part; the tensile rest stays explicit in
        // the phase-pressure flux (where pPrimef >= 0 this is the identity)
        tpPrimef.ref().max(dimensionedScalar(tpPrimef().dimensions(), 0));
    }

    return tpPrimef;
}


bool Foam::RASModels::cohesiveKineticTheoryModel::scaleBulkViscosity() const
{
    return
        cohesionModel_.valid()
     && cohesionModel_->active()
     && cohesionModel_->scaleBulkViscosity();
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::cohesiveKineticTheoryModel::sigma() const
{
    tmp<volSymmTensorField> tsigma(kineticTheoryModel::sigma());
    if (scaleBulkViscosity())
    {
        // As the stock -(lambda div(phi)) I
        tsigma.ref() -= (lambdaCoh_*fvc::div(phi_))*symmTensor::I;
    }
    return tsigma;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::cohesiveKineticTheoryModel::devTau() const
{
    tmp<volSymmTensorField> tdevTau(kineticTheoryModel::devTau());
    if (scaleBulkViscosity())
    {
        tdevTau.ref() -= ((rho_*lambdaCoh_)*fvc::div(phi_))*symmTensor::I;
    }
    return tdevTau;
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::RASModels::cohesiveKineticTheoryModel::divDevTau
(
    volVectorField& U
) const
{
    tmp<fvVectorMatrix> tEqn(kineticTheoryModel::divDevTau(U));
    if (scaleBulkViscosity())
    {
        // The stock term's scheme (div is linear in the stress)
        tEqn.ref() -= fvc::div
        (
            ((rho_*lambdaCoh_)*fvc::div(phi_))
           *dimensioned<symmTensor>("I", dimless, symmTensor::I),
            "divDevTau(" + U_.name() + ')'
        );
    }
    return tEqn;
}


void Foam::RASModels::cohesiveKineticTheoryModel::correct()
{
    updateSigmaC();

    thetaSourceApplied_ = false;
    kineticTheoryModel::correct();

    const bool active = cohesionModel_->active();

    if (active && !equilibrium_ && !thetaSourceApplied_)
    {
        FatalErrorInFunction
            << "The granular-temperature equation of phase " << phase_.name()
            << " was solved without its cohesive terms: cohesionModel "
            << cohesionModel_->type() << " with equilibrium off needs, in "
            << "constant/fvModels," << nl
            << "    cohesiveTheta" << nl << "    {" << nl
            << "        type    cohesiveKineticTheorySource;" << nl
            << "        libs    (\"libcohesiveKineticTheoryModels.so\");"
            << nl << "        phase   " << phase_.name() << ';' << nl
            << "    }" << exit(FatalError);
    }

    const volScalarField alpha(max(alpha_, scalar(0)));
    const volScalarField& rho = phase_.rho();

    // The stock kinetic-collisional viscosity, after its maxNut limit
    const volScalarField muKT("muKT", rho*nut_);

    gammaDot_ = sqrt(2.0*magSqr(dev(symm(fvc::grad(U_)))));

    volScalarField muCoh("muCoh", 0*muKT);
    if (active)
    {
        const volScalarField tauY(cohesionModel_->tauYield(alpha, sigmaC_));
        const volScalarField WbyX(cohesionModel_->WbyX(Theta(), rho, tauY));
        muCoh = cohesionModel_->viscosity(tauY, WbyX, gammaDot_);

        // What maxNut leaves after the stock nu_KT and nu_fric: the total
        // is min(nu_KT + nu_fric + nu_coh, maxNut), as in v1912
        nuCoh_ = max
        (
            min(muCoh/rho, maxNut_ - nut_ - stockField("nuFric")),
            dimensionedScalar(dimArea/dimTime, 0)
        );
        nut_ += nuCoh_;

        if (scaleBulkViscosity())
        {
            // v1912: lambda (mu_KT + mu_coh)/mu_KT; here its cohesive part
            const dimensionedScalar muSmall
            (
                "muSmall", muKT.dimensions(), compat::vSmall
            );
            const volScalarField& lambda = stockField("lambda");
            lambdaCoh_ = lambda*muCoh/max(muKT, muSmall);
            lambdaTotal_ = lambda + lambdaCoh_;
        }
    }

    updateDiagnostics(alpha, muKT, muCoh);

    if (debug)
    {
        Info<< typeName << ':' << nl
            << "    max(nuCoh) = " << max(nuCoh_).value() << nl
            << "    min(pTensile) = " << min(pTensile_).value() << endl;
    }
}


// ************************************************************************* //
