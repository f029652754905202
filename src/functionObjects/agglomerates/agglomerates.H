/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::agglomerates

Group
    grpCohesiveFunctionObjects

Description
    Agglomerates as objects: at every sample, the connected regions of cells
    that are dense (eps_s >= alphaMin) and tension-dominated (criterion
    \c tensile: p_s = pTensile + pCompressive < 0, the solids pressure of
    the cohesion model as fluidizationRegime counts it; criterion \c Rtau:
    R_tau < 1, R_tau as shearYieldRatio takes it), two cells being connected
    when they share a face, also across processor (and cyclic) boundaries.

    Parallel = serial.  The regions are found by connectedCells (a
    union-find over the internal faces of each processor, then min-label
    propagation of the global cell numbers over the coupled faces until no
    label changes anywhere); the per-region sums are gathered to the
    master.  A region is then numbered by its lowest cell, not by a cell
    number (the decomposed cell order differs from the serial one): the
    regions of a sample are sorted by the centre (h, x, y, z) of their
    lowest cell, h
    the height along -g, each coordinate rounded to 1e-6 of the mesh's
    bounding-box diagonal, compared in that order.  That order is the
    sample's region index (column index of regions.dat); the identities
    (column id) come from the tracking below, so that they too do not depend
    on the decomposition.

    Per region: volume V, solids volume V_s = sum(eps_s V), the equivalent
    diameter, mean eps_s = V_s/V, centroid (volume weighted) and its
    location, the first of
    - \c wall: a cell of the region has a face on a wall patch;
    - \c surface (bed surface or splash zone): its highest cell centre is at
      or above the bed surface h_s, the height below which the fraction
      surfaceQuantile of the solids volume lies (solids-volume histogram of
      1000 height bins, linear within a bin);
    - \c bubbleCap: the region lies on top of dilute cells: a cell of the
      region has a face neighbour with eps_s < bubbleAlpha below it (the
      neighbour's centre lower along the up direction, within 60 degrees of
      straight down); an agglomerate inside a bubble counts here too;
    - \c emulsion: otherwise.

    Equivalent diameter: on a 2D mesh (one cell thick, an empty direction)
    the diameter of the circle of the region's area in the plane,
    d = sqrt(4 V/(pi t)), t the mesh's thickness; on a 3D mesh (the
    pseudo-2D bed included) the diameter of the sphere of its volume,
    d = (6 V/pi)^(1/3).  Given in mm and in particle diameters d_p (entry
    dp, default the d of the phase's constant diameter model in
    constant/phaseProperties).

    Tracking, between consecutive samples, by the volume of the cells that
    a current region shares with each region (identity) of the previous
    sample (the per-cell identities of the previous sample are the state
    field <name>:trackID):
    - a current region's parent is the previous identity it overlaps most
      (ties: the smaller identity);
    - an identity claimed as parent by several current regions (a split)
      goes to the claimant that overlaps it most (ties: the lower region
      index); the other claimants are born with new identities, origin
      \c split, parent that identity;
    - a current region without overlap is born with a new identity, origin
      \c new; new identities are given in region-index order;
    - a previous identity inherited by no region ends: cause \c merged when
      it overlaps a current region (which inherited another identity: a
      merge), else \c vanished.  Its lifetime is the time of the sample at
      which it is found ended minus the time of its first sample (so a
      region seen in one sample lives one sampling interval; a resolution
      of one sampling interval).

    Files in postProcessing/<name>/<startTime>/ (master):
    - agglomerates.dat, per sample:
      \c # time count solidsFraction volumeFraction meanD_dp maxD_dp nWall
      \c nSurface nBubbleCap nEmulsion nBorn nEnded meanLifetime nEndedTotal
      \c surfaceHeight
      (solidsFraction: solids volume in agglomerates / all solids volume;
      volumeFraction: their volume / mesh volume; meanLifetime: mean of the
      lifetimes ended so far, 0 before any; diameters in d_p);
    - regions.dat (unless writeRegions false: long runs sampled every step
      make it large), one line per region and sample:
      \c # time index id volume solidsVolume d_mm d_dp alphaMean cx cy cz
      \c location origin parent
    - sizeDistribution.dat, per sample: the number CDF of d/d_p at the
      upper bin edges given in the header (nSizeBins logarithmic bins from
      sizeMin to sizeMax, the last column everything);
    - lifetimes.dat, one line per ended identity:
      \c # time id born lastSeen lifetime nSamples maxD_dp cause
    - sizeCDF.dat (rewritten at write times): the size histogram pooled over
      all samples, \c # dByDp_upper count CDF (last bin: the overflow).

    Restart: the per-cell identities of the last sample (<name>:trackID)
    with the time directories, the live identities, the next identity, the
    pooled histogram and the lifetime sums in the function-object state, so
    that 0 -> T and 0 -> T/2 -> T give the same identities and lifetimes.
    With \c writeField true the identities are also written as the field
    \c agglomerateID (0: no agglomerate) at write times (postProcess: at
    every selected time), for ParaView.

