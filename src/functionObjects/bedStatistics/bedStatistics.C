/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "bedStatistics.H"
#include "strictEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bedStatistics, 0);
    addToRunTimeSelectionTable(functionObject, bedStatistics, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalarList Foam::functionObjects::bedStatistics::writeSums() const
{
    return scalarList
    ({
        bedSums_.bedAlphaV,
        bedSums_.bedV,
        bedSums_.emulsionAlphaV,
        bedSums_.emulsionV,
        bedSums_.bedAlphaSpeedV,
        bedTensileV_,
        bedCompressiveV_
    });
}


void Foam::functionObjects::bedStatistics::readSums(const scalarList& sums)
{
    if (sums.size() != 7)
    {
        FatalIOErrorInFunction(dict_)
            << type() << " '" << name() << "': entry sums of the stored"
            << " state (uniform/functionObjects/functionObjectProperties of"
            << " time " << compat::timeName(time()) << ") has " << sums.size()
            << " values, not 7"
            << exit(FatalIOError);
    }
    bedSums_.bedAlphaV = sums[0];
    bedSums_.bedV = sums[1];
    bedSums_.emulsionAlphaV = sums[2];
    bedSums_.emulsionV = sums[3];
    bedSums_.bedAlphaSpeedV = sums[4];
    bedTensileV_ = sums[5];
    bedCompressiveV_ = sums[6];
}


void Foam::functionObjects::bedStatistics::writeState()
{
    setPreciseProperty("nSamples", nSamples_);
    setPreciseProperty("nPressureSamples", nPressureSamples_);
    setPreciseProperty("sums", writeSums());
    setPreciseProperty("alphaCounts", alphaCounts_);
    setProperty
    (
        solidsMotion::stateKey(),
        solidsMotion::sourceNames[motion_.motionSource()]
    );

    const volScalarField& alphaMean = alphaMeanPtr_();
    writeStateField(alphaMean);
    writeStateField(pTensileMeanPtr_());
    writeStateField(pCompressiveMeanPtr_());

    {
        volScalarField voidage
        (
            IOobject
            (
                name() + ":voidageMean",
                compat::timeName(time()),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            1 - alphaMean
        );
        writeStateField(voidage);

        const dimensionedScalar pSmall("pSmall", dimPressure, compat::vSmall);
        volScalarField ratio
        (
            IOobject
            (
                name() + ":tensileToCompressive",
                compat::timeName(time()),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mag(pTensileMeanPtr_())/max(pCompressiveMeanPtr_(), pSmall)
           *pos(pCompressiveMeanPtr_() - pSmall)
        );
        writeStateField(ratio);
    }

    // Height profile of the time-mean eps_s
    const vector up(upDirection());
    const boundBox& bb = mesh_.bounds();
    const pointField corners(bb.points());
    const scalarField hCorners(corners & up);
    const scalar hMin = min(hCorners);
    const scalar hMax = max(hCorners);
    const scalar dh = (hMax - hMin)/nHeightBins_;

    // alpha V sums, then V sums
    scalarList profile(2*nHeightBins_, Zero);
    {
        const scalarField h(mesh_.C().primitiveField() & up);
        const scalarField& V = mesh_.V();
        const scalarField& a = alphaMean.primitiveField();

        forAll(h, celli)
        {
            const label bini =
                max(0, min(label((h[celli] - hMin)/dh), nHeightBins_ - 1));
            profile[bini] += a[celli]*V[celli];
            profile[nHeightBins_ + bini] += V[celli];
        }
    }
    reduceList(profile);

    autoPtr<OFstream> osPtr(newFile("alphaProfile.dat", "height alpha_mean"));
    if (osPtr.valid())
    {
        for (label bini = 0; bini < nHeightBins_; ++bini)
        {
            const scalar V = profile[nHeightBins_ + bini];
            if (V > compat::vSmall)
            {
                osPtr() << hMin + (bini + 0.5)*dh << ' '
                    << profile[bini]/V << nl;
            }
        }
    }

    osPtr = newFile("alphaCDF.dat", "alpha_upper count CDF");
    if (osPtr.valid())
    {
        scalarList edges(nAlphaBins_);
        forAll(edges, bini)
        {
            edges[bini] = scalar(bini + 1)/nAlphaBins_;
        }
        writeHistogram(osPtr(), edges, alphaCounts_);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::bedStatistics::bedStatistics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    cohesivePhaseFunctionObject(name, runTime, dict),
    bed_(),
    nHeightBins_(50),
    nAlphaBins_(100),
    nPressureSamples_(0),
    bedSums_(),
    bedTensileV_(0),
    bedCompressiveV_(0),
    alphaCounts_()
{
    read(dict);

    alphaMeanPtr_.reset(newStateField<scalar>("alphaMean", dimless).ptr());
    pTensileMeanPtr_.reset
    (
        newStateField<scalar>("pTensileMean", dimPressure).ptr()
    );
    pCompressiveMeanPtr_.reset
    (
        newStateField<scalar>("pCompressiveMean", dimPressure).ptr()
    );

    if (restartAllowed() && foundProperty("sums"))
    {
        const scalarList counts(getProperty<scalarList>("alphaCounts"));
        if (counts.size() != alphaCounts_.size())
        {
            FatalIOErrorInFunction(dict)
                << "Entry nAlphaBins = " << nAlphaBins_ << " of " << type()
                << " '" << this->name() << "' differs from the "
                << counts.size() << " bins of the stored state: keep it or"
                << " set restartOnRestart true"
                << exit(FatalIOError);
        }
        motion_.checkStored(*this, dict);
        alphaCounts_ = counts;
        readSums(getProperty<scalarList>("sums"));
        nSamples_ = getProperty<scalar>("nSamples");
        nPressureSamples_ = getProperty<scalar>("nPressureSamples");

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

bool Foam::functionObjects::bedStatistics::read(const dictionary& dict)
{
    using namespace strictEntries;

    cohesivePhaseFunctionObject::read(dict);

    motion_.read(*this, dict);
    pTensileName_ = fieldName(dict, "pTensile");
    pCompressiveName_ = fieldName(dict, "pCompressive");

    bed_.read(dict);
    nHeightBins_ =
        readBoundedLabel(dict, "nHeightBins", 50, bounds(1, false, 1e5, false));
    nAlphaBins_ =
        readBoundedLabel(dict, "nAlphaBins", 100, bounds(1, false, 1e5, false));

    if (alphaCounts_.size() != nAlphaBins_)
    {
        alphaCounts_.setSize(nAlphaBins_);
        alphaCounts_ = 0;
    }

    wordList own
    ({
        "pTensile", "pCompressive", "nHeightBins", "nAlphaBins"
    });
    own.append(bedSampler::entries());
    own.append(solidsMotion::entries());
    checkKnownEntries(dict, own);

    return true;
}


void Foam::functionObjects::bedStatistics::sample()
{
    const tmp<volScalarField::Internal> talpha
    (
        getField<scalar>(alphaName_, "phase")
    );

    const scalarField& alpha = talpha();
    const scalarField& V = mesh_.V();
    const vectorField J(motion_.fluxDensity(*this, alpha));

    // Running per-cell mean
    nSamples_ += 1;
    {
        scalarField& mean = alphaMeanPtr_->primitiveFieldRef();
        mean += (alpha - mean)/nSamples_;
    }

    const scalarField bed(bed_.bed(alpha));
    const scalarField bedV(bed*V);
    bedSums_ += bed_.sample(alpha, J, V, bedV);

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

        // Reduced as a list, like the bed sums (bedSampler::sample)
        scalarList pressureV
        ({
            sum(mag(compat::field(tpT()))*bedV),
            sum(compat::field(tpC())*bedV)
        });
        reduceList(pressureV);
        bedTensileV_ += pressureV[0];
        bedCompressiveV_ += pressureV[1];

        nPressureSamples_ += 1;
        scalarField& pTmean = pTensileMeanPtr_->primitiveFieldRef();
        scalarField& pCmean = pCompressiveMeanPtr_->primitiveFieldRef();
        pTmean += (compat::field(tpT()) - pTmean)/nPressureSamples_;
        pCmean += (compat::field(tpC()) - pCmean)/nPressureSamples_;
    }

    // The eps_s histogram of the bed cells
    scalarList binCounts(nAlphaBins_, Zero);
    forAll(alpha, celli)
    {
        if (bed[celli] > 0)
        {
            const label bini =
                max(0, min(label(alpha[celli]*nAlphaBins_), nAlphaBins_ - 1));
            binCounts[bini] += 1;
        }
    }
    reduceList(binCounts);
    forAll(alphaCounts_, bini)
    {
        alphaCounts_[bini] += binCounts[bini];
    }

    const scalar tensileToCompressive =
        bedSampler::sums::ratio(bedTensileV_, bedCompressiveV_);

    Log << type() << ' ' << name() << ": alphaBed = " << bedSums_.alphaBed()
        << ", alphaEmulsion = " << bedSums_.alphaEmulsion()
        << ", meanSolidsSpeed = " << bedSums_.meanSolidsSpeed()
        << ", tensileToCompressive = " << tensileToCompressive << endl;

    writeSeries
    (
        "bedStatistics.dat",
        "time alphaBed alphaEmulsion meanSolidsSpeed tensileToCompressive",
        scalarList
        ({
            bedSums_.alphaBed(),
            bedSums_.alphaEmulsion(),
            bedSums_.meanSolidsSpeed(),
            tensileToCompressive
        })
    );
}


// ************************************************************************* //
