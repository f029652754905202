/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "fluidizationRegime.H"
#include "strictEntries.H"
#include "addToRunTimeSelectionTable.H"
#include "connectedCells.H"
#include "wordRe.H"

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


const Foam::compat::Enum<Foam::functionObjects::fluidizationRegime::regime>
Foam::functionObjects::fluidizationRegime::regimeNames
({
    { regime::bubbling, "bubbling" },
    { regime::bubblingClustering, "bubblingClustering" },
    { regime::bubblelessExpansion, "bubblelessExpansion" },
    { regime::stationary, "stationary" },
    { regime::liftedPlug, "liftedPlug" },
});


// The bins of bedStatistics' alphaCDF
const Foam::scalar Foam::functionObjects::fluidizationRegime::binWidth = 0.01;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::functionObjects::fluidizationRegime::evidence
Foam::functionObjects::fluidizationRegime::currentEvidence() const
{
    evidence e;
    e.F = FBatches_.value();
    e.alphaSpread =
        sqrt
        (
            max(bedSampler::sums::ratio(alphaM2_, alphaBedBatches_.denSum()), 0)
        );
    e.alphaBed = alphaMean_;
    e.alphaEmulsion = alphaEmulsionBatches_.value();
    e.meanSolidsSpeed = speedBatches_.value();
    e.tensileCellFraction = tensileBatches_.value();
    e.bandFraction = bandFraction();
    e.liftVelocity = liftBatches_.value();
    e.channelFraction = channelBatches_.value();
    e.massCentreHeight =
        heightBatches_.nSamples() > 0
      ? heightBatches_.value()
      : std::numeric_limits<scalar>::quiet_NaN();
    return e;
}


Foam::scalar Foam::functionObjects::fluidizationRegime::bandFraction() const
{
    const scalar total = sum(alphaHistogram_);
    if (total <= compat::vSmall)
    {
        return 0;
    }

    const label width = label(std::round(bandWidth_/binWidth));
    scalar best = 0;
    for (label first = 0; first + width <= alphaHistogram_.size(); ++first)
    {
        scalar inBand = 0;
        for (label i = first; i < first + width; ++i)
        {
            inBand += alphaHistogram_[i];
        }
        best = max(best, inBand);
    }

    return best/total;
}


Foam::functionObjects::fluidizationRegime::regime
Foam::functionObjects::fluidizationRegime::classify
(
    const evidence& e
) const
{
    // First: a bed rising out of the domain, or already up there, is in no
    // fluidization regime (a NaN height, no distributor area, meets nothing)
    if
    (
        e.liftVelocity >= liftVelocityMax_
     || e.massCentreHeight >= massCentreHeightMax_
    )
    {
        return regime::liftedPlug;
    }

    // Held by cohesion: tension-dominated, or yield-dominated throughout
    // (a packed bed above eps_c, whose force-chain pressure is positive)
    if
    (
        (
            e.tensileCellFraction >= tensileFractionStationary_
         || e.F >= FBubbleless_
        )
     && e.meanSolidsSpeed <= speedMax_
     && (
            e.channelFraction >= channelFractionMin_
         || e.alphaBed >= alphaFixedBed_
        )
    )
    {
        return regime::stationary;
    }

    if
    (
        e.F >= FBubbleless_
     && e.bandFraction >= bandFractionMin_
     && e.alphaSpread <= alphaSpreadMax_
     && mag(e.alphaBed - e.alphaEmulsion) <= alphaDifferenceMax_
     && e.meanSolidsSpeed <= speedMax_
     && e.alphaBed < alphaFixedBed_
    )
    {
        return regime::bubblelessExpansion;
    }

    if (e.F >= FBubbling_)
    {
        return regime::bubblingClustering;
    }

    return regime::bubbling;
}


