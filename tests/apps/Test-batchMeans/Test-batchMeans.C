/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Application
    Test-batchMeans

Description
    Self-checking test of Foam::batchMeans (src/functionObjects/batchMeans)
    on AR(1) series x_t = mu + phi (x_{t-1} - mu) + e_t, e_t ~ N(0, s^2),
    whose mean has the known large-n variance
        Var(mean) = s^2/((1 - phi)^2 n)
    (the long-run variance s^2/(1 - phi)^2 over n).  Prints one line per
    check, "PASS ..." or "FAIL ...", and exits 1 on any failure:

    1. over many replicas, the mean squared batch-means standard error is
       the known variance of the mean (within the sampling error of both);
    2. the spread of the replicas' means agrees with the same variance
       (the generator is right);
    3. the naive iid error sd/sqrt(n) is too small by about
       sqrt((1 + phi)/(1 - phi)): the test can tell the two apart;
    4. a ratio series (num = x d, den = d with random d > 0) gives the
       weighted mean, and its standard error the delta-method one;
    5. restart: a series split at an arbitrary sample, with the state
       written to a dictionary, streamed and read back, gives bit-identical
       value, error and batch layout;
    6. the batch count stays in [maxBatches/2, maxBatches) and the batch
       size is a power of two.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "batchMeans.H"
#include "Random.H"
#include "scalarField.H"
#include "IStringStream.H"
#include "OStringStream.H"

using namespace Foam;

static label nFailed = 0;

