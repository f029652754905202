/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Askarishahi, Salehi & Radl (2022), Ind. Eng. Chem. Res.: R_tau =
    tau_shear/tau_y.
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::RtauSource

Description
    Where the function objects that use R_tau = tau_shear/tau_y
    (shearYieldRatio, fluidizationRegime, agglomerates) take it from, and
    which cells F(R_tau < 1) samples.  A member of those objects only: the
    others have no R_tau entries.

    The field: the registered Rtau.<phase> (entry \c Rtau; kept up to date
    every time step by cohesiveKineticTheory), or, when both entries
    \c tauShear and \c tauYield are given, tauShear/tauYield formed from
    those fields by the model's own formula (Rtau.H): RtauLarge where
    tauYield <= 0, in the overflow bin, never R_tau < 1.

    The cells (entry \c RtauCells of the objects that compute F(R_tau < 1),
    read by readCells()):
    - \c bed (default): the bed cells, eps_s > alphaMin (the study's eps_s
      distribution leaves out eps_s <= 0.05);
    - \c all: every cell of the mesh ("all cells in the simulation region",
      the study's wording for F).

SourceFiles
    RtauSource.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_RtauSource_H
#define functionObjects_RtauSource_H

#include "volFields.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class cohesivePhaseFunctionObject;

/*---------------------------------------------------------------------------*\
                          Class RtauSource Declaration
\*---------------------------------------------------------------------------*/

class RtauSource
{
public:

    //- The cells that F(R_tau < 1) samples
    enum class cellSet
    {
        bed,
        all
    };

    //- Names of the cell sets (entry RtauCells)
    static const compat::Enum<cellSet> cellSetNames;


private:

    // Private Data

        //- Name of the R_tau field
        word RtauName_;

        //- Names of tau_shear and tau_yield (both empty: use RtauName_)
        word tauShearName_;
        word tauYieldName_;


public:

    // Static Member Functions

        //- The entries read by read()
        static wordList entries();

        //- Entry RtauCells of dict (default bed); another word is a
        //  FatalIOError naming the entry, the file and the valid words
        static cellSet readCells(const dictionary& dict);

        //- FatalIOError when fo's stored state (being restarted from) was
        //  sampled over other cells than \p cells; a state without the
        //  entry RtauCells predates it: bed
        static void checkStoredCells
        (
            const cohesivePhaseFunctionObject& fo,
            const dictionary& dict,
            const cellSet cells
        );

        //- The sampled-cell indicator (1 in, 0 out) of cells, given the
        //  bed indicator
        static tmp<scalarField> mask
        (
            const cellSet cells,
            const scalarField& bed
        );


    // Member Functions

        //- Read the entries Rtau, tauShear, tauYield of fo's dictionary
        void read
        (
            const cohesivePhaseFunctionObject& fo,
            const dictionary& dict
        );

        //- R_tau of the current time
        tmp<volScalarField::Internal> field
        (
            const cohesivePhaseFunctionObject& fo
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
