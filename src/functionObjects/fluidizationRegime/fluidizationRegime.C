/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "fluidizationRegime.H"
#include "strictEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(fluidizationRegime, 0);
    addToRunTimeSelectionTable
    (
        functionObject,
        fluidizationRegime,
        dictionary
    );
}
}


const Foam::Enum<Foam::functionObjects::fluidizationRegime::regime>
Foam::functionObjects::fluidizationRegime::regimeNames
({
    { regime::bubbling, "bubbling" },
    { regime::bubblingClustering, "bubblingClustering" },
    { regime::bubblelessExpansion, "bubblelessExpansion" },
    { regime::stationary, "stationary" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalarList Foam::functionObjects::fluidizationRegime::evidence() const
{
    const auto ratio = [](const scalar a, const scalar b)
    {
        return mag(b) > VSMALL ? a/b : 0;
    };

    return scalarList
    ({
        ratio(sums_[0], sums_[1]),
        sqrt(max(ratio(alphaM2_, sums_[3]), 0)),
        alphaMean_,
        ratio(sums_[4], sums_[5]),
        ratio(sums_[7], sums_[6]),
        ratio(sums_[2], sums_[1])
    });
}


Foam::functionObjects::fluidizationRegime::regime
Foam::functionObjects::fluidizationRegime::classify
(
    const scalarList& e
) const
{
    const scalar F = e[0];
    const scalar spread = e[1];
    const scalar alphaBed = e[2];
    const scalar alphaEmulsion = e[3];
    const scalar speed = e[4];
    const scalar tensileFraction = e[5];

    if (tensileFraction >= tensileFractionStationary_ && speed <= speedMax_)
    {
        return regime::stationary;
    }

    if
    (
        F >= FBubbleless_
     && spread <= alphaSpreadMax_
     && mag(alphaBed - alphaEmulsion) <= alphaDifferenceMax_
     && speed <= speedMax_
    )
    {
        return regime::bubblelessExpansion;
    }

    if (F >= FBubbling_)
    {
        return regime::bubblingClustering;
    }

    return regime::bubbling;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::fluidizationRegime::fluidizationRegime
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    cohesivePhaseFunctionObject(name, runTime, dict),
    alphaMin_(0.05),
    emulsionAlpha_(0.3),
    FBubbling_(0.8),
    FBubbleless_(0.98),
    alphaSpreadMax_(0.03),
    alphaDifferenceMax_(0.01),
    speedMax_(0.01),
    tensileFractionStationary_(0.5),
    sums_(8, Zero),
    alphaMean_(0),
    alphaM2_(0),
    FBatches_(),
    alphaBedBatches_(),
    alphaEmulsionBatches_(),
    speedBatches_(),
    tensileBatches_(),
    windowStart_(-1),
    lastRegime_(-1)
{
    read(dict);

    if (restartAllowed() && foundProperty("sums"))
    {
        sums_ = getProperty<scalarList>("sums");
        alphaMean_ = getProperty<scalar>("alphaMean");
        alphaM2_ = getProperty<scalar>("alphaM2");
        nSamples_ = getProperty<scalar>("nSamples");
        windowStart_ = getProperty<scalar>("windowStart", -1);
        readBatchState("FBatches", FBatches_);
        readBatchState("alphaBedBatches", alphaBedBatches_);
        readBatchState("alphaEmulsionBatches", alphaEmulsionBatches_);
        readBatchState("speedBatches", speedBatches_);
        readBatchState("tensileBatches", tensileBatches_);

        Info<< "    " << this->name() << ": restarting with "
            << nSamples_ << " samples" << endl;
    }
    else if (stateRequired())
    {
        missingState
        (
            "entry sums of uniform/functionObjects/functionObjectProperties"
        );
    }
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

bool Foam::functionObjects::fluidizationRegime::read(const dictionary& dict)
{
    using namespace strictEntries;

    cohesivePhaseFunctionObject::read(dict);

    readRtauEntries(dict);
    UName_ = fieldName(dict, "U");
    pTensileName_ = fieldName(dict, "pTensile");
    pCompressiveName_ = fieldName(dict, "pCompressive");

    alphaMin_ = readBounded(dict, "alphaMin", 0.05, bounds(0, false, 1, true));
    emulsionAlpha_ =
        readBounded(dict, "emulsionAlpha", 0.3, bounds(0, true, 1, false));
    FBubbling_ =
        readBounded(dict, "FBubbling", 0.8, bounds(0, false, 1, false));
    FBubbleless_ = readBoundedBy
    (
        dict, "FBubbleless", 0.98, bounds(FBubbling_, false, 1, false),
        " (FBubbling)"
    );
    alphaSpreadMax_ =
        readBounded(dict, "alphaSpreadMax", 0.03, bounds(0, false, 1, false));
    alphaDifferenceMax_ = readBounded
    (
        dict, "alphaDifferenceMax", 0.01, bounds(0, false, 1, false)
    );
    speedMax_ = readBounded(dict, "speedMax", 0.01, bounds::finiteAtLeast(0));
    tensileFractionStationary_ = readBounded
    (
        dict, "tensileFractionStationary", 0.5, bounds(0, false, 1, false)
    );

    checkKnownEntries
    (
        dict,
        wordList
        ({
            "U", "pTensile", "pCompressive", "alphaMin", "emulsionAlpha",
            "FBubbling", "FBubbleless", "alphaSpreadMax",
            "alphaDifferenceMax", "speedMax", "tensileFractionStationary",
            "Rtau", "tauShear", "tauYield"
        })
    );

    return true;
}


void Foam::functionObjects::fluidizationRegime::sample()
{
    const tmp<volScalarField::Internal> talpha
    (
        getField<scalar>(alphaName_, "phase")
    );
    const tmp<volVectorField::Internal> tU(getField<vector>(UName_, "U"));
    const tmp<volScalarField::Internal> tRtau(Rtau());

    const scalarField& alpha = talpha();
    const scalarField& V = mesh_.V();

    const scalarField bed(pos(alpha - alphaMin_));
    const scalarField emulsion(pos0(alpha - emulsionAlpha_));
    const scalarField bedV(bed*V);
    const scalarField emulsionV(emulsion*V);

    scalarList increments(8, Zero);
    increments[0] = sum(bed*neg(tRtau().field() - 1));
    increments[1] = sum(bed);

    if
    (
        foundField<scalar>(pTensileName_)
     && foundField<scalar>(pCompressiveName_)
    )
    {
        const tmp<volScalarField::Internal> tpT
        (
            getField<scalar>(pTensileName_, "pTensile")
        );
        const tmp<volScalarField::Internal> tpC
        (
            getField<scalar>(pCompressiveName_, "pCompressive")
        );
        increments[2] = sum(bed*neg(tpT().field() + tpC().field()));
    }

    increments[3] = sum(bedV);
    increments[4] = sum(alpha*emulsionV);
    increments[5] = sum(emulsionV);
    increments[6] = sum(alpha*bedV);
    increments[7] = sum(alpha*mag(tU().field())*bedV);

    reduceList(increments);

    // Pool the eps_s mean and M2 of this sample (two passes) with the
    // running ones (Chan, Golub & LeVeque)
    const scalar Wb = increments[3];
    if (Wb > VSMALL)
    {
        const scalar meanb = increments[6]/Wb;
        const scalar M2b = gSum(bedV*sqr(alpha - meanb));
        const scalar W = sums_[3];
        const scalar Wnew = W + Wb;
        const scalar delta = meanb - alphaMean_;

        alphaMean_ += delta*Wb/Wnew;
        alphaM2_ += M2b + sqr(delta)*W*Wb/Wnew;
    }

    forAll(sums_, i)
    {
        sums_[i] += increments[i];
    }
    nSamples_ += 1;

    FBatches_.add(increments[0], increments[1]);
    alphaBedBatches_.add(increments[6], increments[3]);
    alphaEmulsionBatches_.add(increments[4], increments[5]);
    speedBatches_.add(increments[7], increments[6]);
    tensileBatches_.add(increments[2], increments[1]);
    if (windowStart_ < 0)
    {
        windowStart_ = time().value();
    }

    const scalarList e(evidence());
    const regime r = classify(e);

    if (label(r) != lastRegime_)
    {
        Info<< type() << ' ' << name() << ": regime "
            << regimeNames[r] << " at time " << time().timeName() << endl;
        lastRegime_ = label(r);
    }

    Log << type() << ' ' << name() << ": " << regimeNames[r]
        << " F = " << e[0] << " alphaSpread = " << e[1]
        << " alphaBed = " << e[2] << " alphaEmulsion = " << e[3]
        << " meanSolidsSpeed = " << e[4]
        << " tensileCellFraction = " << e[5] << endl;

    if (Pstream::master())
    {
        if (!seriesPtr_.valid())
        {
            seriesPtr_ = newFile
            (
                "regime.dat",
                "time regime F_Rtau_lt_1 alphaSpread alphaBed alphaEmulsion"
                " meanSolidsSpeed tensileCellFraction F_stdErr"
                " alphaBed_stdErr alphaEmulsion_stdErr meanSolidsSpeed_stdErr"
                " tensileCellFraction_stdErr nBatches batchSize windowStart"
                " F_drift alphaBed_drift alphaEmulsion_drift"
                " meanSolidsSpeed_drift tensileCellFraction_drift"
            );
        }

        OFstream& os = seriesPtr_();
        os  << time().timeName() << ' ' << regimeNames[r];
        for (const scalar v : e)
        {
            os  << ' ' << v;
        }
        os  << ' ' << FBatches_.standardError()
            << ' ' << alphaBedBatches_.standardError()
            << ' ' << alphaEmulsionBatches_.standardError()
            << ' ' << speedBatches_.standardError()
            << ' ' << tensileBatches_.standardError()
            << ' ' << FBatches_.nBatches() << ' ' << FBatches_.batchSize()
            << ' ' << windowStart_
            << ' ' << FBatches_.drift()
            << ' ' << alphaBedBatches_.drift()
            << ' ' << alphaEmulsionBatches_.drift()
            << ' ' << speedBatches_.drift()
            << ' ' << tensileBatches_.drift() << endl;
    }
}


void Foam::functionObjects::fluidizationRegime::writeState()
{
    setPreciseProperty("sums", sums_);
    setPreciseProperty("alphaMean", alphaMean_);
    setPreciseProperty("alphaM2", alphaM2_);
    setPreciseProperty("nSamples", nSamples_);
    setPreciseProperty("windowStart", windowStart_);
    setPreciseProperty("FBatches", FBatches_.state());
    setPreciseProperty("alphaBedBatches", alphaBedBatches_.state());
    setPreciseProperty
    (
        "alphaEmulsionBatches",
        alphaEmulsionBatches_.state()
    );
    setPreciseProperty("speedBatches", speedBatches_.state());
    setPreciseProperty("tensileBatches", tensileBatches_.state());
}


// ************************************************************************* //
