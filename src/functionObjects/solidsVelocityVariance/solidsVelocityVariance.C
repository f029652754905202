/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "solidsVelocityVariance.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(solidsVelocityVariance, 0);
    addToRunTimeSelectionTable
    (
        functionObject,
        solidsVelocityVariance,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::solidsVelocityVariance::writeState()
{
    setPreciseProperty("nSamples", nSamples_);
    writeStateField(weightPtr_());
    writeStateField(UMeanPtr_());
    writeStateField(UVariancePtr_());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::solidsVelocityVariance::solidsVelocityVariance
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    cohesivePhaseFunctionObject(name, runTime, dict)
{
    read(dict);

    weightPtr_.reset(newStateField<scalar>("weight", dimless).ptr());
    UMeanPtr_.reset(newStateField<vector>("UMean", dimVelocity).ptr());
    UVariancePtr_.reset
    (
        newStateField<symmTensor>("UVariance", sqr(dimVelocity)).ptr()
    );

    if (restartAllowed())
    {
        nSamples_ = getProperty<scalar>("nSamples", 0);
    }
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

bool Foam::functionObjects::solidsVelocityVariance::read
(
    const dictionary& dict
)
{
    cohesivePhaseFunctionObject::read(dict);

    UName_ = fieldName(dict, "U");

    checkKnownEntries
    (
        dict,
        wordList
        ({
            "U"
        })
    );

    return true;
}


Foam::Pair<Foam::scalar>
Foam::functionObjects::solidsVelocityVariance::averages() const
{
    const vector up(upDirection());

    // Projector on the solved directions
    const Vector<label>& solD = mesh_.solutionD();
    symmTensor P(Zero);
    P.xx() = solD.x() == 1 ? 1 : 0;
    P.yy() = solD.y() == 1 ? 1 : 0;
    P.zz() = solD.z() == 1 ? 1 : 0;
    const label nD = mesh_.nSolutionD();

    const scalarField WV
    (
        weightPtr_().primitiveField()*compat::field(mesh_.V())
    );
    const symmTensorField& R = UVariancePtr_().primitiveField();

    const scalar sumWV = gSum(WV);

    if (sumWV < compat::vSmall)
    {
        return Pair<scalar>(0, 0);
    }

    const scalar axial = gSum(WV*(up & R & up))/sumWV;
    const scalar inPlane = gSum(WV*(P && R))/sumWV;

    return Pair<scalar>(axial, nD > 1 ? (inPlane - axial)/(nD - 1) : 0);
}


void Foam::functionObjects::solidsVelocityVariance::sample()
{
    const tmp<volScalarField::Internal> talpha
    (
        getField<scalar>(alphaName_, "phase")
    );
    const tmp<volVectorField::Internal> tU(getField<vector>(UName_, "U"));

    scalarField& W = weightPtr_->primitiveFieldRef();
    vectorField& Umean = UMeanPtr_->primitiveFieldRef();
    symmTensorField& R = UVariancePtr_->primitiveFieldRef();

    // West (1979) weighted update
    const scalarField& w = talpha();
    const scalarField Wnew(W + w);
    const scalarField f(w/max(Wnew, compat::vSmall));
    const vectorField delta(compat::field(tU()) - Umean);

    Umean += f*delta;
    R = (1 - f)*R + (f*(1 - f))*sqr(delta);
    W = Wnew;

    nSamples_ += 1;

    const Pair<scalar> avg(averages());

    Log << type() << ' ' << name() << ": axial variance = " << avg.first()
        << ", lateral variance = " << avg.second() << endl;

    writeSeries
    (
        "variance.dat",
        "time axial lateral",
        scalarList({avg.first(), avg.second()})
    );
}




// ************************************************************************* //
