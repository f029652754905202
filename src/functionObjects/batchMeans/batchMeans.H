/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Schmeiser (1982), Fishman (1996): batch means; Cochran (1977): the
    ratio estimator's error.
-------------------------------------------------------------------------------
Class
    Foam::batchMeans

Description
    Running ratio estimator R = sum(num)/sum(den) over a series of samples
    with the standard error of R from non-overlapping batch means, for the
    time averages of the statistics function objects, whose consecutive
    samples (time steps) are strongly autocorrelated: the naive
    sd/sqrt(n) underestimates the error of an AR(1) series with lag-one
    correlation phi by sqrt((1 + phi)/(1 - phi)).

    The samples are grouped into consecutive batches of batchSize samples.
    When the number of closed batches reaches maxBatches (even), neighbouring
    batches are merged pairwise and batchSize doubles, so that the batches
    grow with the series (their number stays in [maxBatches/2, maxBatches]
    once there are enough samples) at O(maxBatches) memory, and the batch
    means become independent once a batch is much longer than the
    correlation time (Schmeiser 1982; Fishman 1996).

    The value uses every sample; the standard error uses the K closed
    batches only (the open one is still filling), with the linearised
    (delta-method) error of a ratio estimator (Cochran 1977):

        R_K = sum_k N_k / sum_k D_k
        SE  = sqrt(sum_k (N_k - R_K D_k)^2 / (K (K - 1))) / mean_k(D_k)

    (for den = 1 it is the usual batch-means error sd(batch means)/sqrt(K)).
    It is NaN with fewer than two closed batches (not enough data to say).
    batchCorrelation() is the lag-one autocorrelation of the batch ratios,
    a check that the batches are long enough (well below about 0.3).

    drift() is the stationarity check the error needs: the ratio over the
    second half of the closed batches minus that over the first half, in
    units of its standard error (each half's error as above),
        z = (R_2 - R_1)/sqrt(SE_1^2 + SE_2^2).
    For a stationary series z is about standard normal; a trend over the
    window (a bed still settling, a plug still rising) makes |z| large,
    and then SE understates the uncertainty of the value.  NaN with fewer
    than 8 closed batches; 0 for a constant series.

    Restart: state() and the dictionary constructor round-trip every number,
    so that a series split at any sample gives the same value and error.

    References:
    \verbatim
        Schmeiser, B. (1982). Batch size effects in the analysis of
        simulation output. Operations Research 30(3), 556-568.
        Fishman, G.S. (1996). Monte Carlo: concepts, algorithms and
        applications, section 6.6 (LBATCH). Springer.
        Cochran, W.G. (1977). Sampling techniques, 3rd ed., section 6.4
        (variance of the ratio estimate). Wiley.
    \endverbatim

SourceFiles
    batchMeans.C

\*---------------------------------------------------------------------------*/

#ifndef batchMeans_H
#define batchMeans_H

#include "dictionary.H"
#include "DynamicList.H"
#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class batchMeans Declaration
\*---------------------------------------------------------------------------*/

class batchMeans
{
    // Private Data

        //- Largest number of closed batches (even, >= 4)
        label maxBatches_;

        //- Samples per closed batch
        label batchSize_;

        //- Samples so far
        label nSamples_;

        //- Sums over every sample
        scalar numSum_;
        scalar denSum_;

        //- Sums and sample count of the batch being filled
        scalar openNum_;
        scalar openDen_;
        label openCount_;

        //- Sums of the closed batches
        DynamicList<scalar> batchNum_;
        DynamicList<scalar> batchDen_;


    // Private Member Functions

        //- Merge the closed batches pairwise and double the batch size
        void mergeBatches();

        //- Ratio and its standard error over closed batches [start,
        //  start + n) (n >= 2)
        void ratioAndError
        (
            const label start,
            const label n,
            scalar& ratio,
            scalar& error
        ) const;


public:

    // Constructors

        //- Construct empty, with at most maxBatches closed batches
        explicit batchMeans(const label maxBatches = 32);

        //- Construct from a state written by state()
        explicit batchMeans(const dictionary& state);


    // Member Functions

        //- Add one sample: numerator and denominator of the ratio
        void add(const scalar num, const scalar den = 1);

        //- The ratio over all samples (0 while the denominator is 0)
        scalar value() const;

        //- Standard error of value() from the closed batches; NaN with
        //  fewer than two
        scalar standardError() const;

        //- Lag-one autocorrelation of the closed batches' ratios; NaN with
        //  fewer than three
        scalar batchCorrelation() const;

        //- Difference of the second and first halves' ratios in standard
        //  errors; NaN with fewer than 8 closed batches
        scalar drift() const;

        //- The numerator's sum over every sample
        scalar numSum() const
        {
            return numSum_;
        }

        //- The denominator's sum over every sample
        scalar denSum() const
        {
            return denSum_;
        }

        //- Count the sums of earlier samples that have no batches (a
        //  restart state written before the standard errors existed): they
        //  count in value(), not in the errors
        void addEarlierSums(const scalar num, const scalar den)
        {
            numSum_ += num;
            denSum_ += den;
        }

        //- Number of samples
        label nSamples() const
        {
            return nSamples_;
        }

        //- Number of closed batches
        label nBatches() const
        {
            return batchNum_.size();
        }

        //- Samples per closed batch
        label batchSize() const
        {
            return batchSize_;
        }

        //- The whole state, for the function-object state of a restart
        dictionary state() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
