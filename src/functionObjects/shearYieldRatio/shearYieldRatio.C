/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "shearYieldRatio.H"
#include "strictEntries.H"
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
    setPreciseProperty("nBed", nBed_);
    setPreciseProperty("nSamples", nSamples_);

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
    alphaMin_(0.05),
    RtauMin_(1e-4),
    RtauMax_(1e4),
    nBins_(80),
    nBelowOne_(0),
    nBed_(0)
{
    read(dict);

    if (restartAllowed() && foundProperty("counts"))
    {
        scalarList counts(getProperty<scalarList>("counts"));
        if (counts.size() == counts_.size())
        {
            counts_ = counts;
            nBelowOne_ = getProperty<scalar>("nBelowOne");
            nBed_ = getProperty<scalar>("nBed");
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

    readRtauEntries(dict);

    alphaMin_ = readBounded(dict, "alphaMin", 0.05, bounds(0, false, 1, true));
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
        nBed_ = 0;
        nSamples_ = 0;
    }

    checkKnownEntries
    (
        dict,
        wordList
        ({
            "alphaMin", "RtauMin", "RtauMax", "nBins", "Rtau", "tauShear",
            "tauYield"
        })
    );

    return true;
}


void Foam::functionObjects::shearYieldRatio::sample()
{
    const tmp<volScalarField::Internal> talpha
    (
        getField<scalar>(alphaName_, "phase")
    );
    const tmp<volScalarField::Internal> tRtau(Rtau());

    const scalarField& alpha = talpha();
    const scalarField& R = tRtau();

    const scalar logRange = Foam::log(RtauMax_/RtauMin_);

    // Increments of this sample: bins, then N(R < 1), then N
    scalarList increments(nBins_ + 4, Zero);

    forAll(alpha, celli)
    {
        if (alpha[celli] > alphaMin_)
        {
            const scalar r = R[celli];

            increments[nBins_ + 3] += 1;
            if (r < 1)
            {
                increments[nBins_ + 2] += 1;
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
            increments[bini] += 1;
        }
    }

    reduceList(increments);

    forAll(counts_, bini)
    {
        counts_[bini] += increments[bini];
    }
    nBelowOne_ += increments[nBins_ + 2];
    nBed_ += increments[nBins_ + 3];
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