Foam::labelHashSet Foam::functionObjects::fluidizationRegime::readPatches
(
    const dictionary& dict,
    const word& key,
    const word& defaultName
) const
{
    const List<wordRe> patterns
    (
        compat::getOrDefault<List<wordRe>>
        (
            dict, key, List<wordRe>(1, wordRe(defaultName))
        )
    );

    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    labelHashSet ids;
    forAll(patches, patchi)
    {
        for (const wordRe& pattern : patterns)
        {
            if (pattern.match(patches[patchi].name()))
            {
                ids.insert(patchi);
            }
        }
    }

    if (ids.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << patterns << " in " << dict.name()
            << " selects no patch: valid are names or regular expressions"
            << " of the mesh's patches " << patches.names()
            << exit(FatalIOError);
    }

    return ids;
}


bool Foam::functionObjects::fluidizationRegime::channelled
(
    const scalarField& alpha
) const
{
    boolList lean(alpha.size());
    forAll(alpha, celli)
    {
        lean[celli] = alpha[celli] < channelAlpha_;
    }

    const labelList region(connectedCells::regions(mesh_, lean));
    const labelHashSet fromDistributor
    (
        connectedCells::patchRegions(mesh_, region, distributorPatches_)
    );
    const labelHashSet toOutlet
    (
        connectedCells::patchRegions(mesh_, region, outletPatches_)
    );

    for (const label r : fromDistributor.toc())
    {
        if (toOutlet.found(r))
        {
            return true;
        }
    }
    return false;
}


