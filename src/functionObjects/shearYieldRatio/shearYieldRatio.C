/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "shearYieldRatio.H"
#include "strictEntries.H"
#include "bedSampler.H"
#include "addToRunTimeSelectionTable.H"
#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(shearYieldRatio, 0);
    addToRunTimeSelectionTable(functionObject, shearYieldRatio, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalarList Foam::functionObjects::shearYieldRatio::upperEdges() const
{
    scalarList edges(nBins_ + 2);
    const scalar logRange = Foam::log(RtauMax_/RtauMin_);

    edges[0] = RtauMin_;
    for (label bini = 1; bini <= nBins_; ++bini)
    {
        edges[bini] = RtauMin_*Foam::exp(logRange*scalar(bini)/nBins_);
    }
    edges[nBins_] = RtauMax_;
    edges[nBins_ + 1] = std::numeric_limits<scalar>::infinity();

    return edges;
}


void Foam::functionObjects::shearYieldRatio::writeState()
{
    setPreciseProperty("counts", counts_);
    setPreciseProperty("nBelowOne", nBelowOne_);
    setPreciseProperty("nBed", nSampled_);
    setPreciseProperty("nSamples", nSamples_);
    setProperty("RtauCells", RtauSource::cellSetNames[RtauCells_]);

    autoPtr<OFstream> osPtr(newFile("RtauCDF.dat", "Rtau_upper count CDF"));
    if (osPtr.valid())
    {
        scalarList edges(upperEdges());
        writeHistogram(osPtr(), edges, counts_);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::shearYieldRatio::shearYieldRatio
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    cohesivePhaseFunctionObject(name, runTime, dict),
    Rtau_(),
    RtauCells_(RtauSource::cellSet::bed),
    alphaMin_(0.05),
    RtauMin_(1e-4),
    RtauMax_(1e4),
    nBins_(80),
    nBelowOne_(0),
    nSampled_(0)
{
    read(dict);

    if (restartAllowed() && foundProperty("counts"))
    {
        scalarList counts(getProperty<scalarList>("counts"));
        RtauSource::checkStoredCells(*this, dict, RtauCells_);
        if (counts.size() == counts_.size())
        {
            counts_ = counts;
            nBelowOne_ = getProperty<scalar>("nBelowOne");
            nSampled_ = getProperty<scalar>("nBed");
            nSamples_ = getProperty<scalar>("nSamples");

            Info<< "    " << this->name() << ": restarting with "
                << nSamples_ << " samples, F = " << F() << endl;
        }
        else
        {
            WarningInFunction
                << "Stored histogram of " << this->name() << " has "
                << counts.size() << " bins, not " << counts_.size()
                << " (nBins changed): starting afresh" << endl;
        }
    }
    else if (stateRequired())
    {
        missingState
        (
            "entry counts of uniform/functionObjects/functionObjectProperties"
        );
    }
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

bool Foam::functionObjects::shearYieldRatio::read(const dictionary& dict)
{
    using namespace strictEntries;

    cohesivePhaseFunctionObject::read(dict);

    Rtau_.read(*this, dict);
    RtauCells_ = RtauSource::readCells(dict);

    alphaMin_ = bedSampler::readAlphaMin(dict);
    RtauMin_ = readBounded(dict, "RtauMin", 1e-4, bounds::finiteAbove(0));
    RtauMax_ = readBoundedBy
    (
        dict, "RtauMax", 1e4, bounds(RtauMin_, true, bounds::inf(), true),
        " (RtauMin)"
    );

    nBins_ = readBoundedLabel(dict, "nBins", 80, bounds(1, false, 1e5, false));

    if (counts_.size() != nBins_ + 2)
    {
        counts_.setSize(nBins_ + 2);
        counts_ = 0;
        nBelowOne_ = 0;
        nSampled_ = 0;
        nSamples_ = 0;
    }

    wordList own({"alphaMin", "RtauCells", "RtauMin", "RtauMax", "nBins"});
    own.append(RtauSource::entries());
    checkKnownEntries(dict, own);

    return true;
}


void Foam::functionObjects::shearYieldRatio::sample()
{
    const tmp<volScalarField::Internal> talpha
    (
        getField<scalar>(alphaName_, "phase")
    );
    const tmp<volScalarField::Internal> tRtau(Rtau_.field(*this));

    const scalarField& R = tRtau();
    const scalarField sampled
    (
        RtauSource::mask(RtauCells_, bedSampler::bed(talpha(), alphaMin_))
    );

    const scalar logRange = Foam::log(RtauMax_/RtauMin_);

    // This sample's counts: the bins, N(R < 1), N (exact in a scalar, so
    // the reductions' order does not matter)
    scalarList binCounts(nBins_ + 2, Zero);
    scalar nBelowOne = 0;
    scalar nSampled = 0;

    forAll(sampled, celli)
    {
        if (sampled[celli] > 0)
        {
            const scalar r = R[celli];

            nSampled += 1;
            if (r < 1)
            {
                nBelowOne += 1;
            }

            label bini = 0;
            if (r >= RtauMax_)
            {
                bini = nBins_ + 1;
            }
            else if (r >= RtauMin_)
            {
                bini =
                    1
                  + min
                    (
                        label(nBins_*Foam::log(r/RtauMin_)/logRange),
                        nBins_ - 1
                    );
            }
            binCounts[bini] += 1;
        }
    }

    reduceList(binCounts);
    reduce(nBelowOne, sumOp<scalar>());
    reduce(nSampled, sumOp<scalar>());

    forAll(counts_, bini)
    {
        counts_[bini] += binCounts[bini];
    }
    nBelowOne_ += nBelowOne;
    nSampled_ += nSampled;
    nSamples_ += 1;

    Log << type() << ' ' << name() << ": F(Rtau < 1) = " << F()
        << " over " << nSamples_ << " samples" << endl;

    writeSeries
    (
        "F.dat",
        "time F_Rtau_lt_1 nSamples",
        scalarList({F(), nSamples_})
    );
}



bool Foam::functionObjects::shearYieldRatio::end()
{
    writeState();

    return true;
}


// ************************************************************************* //
