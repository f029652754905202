/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Askarishahi, Salehi & Radl (2022), Ind. Eng. Chem. Res.: the bed and
    emulsion measures.
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::bedSampler

Description
    The bed and emulsion of one sample and their volume sums, shared by
    bedStatistics and fluidizationRegime (which report the same alphaBed,
    alphaEmulsion and meanSolidsSpeed, so they must define them the same
    way), with the entries that set them:

    - bed cells: eps_s > alphaMin (entry \c alphaMin, [0, 1), default 0.05);
    - emulsion cells: eps_s >= emulsionAlpha (entry \c emulsionAlpha,
      (0, 1], default 0.3).

    The sums of a sample (sums, globally reduced):

        bedV            = sum_bed(V)
        bedAlphaV       = sum_bed(eps_s V)
        emulsionV       = sum_emulsion(V)
        emulsionAlphaV  = sum_emulsion(eps_s V)
        bedAlphaSpeedV  = sum_bed(|J| V)

    with J = eps_s u_s the solids' volume flux density of the cells
    (solidsMotion: from the face flux by default),

    and, summed over samples, the time averages

        alphaBed        = bedAlphaV/bedV
        alphaEmulsion   = emulsionAlphaV/emulsionV
        meanSolidsSpeed = bedAlphaSpeedV/bedAlphaV

    (0 while the denominator is 0).

SourceFiles
    bedSampler.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bedSampler_H
#define functionObjects_bedSampler_H

#include "dictionary.H"
#include "scalarField.H"
#include "vectorField.H"
#include "tmp.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                          Class bedSampler Declaration
\*---------------------------------------------------------------------------*/

class bedSampler
{
public:

    //- The volume sums of a sample, or of several
    struct sums
    {
        scalar bedV = 0;
        scalar bedAlphaV = 0;
        scalar emulsionV = 0;
        scalar emulsionAlphaV = 0;
        scalar bedAlphaSpeedV = 0;

        //- Add another sample's sums
        void operator+=(const sums& s);

        //- a/b, 0 while b is 0
        static scalar ratio(const scalar a, const scalar b)
        {
            return mag(b) > compat::vSmall ? a/b : 0;
        }

        scalar alphaBed() const
        {
            return ratio(bedAlphaV, bedV);
        }

        scalar alphaEmulsion() const
        {
            return ratio(emulsionAlphaV, emulsionV);
        }

        scalar meanSolidsSpeed() const
        {
            return ratio(bedAlphaSpeedV, bedAlphaV);
        }
    };


private:

    // Private Data

        //- Bed: eps_s > alphaMin
        scalar alphaMin_;

        //- Emulsion: eps_s >= emulsionAlpha
        scalar emulsionAlpha_;


public:

    // Constructors

        //- Construct with the default thresholds
        bedSampler();


    // Static Member Functions

        //- The entries read by read()
        static wordList entries();

        //- Entry alphaMin of dict (the bed threshold alone, for the objects
        //  without an emulsion)
        static scalar readAlphaMin(const dictionary& dict);


    // Member Functions

        //- Read alphaMin and emulsionAlpha
        void read(const dictionary& dict);

        scalar alphaMin() const
        {
            return alphaMin_;
        }

        scalar emulsionAlpha() const
        {
            return emulsionAlpha_;
        }

        //- The bed indicator of eps_s: 1 where eps_s > alphaMin, else 0
        static tmp<scalarField> bed
        (
            const scalarField& alpha,
            const scalar alphaMin
        );

        //- The bed indicator with this alphaMin
        tmp<scalarField> bed(const scalarField& alpha) const
        {
            return bed(alpha, alphaMin_);
        }

        //- The sums of one sample, reduced over the processors; J is the
        //  solids' volume flux density eps_s u_s (solidsMotion), bedV is
        //  bed*V (of bed())
        sums sample
        (
            const scalarField& alpha,
            const vectorField& J,
            const scalarField& V,
            const scalarField& bedV
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
