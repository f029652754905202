/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Askarishahi, Salehi & Radl (2022), Ind. Eng. Chem. Res.: the bed
    measures.
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::bedStatistics

Group
    grpCohesiveFunctionObjects

Description
    Bed-structure statistics of Askarishahi, Salehi & Radl (2022), over the
    sampled times (each sample weighs the same):

    - per cell, the time-mean solids fraction <eps_s> and voidage
      <alpha_g> = 1 - <eps_s> (fields <name>:alphaMean, <name>:voidageMean);
    - when the fields pTensile.<phase> and pCompressive.<phase> exist
      (cohesiveKineticTheory with the Gu cohesion model), their time means
      (<name>:pTensileMean, <name>:pCompressiveMean) and the field of the
      ratio |<pTensile>| / <pCompressive> (<name>:tensileToCompressive,
      0 where <pCompressive> <= 0);
    - bed- and emulsion-averaged eps_s, cell-volume weighted:

          alphaBed      = sum_t sum_{eps_s > alphaMin}(eps_s V)
                        / sum_t sum_{eps_s > alphaMin}(V)
          alphaEmulsion = the same over eps_s >= emulsionAlpha;

    - the mean solids speed of the bed, solids-volume weighted:

          meanSolidsSpeed = sum_t sum_bed(|J| V)
                          / sum_t sum_bed(eps_s V),

      J = eps_s u_s the solids' volume flux density (entry solidsMotion:
      flux, the default, from alphaPhi.<phase>; or velocity, eps_s
      U.<phase>; src/functionObjects/solidsMotion says why);

    - the bed ratio of tensile to compressive pressure

          tensileToCompressive = sum_t sum_bed(|pTensile| V)
                               / sum_t sum_bed(pCompressive V)

      (0 when the pressure fields do not exist);
    - the laterally averaged time-mean eps_s profile along the height
      h = x.n (n = -g/|g|): cell-volume-weighted mean of <eps_s> over the
      cells whose centre falls in each of nHeightBins equal bins between the
      lowest and highest point of the mesh (alphaProfile.dat,
      \c # height alpha_mean, height at the bin centre, empty bins left out);
    - the distribution of eps_s over the bed cells and sampled times,
      nAlphaBins equal bins on [0, 1] (alphaCDF.dat, \c # alpha_upper count
      CDF; cell counts).

    bedStatistics.dat (\c # time alphaBed alphaEmulsion meanSolidsSpeed
    tensileToCompressive) is appended every sample with the running values;
    the fields, alphaProfile.dat and alphaCDF.dat are written at write times
    (and at the end in postProcess mode).

    alphaBed, alphaEmulsion and meanSolidsSpeed are those of
    fluidizationRegime (one bedSampler defines both).

    Restart: the mean fields (17 digits) and the sums, counts and sample
    numbers in the function-object state (the sums as the list of 7 it
    always was, in the order of writeSums()).

Usage
    \verbatim
    bedStatistics
    {
        type            bedStatistics;
        libs            ("libcohesiveFunctionObjects.so");
        phase           particles;
        alphaMin        0.05;   // bed: eps_s > alphaMin, [0, 1)
        emulsionAlpha   0.3;    // emulsion: eps_s >= emulsionAlpha, (0, 1]
        nHeightBins     50;     // [1, 100000]
        nAlphaBins      100;    // [1, 100000]
        // U pTensile pCompressive: field names, default <name>.<phase>
    }
    \endverbatim

SourceFiles
    bedStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bedStatistics_H
#define functionObjects_bedStatistics_H

#include "cohesivePhaseFunctionObject.H"
#include "bedSampler.H"
#include "solidsMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class bedStatistics Declaration
\*---------------------------------------------------------------------------*/

class bedStatistics
:
    public cohesivePhaseFunctionObject
{
    // Private Data

        //- How J = eps_s u_s is measured (entry solidsMotion)
        solidsMotion motion_;

        //- Field names
        word pTensileName_;
        word pCompressiveName_;

        //- The bed and the emulsion (thresholds alphaMin, emulsionAlpha)
        bedSampler bed_;

        //- Bins
        label nHeightBins_;
        label nAlphaBins_;

        //- Per-cell time means
        autoPtr<volScalarField> alphaMeanPtr_;
        autoPtr<volScalarField> pTensileMeanPtr_;
        autoPtr<volScalarField> pCompressiveMeanPtr_;

        //- Number of samples with pressure fields
        scalar nPressureSamples_;

        //- Running bed and emulsion sums
        bedSampler::sums bedSums_;

        //- Running sum_bed(|pTensile| V) and sum_bed(pCompressive V)
        scalar bedTensileV_;
        scalar bedCompressiveV_;

        //- eps_s histogram over the bed
        scalarList alphaCounts_;


    // Private Member Functions

        //- The running sums as the state's list sums (its layout)
        scalarList writeSums() const;

        //- The running sums from the state's list sums
        void readSums(const scalarList& sums);



public:

    //- Runtime type information
    TypeName("bedStatistics");


    // Constructors

        //- Construct from Time and dictionary
        bedStatistics
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~bedStatistics() = default;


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