static void check(const bool ok, const string& what)
{
    Info<< (ok ? "PASS " : "FAIL ") << what.c_str() << endl;
    if (!ok)
    {
        ++nFailed;
    }
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    const scalar phi = 0.9;
    const scalar s = 1;
    const scalar mu = 2;
    const label n = 1 << 14;
    const label nReplicas = 400;
    const scalar varMean = sqr(s/(1 - phi))/n;

    Random rnd(12345);

    scalar sumSe2 = 0;
    scalar sumNaive2 = 0;
    scalar sumZ2 = 0;
    label nZ = 0;
    scalar sumMean = 0;
    scalar sumMean2 = 0;
    bool layoutOk = true;

    for (label r = 0; r < nReplicas; ++r)
    {
        batchMeans bm(32);
        scalar x = mu + s/Foam::sqrt(1 - sqr(phi))*rnd.GaussNormal<scalar>();
        scalar sx = 0;
        scalar sxx = 0;

        for (label t = 0; t < n; ++t)
        {
            x = mu + phi*(x - mu) + s*rnd.GaussNormal<scalar>();
            bm.add(x);
            sx += x;
            sxx += sqr(x);
        }

        const scalar m = sx/n;
        sumMean += m;
        sumMean2 += sqr(m);
        sumSe2 += sqr(bm.standardError());
        if (std::isfinite(bm.drift()))
        {
            sumZ2 += sqr(bm.drift());
            ++nZ;
        }
        sumNaive2 += (sxx/n - sqr(m))/(n - 1);

        const label K = bm.nBatches();
        const label b = bm.batchSize();
        layoutOk =
            layoutOk && K >= 16 && K < 32 && (b & (b - 1)) == 0
         && bm.nSamples() == n && mag(bm.value() - m) < 1e-12*mag(m);
    }

    const scalar meanSe2 = sumSe2/nReplicas;
    const scalar spread2 =
        (sumMean2 - sqr(sumMean)/nReplicas)/(nReplicas - 1);
    const scalar naive2 = sumNaive2/nReplicas;

    Info<< "AR(1) phi " << phi << ", n " << n << ", " << nReplicas
        << " replicas: known Var(mean) " << varMean
        << ", mean SE^2 " << meanSe2 << ", spread of means^2 " << spread2
        << ", naive SE^2 " << naive2 << endl;

    // 1. SE^2 of ~16-32 batches: each has ~2/K relative variance, the
    // average of 400 is within a few per cent; the finite batch length
    // biases it low by ~2 phi/((1 - phi) b) ~ 2 % at b = 512..1024
    check
    (
        mag(meanSe2/varMean - 1) < 0.1,
        "mean squared batch-means SE within 10 % of the known variance"
    );

    // 2. 400 replicas: the variance estimate is within ~3 sigma = 21 %
    check
    (
        mag(spread2/varMean - 1) < 0.25,
        "spread of replica means within 25 % of the known variance"
    );

    // 3. sqrt((1 + phi)/(1 - phi)) = 4.36: naive SE^2 is 19 times too small
    check
    (
        mag(varMean/naive2/((1 + phi)/(1 - phi)) - 1) < 0.1,
        "naive iid SE^2 too small by (1 + phi)/(1 - phi), as it must be"
    );

    check(layoutOk, "batch count in [16, 32), power-of-two batch size");

    // 3b. Stationary: drift z about standard normal.  Halves of 8-15
    // batches: the t-like z has variance ~ (k - 1)/(k - 3) ~ 1.2-1.4
    const scalar meanZ2 = nZ ? sumZ2/nZ : GREAT;
    Info<< "AR(1) drift: mean z^2 " << meanZ2 << " over " << nZ
        << " replicas" << endl;
    check
    (
        nZ == nReplicas && meanZ2 > 0.8 && meanZ2 < 1.8,
        "stationary series: drift z^2 about 1 (t-distributed halves)"
    );

    // 3c. The same AR(1) with a linear trend of 24 Var(mean)^(1/2) over
    // the window (what a settling bed does): the half means differ by 12
    // of those, each half's SE is ~sqrt(2) of it, so z ~ 6
    {
        label nLarge = 0;
        const label nTrend = 100;
        for (label r = 0; r < nTrend; ++r)
        {
            batchMeans bm(32);
            scalar x = mu;
            for (label t = 0; t < n; ++t)
            {
                x = mu + phi*(x - mu) + s*rnd.GaussNormal<scalar>();
                bm.add(x + 24*Foam::sqrt(varMean)*t/n);
            }
            nLarge += mag(bm.drift()) > 3;
        }
        Info<< "trend 24 SE per window: |z| > 3 in " << nLarge << " of "
            << nTrend << endl;
        check(nLarge > 0.8*nTrend, "a trend over the window: |drift| > 3");
    }

    // 3d. Few batches: NaN; a constant series: 0
    {
        batchMeans few(32);
        for (label t = 0; t < 7; ++t)
        {
            few.add(t);
        }
        batchMeans flat(32);
        for (label t = 0; t < 1000; ++t)
        {
            flat.add(0.5);
        }
        check
        (
            !std::isfinite(few.drift()) && flat.drift() == 0,
            "drift NaN below 8 batches, 0 for a constant series"
        );
    }

    // 4. Ratio estimator: x weighted by d; iid pairs, so the delta-method
    // SE is known: Var(R) = E[d^2 (x - R)^2]/(n E[d]^2)
    {
        batchMeans bm(32);
        scalar sxd = 0;
        scalar sd = 0;
        DynamicList<scalar> xs, ds;
        for (label t = 0; t < n; ++t)
        {
            const scalar d = 0.5 + rnd.sample01<scalar>();
            const scalar x = mu + s*rnd.GaussNormal<scalar>();
            bm.add(x*d, d);
            sxd += x*d;
            sd += d;
            xs.append(x);
            ds.append(d);
        }
        const scalar R = sxd/sd;
        scalar v = 0;
        forAll(xs, t)
        {
            v += sqr(ds[t]*(xs[t] - R));
        }
        const scalar seDelta = Foam::sqrt(v/n/n)/(sd/n);

        check
        (
            mag(bm.value() - R) < 1e-12*R,
            "ratio estimator value is sum(num)/sum(den)"
        );
        // K in [16, 32): the SE itself has ~15-25 % sampling error
        check
        (
            mag(bm.standardError()/seDelta - 1) < 0.5,
            "ratio estimator SE agrees with the delta-method SE"
        );
    }

    // 5. Restart: split at samples 1, 37, 1000 and 4097 of a 5000 series
    {
        bool same = true;
        const label nr = 5000;
        List<scalar> xs(nr);
        forAll(xs, t)
        {
            xs[t] = rnd.GaussNormal<scalar>();
        }

        batchMeans whole(8);
        for (const scalar x : xs)
        {
            whole.add(x, 1 + sqr(x));
        }

        for (const label split : labelList({1, 37, 1000, 4097}))
        {
            batchMeans first(8);
            for (label t = 0; t < split; ++t)
            {
                first.add(xs[t], 1 + sqr(xs[t]));
            }

            // Through a stream, as the state file is written and read
            OStringStream os;
            os.precision(17);
            os << first.state();
            IStringStream is(os.str());
            batchMeans second{dictionary(is)};

            for (label t = split; t < nr; ++t)
            {
                second.add(xs[t], 1 + sqr(xs[t]));
            }

            if (second.value() != whole.value())
            {
                Info<< "split " << split << ": value differs by "
                    << second.value() - whole.value() << endl;
            }
            if (second.standardError() != whole.standardError())
            {
                Info<< "split " << split << ": SE differs by "
                    << second.standardError() - whole.standardError()
                    << endl;
            }

            same =
                same
             && second.value() == whole.value()
             && second.standardError() == whole.standardError()
             && second.nBatches() == whole.nBatches()
             && second.batchSize() == whole.batchSize();
        }
        check(same, "restart at any sample: bit-identical value and SE");
    }

    Info<< (nFailed ? "FAILED " : "ALL PASSED ") << nFailed << endl;

    return nFailed ? 1 : 0;
}


// ************************************************************************* //