Usage
    \verbatim
    agglomerates
    {
        type            agglomerates;
        libs            ("libcohesiveFunctionObjects.so");
        phase           particles;
        criterion       tensile;    // tensile (p_s < 0) or Rtau (R_tau < 1)
        alphaMin        0.3;        // dense: eps_s >= alphaMin, (0, 1]
        bubbleAlpha     0.2;        // bubble: eps_s < bubbleAlpha,
                                    // [0, alphaMin]
        surfaceQuantile 0.95;       // (0, 1]
        nSizeBins       40;         // [1, 10000]
        sizeMin         1;          // d/d_p of the first edge, > 0
        sizeMax         1000;       // d/d_p of the last edge, > sizeMin
        writeField      false;      // write agglomerateID
        writeRegions    true;       // write regions.dat
        // dp 148e-6;  pTensile, pCompressive, Rtau (or tauShear, tauYield)
    }
    \endverbatim

SourceFiles
    agglomerates.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_agglomerates_H
#define functionObjects_agglomerates_H

#include "cohesivePhaseFunctionObject.H"
#include "RtauSource.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class agglomerates Declaration
\*---------------------------------------------------------------------------*/

class agglomerates
:
    public cohesivePhaseFunctionObject
{
public:

    //- Which cells are tension-dominated
    enum class criterion
    {
        tensile,
        Rtau
    };

    //- Names of the criteria
    static const compat::Enum<criterion> criterionNames;

    //- Where a region is, in the order of precedence
    enum class location
    {
        wall,
        surface,
        bubbleCap,
        emulsion
    };

    //- Names of the locations
    static const compat::Enum<location> locationNames;


private:

    // Private Data

        //- The criterion and its field names
        criterion criterion_;

        //- Where R_tau comes from (criterion Rtau)
        RtauSource Rtau_;
        word pTensileName_;
        word pCompressiveName_;

        //- Thresholds
        scalar alphaMin_;
        scalar bubbleAlpha_;
        scalar surfaceQuantile_;

        //- Particle diameter [m]
        scalar dp_;

        //- Size bins (in d_p)
        label nSizeBins_;
        scalar sizeMin_;
        scalar sizeMax_;

        //- Write the field agglomerateID at write times
        bool writeField_;

        //- Write regions.dat (one line per region and sample)
        bool writeRegions_;

        //- Identities of the last sample per cell (0: none)
        autoPtr<volScalarField> trackIDPtr_;

        //- Next new identity
        label nextId_;

        //- Live identities and their first sample time, last sample time,
        //  number of samples and largest diameter (d_p)
        labelList liveIds_;
        scalarList liveBorn_;
        scalarList liveLastSeen_;
        scalarList liveSamples_;
        scalarList liveMaxD_;

        //- Size histogram pooled over the samples (last bin: overflow)
        scalarList sizeCounts_;

        //- Ended identities and the sum of their lifetimes
        scalar nEnded_;
        scalar sumLifetime_;

        //- Output files (master)
        autoPtr<OFstream> regionsPtr_;
        autoPtr<OFstream> sizePtr_;
        autoPtr<OFstream> lifetimesPtr_;


    // Private Member Functions

        //- The particle diameter: entry dp or constant/phaseProperties
        scalar readDp(const dictionary& dict) const;

        //- The upper edges of the size bins (d/d_p; the last one infinite)
        scalarList sizeEdges() const;

        //- The cells that may belong to an agglomerate
        boolList candidates(const scalarField& alpha) const;

        //- Cells of \p mask with a wall face, and with a face neighbour
        //  below them that is a bubble cell (eps_s < bubbleAlpha)
        void locationFlags
        (
            const boolList& mask,
            const scalarField& alpha,
            const vector& up,
            boolList& wallCell,
            boolList& capCell
        ) const;

        //- Equivalent diameter [m] of a region of volume V
        scalar equivalentDiameter(const scalar V) const;

        //- Write the identities as the field agglomerateID
        void writeIdField() const;

        //- The bed surface height (solids-volume quantile)
        scalar surfaceHeight
        (
            const scalarField& alpha,
            const vector& up
        ) const;


public:

    //- Runtime type information
    TypeName("agglomerates");


    // Constructors

        //- Construct from Time and dictionary
        agglomerates
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~agglomerates() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Take one sample (execute() calls it inside the window)
        virtual void sample();

        //- Store the restart state and rewrite the snapshots
        virtual void writeState();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
