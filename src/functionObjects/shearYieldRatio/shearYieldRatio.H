/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Askarishahi, Salehi & Radl (2022), Ind. Eng. Chem. Res.: the
    distribution of R_tau.
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::shearYieldRatio

Group
    grpCohesiveFunctionObjects

Description
    Cumulative distribution of the shear-to-yield stress ratio

        R_tau = tau_shear / tau_yield

    over the sampled cells and all sampled times, and the running fraction

        F = N(R_tau < 1) / N

    with N the number of sampled (cell, sample) pairs.  The sampled cells
    are set by the entry \c RtauCells: \c bed (default), the cells of the
    bed (eps_s > alphaMin), or \c all, every cell of the mesh (the study
    says "all cells in the simulation region" for F, and leaves out
    eps_s <= 0.05 from its eps_s distribution: which one it means for F
    is unsettled).  F is the regime
    indicator of Askarishahi, Salehi & Radl (2022): F <= 0.8 bubbling,
    F >= 0.8 bubbling-clustering, F ~ 1 bubble-less expansion.  Counts are
    per cell, not volume weighted ("fraction of cells"), as in the study.

    R_tau is the registered field Rtau.<phase> (kept up to date every time
    step by the cohesiveKineticTheory model), or, when both entries
    \c tauShear and \c tauYield are given, R_tau = tauShear/tauYield computed
    from those fields (tauYield <= 0 gives an R_tau in the overflow bin);
    see RtauSource.

    Histogram: nBins logarithmically spaced bins on [RtauMin, RtauMax] plus
    an underflow (R_tau < RtauMin) and an overflow (R_tau >= RtauMax) bin.
    F is counted exactly (not from the bins).

    Output in postProcessing/<name>/<startTime>/:
    - F.dat (every sample): \c # time F_Rtau_lt_1 nSamples
    - RtauCDF.dat (write times, end): \c # Rtau_upper count CDF, first row
      the underflow (upper edge RtauMin), last the overflow (upper edge inf)

    Restart: counts, N(R_tau<1), N (entry nBed, whatever RtauCells), the
    number of samples and RtauCells are kept in the function-object state
    (uniform/functionObjects/functionObjectProperties); a restart with
    another RtauCells is a fatal error (a state without RtauCells was
    written before the entry existed: bed).

Usage
    \verbatim
    shearYieldRatio
    {
        type        shearYieldRatio;
        libs        ("libcohesiveFunctionObjects.so");
        phase       particles;      // default
        Rtau        Rtau.particles; // default Rtau.<phase>
        // tauShear tauShear.particles; tauYield tauYield.particles;
        alphaMin    0.05;           // bed cells: eps_s > alphaMin, [0, 1)
        RtauCells   bed;            // bed or all: the cells F samples
        RtauMin     1e-4;           // > 0
        RtauMax     1e4;            // > RtauMin
        nBins       80;             // [1, 100000]
        timeStart   0;
    }
    \endverbatim

SourceFiles
    shearYieldRatio.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_shearYieldRatio_H
#define functionObjects_shearYieldRatio_H

#include "cohesivePhaseFunctionObject.H"
#include "RtauSource.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class shearYieldRatio Declaration
\*---------------------------------------------------------------------------*/

class shearYieldRatio
:
    public cohesivePhaseFunctionObject
{
    // Private Data

        //- Where R_tau comes from
        RtauSource Rtau_;

        //- The cells F samples
        RtauSource::cellSet RtauCells_;

        //- Bed threshold
        scalar alphaMin_;

        //- Histogram range and resolution
        scalar RtauMin_;
        scalar RtauMax_;
        label nBins_;

        //- Counts: [0] underflow, [1..nBins] bins, [nBins+1] overflow
        scalarList counts_;

        //- Number of (cell, sample) pairs with R_tau < 1
        scalar nBelowOne_;

        //- Number of sampled (cell, sample) pairs
        scalar nSampled_;


    // Private Member Functions

        //- Upper edges of the bins (last is inf)
        scalarList upperEdges() const;



public:

    //- Runtime type information
    TypeName("shearYieldRatio");


    // Constructors

        //- Construct from Time and dictionary
        shearYieldRatio
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~shearYieldRatio() = default;


    // Member Functions

        //- F(R_tau < 1) so far
        scalar F() const
        {
            return nSampled_ > 0 ? nBelowOne_/nSampled_ : 0;
        }

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Take one sample (execute() calls it inside the window)
        virtual void sample();

        //- Store the restart state and rewrite the snapshots (execute()
        //  calls it at every write time of the case)
        virtual void writeState();



        //- Write the distribution at the end
        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