void Foam::functionObjects::fluidizationRegime::readSumsState()
{
    // The layout of the list sums of those states: N(R<1), N bed,
    // N tensile, bed V, emulsion alpha V, emulsion V, bed alpha V,
    // bed alpha |U| V
    const scalarList sums(getProperty<scalarList>("sums", scalarList()));

    const auto restore = [&]
    (
        const word& key,
        batchMeans& stats,
        const label num,
        const label den
    )
    {
        if (readBatchState(key, stats))
        {
            return;
        }
        if (sums.size() != 8)
        {
            missingState
            (
                "entry " + key
              + " of uniform/functionObjects/functionObjectProperties"
            );
        }
        stats.addEarlierSums(sums[num], sums[den]);
    };

    restore("FBatches", FBatches_, 0, 1);
    restore("alphaBedBatches", alphaBedBatches_, 6, 3);
    restore("alphaEmulsionBatches", alphaEmulsionBatches_, 4, 5);
    restore("speedBatches", speedBatches_, 7, 6);
    restore("tensileBatches", tensileBatches_, 2, 1);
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
    Rtau_(),
    RtauCells_(RtauSource::cellSet::bed),
    bed_(),
    FBubbling_(0.8),
    FBubbleless_(0.98),
    alphaSpreadMax_(1),
    alphaDifferenceMax_(0.01),
    speedMax_(0.01),
    tensileFractionStationary_(0.5),
    bandWidth_(0.03),
    bandFractionMin_(0.6),
    liftVelocityMax_(0.005),
    channelAlpha_(0.2),
    channelFractionMin_(0.25),
    alphaFixedBed_(0.5),
    massCentreHeightMax_(1.6),
    distributorPatches_(),
    outletPatches_(),
    up_(Zero),
    distributorHeight_(0),
    distributorArea_(0),
    alphaHistogram_(label(std::round(1/binWidth)), Zero),
    alphaMean_(0),
    alphaM2_(0),
    FBatches_(),
    alphaBedBatches_(),
    alphaEmulsionBatches_(),
    speedBatches_(),
    tensileBatches_(),
    liftBatches_(),
    channelBatches_(),
    heightBatches_(),
    windowStart_(-1),
    lastRegime_(-1)
{
    read(dict);

    // The state: the batch means; before the standard errors existed, the
    // list sums (until then also written beside them, the same numbers)
    if
    (
        restartAllowed()
     && (foundProperty("FBatches") || foundProperty("sums"))
    )
    {
        RtauSource::checkStoredCells(*this, dict, RtauCells_);
        motion_.checkStored(*this, dict);
        alphaMean_ = getProperty<scalar>("alphaMean");
        alphaM2_ = getProperty<scalar>("alphaM2");
        nSamples_ = getProperty<scalar>("nSamples");
        windowStart_ = getProperty<scalar>("windowStart", -1);
        readSumsState();

        // Added later than the rest of the state: an older state restarts
        // them afresh (readBatchState warns for liftBatches)
        readBatchState("liftBatches", liftBatches_);
        readBatchState("channelBatches", channelBatches_);
        readBatchState("heightBatches", heightBatches_);
        if (foundProperty("alphaHistogram"))
        {
            const scalarList h(getProperty<scalarList>("alphaHistogram"));
            if (h.size() != alphaHistogram_.size())
            {
                FatalErrorInFunction
                    << type() << " '" << this->name() << "': the stored"
                    << " alphaHistogram has " << h.size() << " bins, not "
                    << alphaHistogram_.size() << exit(FatalError);
            }
            alphaHistogram_ = h;
        }
        else
        {
            WarningInFunction
                << type() << " '" << this->name() << "': the state has no"
                << " alphaHistogram (written before it existed):"
                << " bandFraction covers the samples from this restart on"
                << endl;
        }

        Info<< "    " << this->name() << ": restarting with "
            << nSamples_ << " samples" << endl;
    }
    else if (stateRequired())
    {
        missingState
        (
            "entry FBatches of"
            " uniform/functionObjects/functionObjectProperties"
        );
    }
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

bool Foam::functionObjects::fluidizationRegime::read(const dictionary& dict)
{
    using namespace strictEntries;

    cohesivePhaseFunctionObject::read(dict);

    Rtau_.read(*this, dict);
    RtauCells_ = RtauSource::readCells(dict);
    motion_.read(*this, dict);
    pTensileName_ = fieldName(dict, "pTensile");
    pCompressiveName_ = fieldName(dict, "pCompressive");

    bed_.read(dict);
    FBubbling_ =
        readBounded(dict, "FBubbling", 0.8, bounds(0, false, 1, false));
    FBubbleless_ = readBoundedBy
    (
        dict, "FBubbleless", 0.98, bounds(FBubbling_, false, 1, false),
        " (FBubbling)"
    );
    alphaSpreadMax_ =
        readBounded(dict, "alphaSpreadMax", 1, bounds(0, false, 1, false));
    alphaDifferenceMax_ = readBounded
    (
        dict, "alphaDifferenceMax", 0.01, bounds(0, false, 1, false)
    );
    speedMax_ = readBounded(dict, "speedMax", 0.01, bounds::finiteAtLeast(0));
    tensileFractionStationary_ = readBounded
    (
        dict, "tensileFractionStationary", 0.5, bounds(0, false, 1, false)
    );
    bandWidth_ =
        readBounded(dict, "bandWidth", 0.03, bounds(binWidth, false, 1, false));
    if (mag(bandWidth_/binWidth - std::round(bandWidth_/binWidth)) > 1e-6)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'bandWidth' = " << bandWidth_ << " in " << dict.name()
            << " is not a whole number of eps_s bins: valid is a multiple of "
            << binWidth << ", " << binWidth << " <= bandWidth <= 1"
            << exit(FatalIOError);
    }
    bandFractionMin_ =
        readBounded(dict, "bandFractionMin", 0.6, bounds(0, false, 1, false));
    liftVelocityMax_ =
        readBounded(dict, "liftVelocityMax", 0.005, bounds::finiteAbove(0));
    channelAlpha_ = readBoundedBy
    (
        dict, "channelAlpha", 0.2,
        bounds(0, true, bed_.emulsionAlpha(), false), "", " (emulsionAlpha)"
    );
    channelFractionMin_ = readBounded
    (
        dict, "channelFractionMin", 0.25, bounds(0, false, 1, false)
    );
    alphaFixedBed_ =
        readBounded(dict, "alphaFixedBed", 0.5, bounds(0, true, 1, false));
    massCentreHeightMax_ = readBounded
    (
        dict, "massCentreHeightMax", 1.6, bounds::finiteAbove(0)
    );
    distributorPatches_ = readPatches(dict, "distributorPatches", "inlet");
    outletPatches_ = readPatches(dict, "outletPatches", "outlet");
    up_ = upDirection();

    // Where the bed stands: the distributor's area and its area-weighted
    // mean height along up_ (the mesh does not move)
    distributorArea_ = 0;
    scalar areaHeight = 0;
    for (const label patchi : distributorPatches_.toc())
    {
        const fvPatch& patch = mesh_.boundary()[patchi];
        distributorArea_ += sum(patch.magSf());
        areaHeight += sum(patch.magSf()*(patch.Cf() & up_));
    }
    reduce(distributorArea_, sumOp<scalar>());
    reduce(areaHeight, sumOp<scalar>());
    distributorHeight_ =
        distributorArea_ > compat::vSmall ? areaHeight/distributorArea_ : 0;

    wordList own
    ({
        "pTensile", "pCompressive", "FBubbling", "FBubbleless",
        "alphaSpreadMax", "alphaDifferenceMax", "speedMax",
        "tensileFractionStationary", "RtauCells", "bandWidth",
        "bandFractionMin", "liftVelocityMax", "upDirection", "channelAlpha",
        "channelFractionMin", "alphaFixedBed", "massCentreHeightMax",
        "distributorPatches", "outletPatches"
    });
    own.append(bedSampler::entries());
    own.append(solidsMotion::entries());
    own.append(RtauSource::entries());
    checkKnownEntries(dict, own);

    return true;
}


void Foam::functionObjects::fluidizationRegime::sample()
{
    const tmp<volScalarField::Internal> talpha
    (
        getField<scalar>(alphaName_, "phase")
    );
    const tmp<volScalarField::Internal> tRtau(Rtau_.field(*this));

    const scalarField& alpha = talpha();
    const scalarField& V = mesh_.V();
    const vectorField J(motion_.fluxDensity(*this, alpha));

    const scalarField bed(bed_.bed(alpha));
    const scalarField bedV(bed*V);
    const bedSampler::sums bedSums(bed_.sample(alpha, J, V, bedV));

    // Cell counts (exact in a scalar, so the reductions' order does not
    // matter): N(R_tau < 1) and N of the sampled cells, N bed, N tensile
    const scalarField sampled(RtauSource::mask(RtauCells_, bed));
    scalar nBelowOne = sum(sampled*neg(compat::field(tRtau()) - 1));
    scalar nSampled = sum(sampled);
    scalar nBed = sum(bed);
    scalar nTensile = 0;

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
        nTensile = sum(bed*neg(compat::field(tpT()) + compat::field(tpC())));
    }

    reduce(nBelowOne, sumOp<scalar>());
    reduce(nSampled, sumOp<scalar>());
    reduce(nBed, sumOp<scalar>());
    reduce(nTensile, sumOp<scalar>());

    // Pool the eps_s mean and M2 of this sample (two passes) with the
    // running ones (Chan, Golub & LeVeque)
    const scalar Wb = bedSums.bedV;
    if (Wb > compat::vSmall)
    {
        const scalar meanb = bedSums.bedAlphaV/Wb;
        const scalar M2b = gSum(bedV*sqr(alpha - meanb));
        const scalar W = alphaBedBatches_.denSum();
        const scalar Wnew = W + Wb;
        const scalar delta = meanb - alphaMean_;

        alphaMean_ += delta*Wb/Wnew;
        alphaM2_ += M2b + sqr(delta)*W*Wb/Wnew;
    }

    // The bed volume per eps_s bin (the bins of bedStatistics' alphaCDF)
    {
        scalarList binV(alphaHistogram_.size(), Zero);
        const label last = binV.size() - 1;
        forAll(alpha, celli)
        {
            if (bed[celli] > 0)
            {
                const label bin =
                    min(max(label(alpha[celli]/binWidth), 0), last);
                binV[bin] += V[celli];
            }
        }
        reduceList(binV);
        forAll(binV, i)
        {
            alphaHistogram_[i] += binV[i];
        }
    }

    // The centre of mass's velocity, over every cell
    const scalarField alphaV(alpha*V);
    const scalar liftNum = gSum(V*(J & up_));
    const scalar liftDen = gSum(alphaV);

    const scalar channel = channelled(alpha) ? 1 : 0;

    // The solids' centre of mass above the distributor over the height the
    // same solids fill at eps_s = 1 on the distributor's area
    const scalar solidsHeight =
        distributorArea_ > compat::vSmall ? liftDen/distributorArea_ : 0;
    const scalar centreHeight =
        liftDen > compat::vSmall
      ? gSum(alphaV*((mesh_.C().primitiveField() & up_) - distributorHeight_))
       /liftDen
      : 0;
    const bool heightDefined = solidsHeight > compat::vSmall;

    nSamples_ += 1;

    FBatches_.add(nBelowOne, nSampled);
    alphaBedBatches_.add(bedSums.bedAlphaV, bedSums.bedV);
    alphaEmulsionBatches_.add(bedSums.emulsionAlphaV, bedSums.emulsionV);
    speedBatches_.add(bedSums.bedAlphaSpeedV, bedSums.bedAlphaV);
    tensileBatches_.add(nTensile, nBed);
    liftBatches_.add(liftNum, liftDen);
    channelBatches_.add(channel, 1);
    if (heightDefined)
    {
        heightBatches_.add(centreHeight/solidsHeight, 1);
    }
    if (windowStart_ < 0)
    {
        windowStart_ = time().value();
    }

    const evidence e(currentEvidence());
    const regime r = classify(e);

    if (label(r) != lastRegime_)
    {
        Info<< type() << ' ' << name() << ": regime "
            << regimeNames[r] << " at time " << compat::timeName(time())
            << endl;
        lastRegime_ = label(r);
    }

    Log << type() << ' ' << name() << ": " << regimeNames[r]
        << " F = " << e.F << " alphaSpread = " << e.alphaSpread
        << " alphaBed = " << e.alphaBed
        << " alphaEmulsion = " << e.alphaEmulsion
        << " meanSolidsSpeed = " << e.meanSolidsSpeed
        << " tensileCellFraction = " << e.tensileCellFraction
        << " bandFraction = " << e.bandFraction
        << " liftVelocity = " << e.liftVelocity
        << " channelFraction = " << e.channelFraction
        << " massCentreHeight = " << e.massCentreHeight << endl;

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
                " bandFraction liftVelocity liftVelocity_stdErr"
                " liftVelocity_drift channelFraction channelFraction_stdErr"
                " channelFraction_drift massCentreHeight"
                " massCentreHeight_stdErr massCentreHeight_drift"
            );
        }

        OFstream& os = seriesPtr_();
        os  << compat::timeName(time()) << ' ' << regimeNames[r]
            << ' ' << e.F
            << ' ' << e.alphaSpread
            << ' ' << e.alphaBed
            << ' ' << e.alphaEmulsion
            << ' ' << e.meanSolidsSpeed
            << ' ' << e.tensileCellFraction
            << ' ' << FBatches_.standardError()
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
            << ' ' << tensileBatches_.drift()
            << ' ' << e.bandFraction
            << ' ' << e.liftVelocity
            << ' ' << liftBatches_.standardError()
            << ' ' << liftBatches_.drift()
            << ' ' << e.channelFraction
            << ' ' << channelBatches_.standardError()
            << ' ' << channelBatches_.drift()
            << ' ' << e.massCentreHeight
            << ' ' << heightBatches_.standardError()
            << ' ' << heightBatches_.drift() << endl;
    }
}


void Foam::functionObjects::fluidizationRegime::writeState()
{
    setPreciseProperty("alphaMean", alphaMean_);
    setPreciseProperty("alphaM2", alphaM2_);
    setPreciseProperty("nSamples", nSamples_);
    setPreciseProperty("windowStart", windowStart_);
    setProperty("RtauCells", RtauSource::cellSetNames[RtauCells_]);
    setProperty
    (
        solidsMotion::stateKey(),
        solidsMotion::sourceNames[motion_.motionSource()]
    );
    setPreciseProperty("FBatches", FBatches_.state());
    setPreciseProperty("alphaBedBatches", alphaBedBatches_.state());
    setPreciseProperty
    (
        "alphaEmulsionBatches",
        alphaEmulsionBatches_.state()
    );
    setPreciseProperty("speedBatches", speedBatches_.state());
    setPreciseProperty("tensileBatches", tensileBatches_.state());
    setPreciseProperty("liftBatches", liftBatches_.state());
    setPreciseProperty("channelBatches", channelBatches_.state());
    setPreciseProperty("heightBatches", heightBatches_.state());
    setPreciseProperty("alphaHistogram", alphaHistogram_);
}


// ************************************************************************* //
