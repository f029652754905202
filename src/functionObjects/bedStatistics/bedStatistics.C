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

Foam::scalarList Foam::functionObjects::bedStatistics::values() const
{
    const auto ratio = [](const scalar a, const scalar b)
    {
        return mag(b) > VSMALL ? a/b : 0;
    };

    return scalarList
    ({
        ratio(sums_[0], sums_[1]),
        ratio(sums_[2], sums_[3]),
        ratio(sums_[4], sums_[0]),
        ratio(sums_[5], sums_[6])
    });
}


void Foam::functionObjects::bedStatistics::writeState()
{
    setPreciseProperty("nSamples", nSamples_);
    setPreciseProperty("nPressureSamples", nPressureSamples_);
    setPreciseProperty("sums", sums_);
    setPreciseProperty("alphaCounts", alphaCounts_);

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
                time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            1 - alphaMean
        );
        writeStateField(voidage);

        const dimensionedScalar pSmall("pSmall", dimPressure, VSMALL);
        volScalarField ratio
        (
            IOobject
            (
                name() + ":tensileToCompressive",
                time().timeName(),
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
            if (V > VSMALL)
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
    alphaMin_(0.05),
    emulsionAlpha_(0.3),
    nHeightBins_(50),
    nAlphaBins_(100),
    nPressureSamples_(0),
    sums_(7, Zero),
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
        alphaCounts_ = counts;
        sums_ = getProperty<scalarList>("sums");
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

    UName_ = fieldName(dict, "U");
    pTensileName_ = fieldName(dict, "pTensile");
    pCompressiveName_ = fieldName(dict, "pCompressive");

    alphaMin_ = readBounded(dict, "alphaMin", 0.05, bounds(0, false, 1, true));
    emulsionAlpha_ =
        readBounded(dict, "emulsionAlpha", 0.3, bounds(0, true, 1, false));
    nHeightBins_ =
        readBoundedLabel(dict, "nHeightBins", 50, bounds(1, false, 1e5, false));
    nAlphaBins_ =
        readBoundedLabel(dict, "nAlphaBins", 100, bounds(1, false, 1e5, false));

    if (alphaCounts_.size() != nAlphaBins_)
    {
        alphaCounts_.setSize(nAlphaBins_);
        alphaCounts_ = 0;
    }

    checkKnownEntries
    (
        dict,
        wordList
        ({
            "U", "pTensile", "pCompressive", "alphaMin", "emulsionAlpha",
            "nHeightBins", "nAlphaBins"
        })
    );

    return true;
}


void Foam::functionObjects::bedStatistics::sample()
{
    const tmp<volScalarField::Internal> talpha
    (
        getField<scalar>(alphaName_, "phase")
    );
    const tmp<volVectorField::Internal> tU(getField<vector>(UName_, "U"));

    const scalarField& alpha = talpha();
    const scalarField& V = mesh_.V();

    // Running per-cell mean
    nSamples_ += 1;
    {
        scalarField& mean = alphaMeanPtr_->primitiveFieldRef();
        mean += (alpha - mean)/nSamples_;
    }

    const scalarField bed(pos(alpha - alphaMin_));
    const scalarField emulsion(pos0(alpha - emulsionAlpha_));
    const scalarField bedV(bed*V);
    const scalarField emulsionV(emulsion*V);

    // Increments: the 7 sums, then the histogram
    scalarList increments(7 + nAlphaBins_, Zero);
    increments[0] = sum(alpha*bedV);
    increments[1] = sum(bedV);
    increments[2] = sum(alpha*emulsionV);
    increments[3] = sum(emulsionV);
    increments[4] = sum(alpha*mag(tU().field())*bedV);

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

        increments[5] = sum(mag(tpT().field())*bedV);
        increments[6] = sum(tpC().field()*bedV);

        nPressureSamples_ += 1;
        scalarField& pTmean = pTensileMeanPtr_->primitiveFieldRef();
        scalarField& pCmean = pCompressiveMeanPtr_->primitiveFieldRef();
        pTmean += (tpT().field() - pTmean)/nPressureSamples_;
        pCmean += (tpC().field() - pCmean)/nPressureSamples_;
    }

    forAll(alpha, celli)
    {
        if (bed[celli] > 0)
        {
            const label bini =
                max(0, min(label(alpha[celli]*nAlphaBins_), nAlphaBins_ - 1));
            increments[7 + bini] += 1;
        }
    }

    reduceList(increments);

    for (label i = 0; i < 7; ++i)
    {
        sums_[i] += increments[i];
    }
    forAll(alphaCounts_, bini)
    {
        alphaCounts_[bini] += increments[7 + bini];
    }

    const scalarList vals(values());

    Log << type() << ' ' << name() << ": alphaBed = " << vals[0]
        << ", alphaEmulsion = " << vals[1]
        << ", meanSolidsSpeed = " << vals[2]
        << ", tensileToCompressive = " << vals[3] << endl;

    writeSeries
    (
        "bedStatistics.dat",
        "time alphaBed alphaEmulsion meanSolidsSpeed tensileToCompressive",
        vals
    );
}




// ************************************************************************* //
