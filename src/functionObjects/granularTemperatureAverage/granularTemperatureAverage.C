/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "granularTemperatureAverage.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(granularTemperatureAverage, 0);
    addToRunTimeSelectionTable
    (
        functionObject,
        granularTemperatureAverage,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::granularTemperatureAverage::granularTemperatureAverage
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    cohesivePhaseFunctionObject(name, runTime, dict),
    ThetaBatches_(),
    windowStart_(-1)
{
    read(dict);

    // The state: ThetaBatches; before the standard errors existed, the
    // sums sumAlphaThetaV and sumAlphaV alone (until then also written
    // beside ThetaBatches, the same numbers)
    if
    (
        restartAllowed()
     && (foundProperty("ThetaBatches") || foundProperty("sumAlphaV"))
    )
    {
        nSamples_ = getProperty<scalar>("nSamples");
        windowStart_ = getProperty<scalar>("windowStart", -1);
        if (!readBatchState("ThetaBatches", ThetaBatches_))
        {
            ThetaBatches_.addEarlierSums
            (
                getProperty<scalar>("sumAlphaThetaV"),
                getProperty<scalar>("sumAlphaV")
            );
        }

        Info<< "    " << this->name() << ": restarting with "
            << nSamples_ << " samples, <Theta> = " << ThetaMean() << endl;
    }
    else if (stateRequired())
    {
        missingState
        (
            "entry ThetaBatches of"
            " uniform/functionObjects/functionObjectProperties"
        );
    }
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

bool Foam::functionObjects::granularTemperatureAverage::read
(
    const dictionary& dict
)
{
    cohesivePhaseFunctionObject::read(dict);

    ThetaName_ = fieldName(dict, "Theta");

    checkKnownEntries
    (
        dict,
        wordList
        ({
            "Theta"
        })
    );

    return true;
}


void Foam::functionObjects::granularTemperatureAverage::sample()
{
    const tmp<volScalarField::Internal> talpha
    (
        getField<scalar>(alphaName_, "phase")
    );
    const tmp<volScalarField::Internal> tTheta
    (
        getField<scalar>(ThetaName_, "Theta")
    );

    const scalarField alphaV(compat::field(talpha())*compat::field(mesh_.V()));

    const scalar sumAlphaThetaV = gSum(alphaV*compat::field(tTheta()));
    const scalar sumAlphaV = gSum(alphaV);

    nSamples_ += 1;
    ThetaBatches_.add(sumAlphaThetaV, sumAlphaV);
    if (windowStart_ < 0)
    {
        windowStart_ = time().value();
    }

    const scalar instant =
        sumAlphaV > compat::vSmall ? sumAlphaThetaV/sumAlphaV : 0;

    Log << type() << ' ' << name() << ": <Theta> = " << ThetaMean()
        << " (instantaneous " << instant << ")" << endl;

    writeSeries
    (
        "Theta.dat",
        "time Theta_instant Theta_mean Theta_stdErr nBatches batchSize"
        " windowStart Theta_drift",
        scalarList
        ({
            instant,
            ThetaMean(),
            ThetaBatches_.standardError(),
            scalar(ThetaBatches_.nBatches()),
            scalar(ThetaBatches_.batchSize()),
            windowStart_,
            ThetaBatches_.drift()
        })
    );
}


void Foam::functionObjects::granularTemperatureAverage::writeState()
{
    setPreciseProperty("nSamples", nSamples_);
    setPreciseProperty("windowStart", windowStart_);
    setPreciseProperty("ThetaBatches", ThetaBatches_.state());
}


// ************************************************************************* //
