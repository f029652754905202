/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Askarishahi, Salehi & Radl (2022), Ind. Eng. Chem. Res.: the regime
    criteria; Chan, Golub & LeVeque (1979): the pooled variance update.
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::fluidizationRegime

Group
    grpCohesiveFunctionObjects

Description
    Classifies the run so far into the fluidization regimes of Askarishahi,
    Salehi & Radl (2022): bubbling, bubblingClustering, bubblelessExpansion
    or stationary, or recognises a bed that lifts off as one body
    (liftedPlug, not a fluidization regime), and writes the evidence at
    every sample to regime.dat

        # time regime F_Rtau_lt_1 alphaSpread alphaBed alphaEmulsion
          meanSolidsSpeed tensileCellFraction

    and to the log (Info when the regime changes), followed by the standard
    errors of the time averages and their sampling window

          F_stdErr alphaBed_stdErr alphaEmulsion_stdErr
          meanSolidsSpeed_stdErr tensileCellFraction_stdErr
          nBatches batchSize windowStart

    (batch means over the samples so far, see batchMeans; NaN until two
    batches are closed), and the stationarity check of each average

          F_drift alphaBed_drift alphaEmulsion_drift
          meanSolidsSpeed_drift tensileCellFraction_drift

    (the second half of the window minus the first in standard errors,
    batchMeans::drift; NaN until 8 batches): |drift| > 3 means the state
    still changes over the window and the errors understate the
    uncertainty.  alphaSpread, a pooled spread, has none.  Then

          bandFraction liftVelocity liftVelocity_stdErr liftVelocity_drift
          channelFraction channelFraction_stdErr channelFraction_drift
          massCentreHeight massCentreHeight_stdErr massCentreHeight_drift

    (each group added after the columns above, so that their positions
    stay).

    The statistics are recomputed here (not taken from the other objects,
    which may be absent or configured differently); a few field passes per
    sample.  The bed and emulsion sums are those of bedStatistics (one
    bedSampler defines both).  Over the bed cells (eps_s > alphaMin) and
    all samples:

    - F: fraction of (cell, sample) pairs with R_tau < 1 (cell counts;
      R_tau as in shearYieldRatio: Rtau.<phase>, or tauShear/tauYield,
      see RtauSource) over the bed cells, or over every cell of the mesh
      with \c RtauCells all (as in shearYieldRatio);
    - alphaSpread: the cell-volume-weighted standard deviation of eps_s
      (pooled over samples with the update of Chan, Golub & LeVeque 1979;
      no sum of squares minus square of sums);
    - alphaBed, alphaEmulsion: volume-weighted mean eps_s of the bed and of
      the emulsion (eps_s >= emulsionAlpha);
    - meanSolidsSpeed: sum(|J| V)/sum(eps_s V) over the bed, with J =
      eps_s u_s the solids' volume flux density (solidsMotion: from the
      face flux alphaPhi.<phase> by default, or eps_s U.<phase>);
    - tensileCellFraction: fraction of (cell, sample) pairs with
      pTensile + pCompressive < 0 (0 when those fields do not exist);
    - bandFraction: the largest fraction of the bed's volume, pooled over
      the samples, whose eps_s lies in one band of width bandWidth (bins of
      0.01 from 0; the study's bubble-less bed has about 80 % of its cells
      at eps_s 0.40 to 0.42);
    - liftVelocity: the upward velocity of the solids' centre of mass,
      sum((J . e_up) V)/sum(eps_s V) over every cell (e_up against
      gravity, or entry upDirection); with J from the face flux it is the
      centre of mass's velocity whatever the packing (a test checks it
      against the written eps_s of a run).  Its time average is the rise of the
      centre of mass over the window divided by its length: about 0 in any
      bed that stays on the distributor, the plug's speed in a bed that
      lifts off as one body (a cohesive bed on frictionless walls at
      u > u_mf, docs/model-identification.md);
    - channelFraction: the fraction of the samples in which a gas channel
      runs from the distributor to the freeboard: one connected region
      (face neighbours, across processors: connectedCells) of lean cells
      (eps_s < channelAlpha) holds a cell next to a distributorPatches
      patch and a cell next to an outletPatches patch.  A bed held still on
      the distributor at u > u_mf passes the gas through such a channel:
      without one the excess pressure drop lifts it (liftedPlug) or
      fluidizes it;
    - massCentreHeight: the height of the solids' centre of mass above the
      distributor (the area-weighted mean height of the distributorPatches)
      over the solids height h_s = sum(eps_s V)/A, the height the same
      solids would fill at eps_s = 1 on the distributor's area A, averaged
      over the samples.  A bed standing on the distributor at uniform eps_s
      has 1/(2 eps_s): 0.79 packed at 0.63, 1.6 only once it has doubled
      its packed height.  A plug pushed against the outlet has stopped
      rising (liftVelocity about 0) but stays up there: this is what tells
      it.

    Decision rule, applied in this order to the running values:

    0. liftedPlug           if liftVelocity >= liftVelocityMax
                            or massCentreHeight >= massCentreHeightMax;
    1. stationary           if (tensileCellFraction >= tensileFractionStationary
                                or F >= FBubbleless)
                            and meanSolidsSpeed <= speedMax
                            and (channelFraction >= channelFractionMin
                                 or alphaBed >= alphaFixedBed);
    2. bubblelessExpansion  if F >= FBubbleless
                            and bandFraction >= bandFractionMin
                            and alphaSpread <= alphaSpreadMax
                            and |alphaBed - alphaEmulsion| <= alphaDifferenceMax
                            and meanSolidsSpeed <= speedMax
                            and alphaBed < alphaFixedBed;
    3. bubblingClustering   if F >= FBubbling;
    4. bubbling             otherwise (F < FBubbling).

    The thresholds that are the project's, not the study's (issue 13, the
    runs behind them in docs/model-identification.md): bandFractionMin 0.6
    in a band of 0.03 (the still expanded (3840, 0.01) bed: 0.83; bubbling
    beds of the 8 d_p screening: 0.12 to 0.30); alphaSpreadMax 1, i.e. off
    (the pooled spread counts the bed surface: 0.034 in that still bed);
    liftVelocityMax 0.005 m/s (the lifting plugs: 0.020 to 0.029 m/s over
    1 to 3 s; the beds that stayed: -0.007 to +0.005 m/s, the upper end a
    partly lifted (960, 0.05) bed, just under the threshold);
    massCentreHeightMax 1.6 (the saved fields of 55 runs at 8 and 4 d_p,
    means over each run's window: bubbling and clustering beds 0.81 to
    1.35, at most 1.44 at any saved time; a partly lifted (960, 0.01) bed
    1.46; packed and dense beds 0.79 to 1.01; plugs 1.81 to 2.83.  The
    plugs of N_Bo 3840 rise until 2 to 3 s, then stay at the outlet with
    liftVelocity about 0).

    The study's stationary bed is not fluidized: the gas bypasses it
    through channels, or it sits on the distributor as one body.  A still
    tensile bed is therefore stationary when it is channelled
    (channelFractionMin 0.25: the 10 bubbling and clustering beds and the
    5 plugs of the 8 d_p screening had a channel in 0 of 21 samples each,
    the channelled (3840, 0.3) bed in 0.48 +- 0.11 of them) or when it
    has not expanded (alphaBed >= alphaFixedBed, 0.5 = the kinetic
    theory's alphaMinFriction, above which the solids keep enduring
    contacts: the packed (3840, 0.3) bed of the source reading, 0.569,
    against 0.37 to 0.38 for the still expanded (3840, 0.01) beds); a
    bubble-less bed is expanded.  Cohesion holds such a bed when it is
    tension-dominated (p_s < 0) or yield-dominated in practically every
    cell (F >= FBubbleless, the study's "one large agglomerate"): above
    eps_c the capped tensile pressure leaves the force-chain pressure
    positive, and the packed (960, 10) and (3840, 10) beds, at rest by
    the flux (0.0007 and 0.0003 m/s), had 3 % tensile cells and F = 1.

    Every comparison is inclusive: a value exactly at a threshold meets
    the criterion that threshold bounds (F = FBubbling is
    bubblingClustering, speed = speedMax is at rest).  The study gives
    both "F <= 0.8" (bubbling) and "F >= 0.8" (bubbling-clustering); the
    inclusive lower bound makes FBubbling read like FBubbleless and
    tensileFractionStationary.  This rule is the project's one regime
    classifier: cohesivefoam reads regime.dat and, for a case without
    it, applies the same rule (python/cohesivefoam/regimes.py, the same
    entry names); docs/reference-case.md gives the study's criteria.

    Restart: the running sums, each once, in the function-object state:
    the eight batch-means states (FBatches, alphaBedBatches, ...,
    liftBatches, channelBatches, heightBatches; their sums are those of
    the averages),
    the pooled mean and M2 of eps_s, the eps_s histogram of the bed volume
    (alphaHistogram), the window start and RtauCells (a restart with
    another RtauCells is a fatal error).  A state without alphaHistogram,
    liftBatches, channelBatches or heightBatches (written before they
    existed) restarts them afresh, with a warning.  A state written before
    the standard errors existed (the list sums alone) still restarts: its
    sums continue the averages, the errors start afresh (with a warning).

Usage
    \verbatim
    fluidizationRegime
    {
        type                        fluidizationRegime;
        libs                        ("libcohesiveFunctionObjects.so");
        phase                       particles;
        alphaMin                    0.05;   // [0, 1)
        emulsionAlpha               0.3;    // (0, 1]
        FBubbling                   0.8;    // [0, 1]
        FBubbleless                 0.98;   // [FBubbling, 1]
        bandWidth                   0.03;   // [0.01, 1], whole 0.01 bins
        bandFractionMin             0.6;    // [0, 1]
        alphaSpreadMax              1;      // [0, 1] (1: off)
        alphaDifferenceMax          0.01;   // [0, 1]
        speedMax                    0.01;   // m/s, >= 0
        tensileFractionStationary   0.5;    // [0, 1]
        liftVelocityMax             0.005;  // m/s, > 0 and finite
        channelAlpha                0.2;    // (0, emulsionAlpha]
        channelFractionMin          0.25;   // [0, 1]
        alphaFixedBed               0.5;    // (0, 1]
        massCentreHeightMax         1.6;    // > 0 and finite
        distributorPatches          (inlet); // patch names or regexps
        outletPatches               (outlet);
        // upDirection              (0 1 0); // default: -g
        RtauCells                   bed;    // bed or all: the cells F
                                            // samples
        solidsMotion                flux;   // flux or velocity: J from
                                            // alphaPhi.<phase> or eps_s U
        // Rtau, or tauShear + tauYield; U, pTensile, pCompressive
    }
    \endverbatim

    Reference:
    \verbatim
        Chan, T.F., Golub, G.H., LeVeque, R.J. (1979). Updating formulae and
        a pairwise algorithm for computing sample variances. Stanford
        report STAN-CS-79-773.
    \endverbatim

SourceFiles
    fluidizationRegime.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_fluidizationRegime_H
#define functionObjects_fluidizationRegime_H

#include "cohesivePhaseFunctionObject.H"
#include "batchMeans.H"
#include "bedSampler.H"
#include "solidsMotion.H"
#include "RtauSource.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                     Class fluidizationRegime Declaration
\*---------------------------------------------------------------------------*/

class fluidizationRegime
:
    public cohesivePhaseFunctionObject
{
public:

    //- The regimes
    enum class regime
    {
        bubbling,
        bubblingClustering,
        bubblelessExpansion,
        stationary,
        liftedPlug
    };

    //- Names of the regimes
    static const compat::Enum<regime> regimeNames;

    //- The running values the regime is decided by
    struct evidence
    {
        //- F(R_tau < 1)
        scalar F;

        //- Volume-weighted standard deviation of eps_s over the bed
        scalar alphaSpread;

        //- Mean eps_s of the bed and of the emulsion
        scalar alphaBed;
        scalar alphaEmulsion;

        //- sum(eps_s |u_s| V)/sum(eps_s V) over the bed
        scalar meanSolidsSpeed;

        //- Fraction of bed (cell, sample) pairs with p_s < 0
        scalar tensileCellFraction;

        //- Largest fraction of the bed volume in one eps_s band
        scalar bandFraction;

        //- Upward velocity of the solids' centre of mass [m/s]
        scalar liftVelocity;

        //- Fraction of the samples with a gas channel through the bed
        scalar channelFraction;

        //- Centre-of-mass height over the solids height (NaN: no sample)
        scalar massCentreHeight;
    };

    //- Width of the bins of the eps_s histogram
    static const scalar binWidth;


private:

    // Private Data

        //- How J = eps_s u_s is measured (entry solidsMotion)
        solidsMotion motion_;

        //- Field names
        word pTensileName_;
        word pCompressiveName_;

        //- Where R_tau comes from
        RtauSource Rtau_;

        //- The cells F samples
        RtauSource::cellSet RtauCells_;

        //- The bed and the emulsion (thresholds alphaMin, emulsionAlpha)
        bedSampler bed_;

        //- Thresholds of the rule
        scalar FBubbling_;
        scalar FBubbleless_;
        scalar alphaSpreadMax_;
        scalar alphaDifferenceMax_;
        scalar speedMax_;
        scalar tensileFractionStationary_;
        scalar bandWidth_;
        scalar bandFractionMin_;
        scalar liftVelocityMax_;
        scalar channelAlpha_;
        scalar channelFractionMin_;
        scalar alphaFixedBed_;
        scalar massCentreHeightMax_;

        //- The patches the gas enters and leaves by
        labelHashSet distributorPatches_;
        labelHashSet outletPatches_;

        //- Unit vector against gravity
        vector up_;

        //- The distributor's area-weighted mean height along up_, and its
        //  area
        scalar distributorHeight_;
        scalar distributorArea_;

        //- Bed volume per eps_s bin of binWidth, summed over the samples
        scalarList alphaHistogram_;

        //- Pooled volume-weighted mean and M2 of eps_s over the bed (the
        //  weight, the bed volume, is alphaBedBatches_.denSum())
        scalar alphaMean_;
        scalar alphaM2_;

        //- The time averages with their standard errors (batch means),
        //  the one copy of the running sums:
        //  F: N(R_tau < 1)/N sampled;
        //  alphaBed: bedAlphaV/bedV (the value reported is alphaMean_,
        //  pooled, the same up to round-off);
        //  alphaEmulsion: emulsionAlphaV/emulsionV;
        //  meanSolidsSpeed: bedAlphaSpeedV/bedAlphaV;
        //  tensileCellFraction: N(p_s < 0)/N bed
        batchMeans FBatches_;
        batchMeans alphaBedBatches_;
        batchMeans alphaEmulsionBatches_;
        batchMeans speedBatches_;
        batchMeans tensileBatches_;

        //- liftVelocity: sum(eps_s (u_s . e_up) V)/sum(eps_s V), all cells
        batchMeans liftBatches_;

        //- channelFraction: 1 per sample with a channel, over 1 per sample
        batchMeans channelBatches_;

        //- massCentreHeight: its value per sample, over 1 per sample
        batchMeans heightBatches_;

        //- Time of the first sample of the window (restart state)
        scalar windowStart_;

        //- Last regime (for reporting changes)
        label lastRegime_;


    // Private Member Functions

        //- The evidence of the samples so far
        evidence currentEvidence() const;

        //- The largest fraction of the histogram in bandWidth_
        scalar bandFraction() const;

        //- The regime from the evidence
        regime classify(const evidence& e) const;

        //- The patches an entry of patch names or regular expressions
        //  selects (fatal error when it selects none)
        labelHashSet readPatches
        (
            const dictionary& dict,
            const word& key,
            const word& defaultName
        ) const;

        //- Is there a gas channel from the distributor to the outlet?
        bool channelled(const scalarField& alpha) const;

        //- Restore the state of a state written before the standard errors
        //  existed (entry sums alone)
        void readSumsState();


public:

    //- Runtime type information
    TypeName("fluidizationRegime");


    // Constructors

        //- Construct from Time and dictionary
        fluidizationRegime
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~fluidizationRegime() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Take one sample (execute() calls it inside the window)
        virtual void sample();

        //- Store the restart state and rewrite the snapshots (execute()
        //  calls it at every write time of the case)
        virtual void writeState();


};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
