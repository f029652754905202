/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Schmeiser (1982), Fishman (1996): batch means; Cochran (1977): the
    ratio estimator's error.
\*---------------------------------------------------------------------------*/

#include "batchMeans.H"
#include "SubList.H"
#include "scalarField.H"
#include "SubField.H"
#include "error.H"
#include "IOstream.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::batchMeans::mergeBatches()
{
    const label nMerged = batchNum_.size()/2;

    for (label k = 0; k < nMerged; ++k)
    {
        batchNum_[k] = batchNum_[2*k] + batchNum_[2*k + 1];
        batchDen_[k] = batchDen_[2*k] + batchDen_[2*k + 1];
    }
    batchNum_.resize(nMerged);
    batchDen_.resize(nMerged);
    batchSize_ *= 2;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::batchMeans::batchMeans(const label maxBatches)
:
    maxBatches_(maxBatches),
    batchSize_(1),
    nSamples_(0),
    numSum_(0),
    denSum_(0),
    openNum_(0),
    openDen_(0),
    openCount_(0),
    batchNum_(),
    batchDen_()
{
    if (maxBatches_ < 4 || maxBatches_ % 2)
    {
        FatalErrorInFunction
            << "maxBatches = " << maxBatches_ << ": valid is an even number"
            << " >= 4" << exit(FatalError);
    }
}


Foam::batchMeans::batchMeans(const dictionary& state)
:
    batchMeans(compat::get<label>(state, "maxBatches"))
{
    batchSize_ = compat::get<label>(state, "batchSize");
    nSamples_ = compat::get<label>(state, "nSamples");
    numSum_ = compat::get<scalar>(state, "numSum");
    denSum_ = compat::get<scalar>(state, "denSum");
    openNum_ = compat::get<scalar>(state, "openNum");
    openDen_ = compat::get<scalar>(state, "openDen");
    openCount_ = compat::get<label>(state, "openCount");
    batchNum_ = compat::get<scalarList>(state, "batchNum");
    batchDen_ = compat::get<scalarList>(state, "batchDen");

    if
    (
        batchSize_ < 1 || openCount_ < 0 || openCount_ >= batchSize_
     || batchNum_.size() != batchDen_.size()
     || batchNum_.size() >= maxBatches_
    )
    {
        FatalIOErrorInFunction(state)
            << "Inconsistent batch-means state " << state.name()
            << " (batchSize " << batchSize_ << ", openCount " << openCount_
            << ", " << batchNum_.size() << " and " << batchDen_.size()
            << " batches, maxBatches " << maxBatches_ << ")"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::batchMeans::add(const scalar num, const scalar den)
{
    numSum_ += num;
    denSum_ += den;
    openNum_ += num;
    openDen_ += den;
    ++openCount_;
    ++nSamples_;

    if (openCount_ == batchSize_)
    {
        batchNum_.append(openNum_);
        batchDen_.append(openDen_);
        openNum_ = 0;
        openDen_ = 0;
        openCount_ = 0;

        if (batchNum_.size() == maxBatches_)
        {
            mergeBatches();
        }
    }
}


Foam::scalar Foam::batchMeans::value() const
{
    return mag(denSum_) > compat::vSmall ? numSum_/denSum_ : 0;
}


void Foam::batchMeans::ratioAndError
(
    const label start,
    const label n,
    scalar& ratio,
    scalar& error
) const
{
    const SubList<scalar> num(batchNum_, n, start);
    const SubList<scalar> den(batchDen_, n, start);

    const scalar N = sum(num);
    const scalar D = sum(den);
    if (mag(D) < compat::vSmall)
    {
        ratio = 0;
        error = 0;
        return;
    }

    ratio = N/D;
    scalar s2 = 0;
    forAll(num, k)
    {
        s2 += sqr(num[k] - ratio*den[k]);
    }

    error = sqrt(s2/(n*(n - 1)))/(D/n);
}


Foam::scalar Foam::batchMeans::standardError() const
{
    const label K = batchNum_.size();
    if (K < 2)
    {
        return std::numeric_limits<scalar>::quiet_NaN();
    }

    scalar R = 0;
    scalar SE = 0;
    ratioAndError(0, K, R, SE);
    return SE;
}


Foam::scalar Foam::batchMeans::drift() const
{
    const label K = batchNum_.size();
    if (K < 8)
    {
        return std::numeric_limits<scalar>::quiet_NaN();
    }

    // An odd batch count leaves the middle batch out
    const label half = K/2;
    scalar R1 = 0, SE1 = 0, R2 = 0, SE2 = 0;
    ratioAndError(0, half, R1, SE1);
    ratioAndError(K - half, half, R2, SE2);

    const scalar se = sqrt(sqr(SE1) + sqr(SE2));
    if (se < compat::vSmall)
    {
        // Constant halves: no drift if equal, else an unbounded one
        return
            R2 == R1 ? 0
          : (R2 > R1 ? 1 : -1)*std::numeric_limits<scalar>::infinity();
    }

    return (R2 - R1)/se;
}


Foam::scalar Foam::batchMeans::batchCorrelation() const
{
    const label K = batchNum_.size();
    if (K < 3)
    {
        return std::numeric_limits<scalar>::quiet_NaN();
    }

    scalarField r(K);
    forAll(r, k)
    {
        r[k] =
            mag(batchDen_[k]) > compat::vSmall
          ? batchNum_[k]/batchDen_[k]
          : 0;
    }
    r -= average(r);

    const scalar c0 = sum(sqr(r));
    if (c0 < compat::vSmall)
    {
        return 0;
    }

    return sum(SubField<scalar>(r, K - 1)*SubField<scalar>(r, K - 1, 1))/c0;
}


Foam::dictionary Foam::batchMeans::state() const
{
    // dictionary::add turns a list into tokens through a string at the
    // default precision: 17 digits, so that a restart continues exactly
    const unsigned int oldPrecision = IOstream::defaultPrecision(17);

    dictionary d;
    d.add("maxBatches", maxBatches_);
    d.add("batchSize", batchSize_);
    d.add("nSamples", nSamples_);
    d.add("numSum", numSum_);
    d.add("denSum", denSum_);
    d.add("openNum", openNum_);
    d.add("openDen", openDen_);
    d.add("openCount", openCount_);
    d.add("batchNum", scalarList(batchNum_));
    d.add("batchDen", scalarList(batchDen_));

    IOstream::defaultPrecision(oldPrecision);

    return d;
}


// ************************************************************************* //
