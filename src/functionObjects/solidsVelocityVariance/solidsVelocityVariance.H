/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Askarishahi, Salehi & Radl (2022), Ind. Eng. Chem. Res.: the
    macromixing measure; West (1979): the weighted variance update.
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::solidsVelocityVariance

Group
    grpCohesiveFunctionObjects

Description
    Macromixing statistics of Askarishahi, Salehi & Radl (2022): per cell
    the eps_s-weighted time-mean solids velocity

        U_s = sum_t(eps_s u_s) / sum_t(eps_s)

    and the eps_s-weighted velocity variance tensor

        R = sum_t(eps_s (u_s - U_s)(x)(u_s - U_s)) / sum_t(eps_s)

    (a symmTensor; the population, not the unbiased, weighted variance).
    Both are accumulated with the weighted incremental update of
    West (1979), never as a sum of squares minus a square of sums: with the
    sample weight w = eps_s, W the weight so far, W' = W + w, f = w/W',
    d = u_s - U_s,

        U_s <- U_s + f d
        R   <- (1 - f) R + f (1 - f) d (x) d
        W   <- W'

    Domain averages written every sample to variance.dat
    (\c # time axial lateral) are weighted by the accumulated solids
    volume W V (so cells the solids never visited do not count):

        axial   = sum(W V n.R.n) / sum(W V),   n = -g/|g| (or upDirection)
        lateral = (sum(W V P:R)/sum(W V) - axial) / (nD - 1)

    with P the projector on the nD solved directions of the mesh (xx in a
    2D x-y case with g along -y; (xx + zz)/2 in 3D).

    Fields (written at write times, 17 digits; also the restart state):
    <name>:UMean (vector), <name>:UVariance (symmTensor), <name>:weight
    (sum of eps_s over samples).

    Reference:
    \verbatim
        West, D.H.D. (1979). Updating mean and variance estimates: an
        improved method. Communications of the ACM 22(9), 532-535.
    \endverbatim

Usage
    \verbatim
    solidsVelocityVariance
    {
        type        solidsVelocityVariance;
        libs        ("libcohesiveFunctionObjects.so");
        phase       particles;
        U           U.particles;    // default U.<phase>
        timeStart   0;
    }
    \endverbatim

SourceFiles
    solidsVelocityVariance.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_solidsVelocityVariance_H
#define functionObjects_solidsVelocityVariance_H

#include "cohesivePhaseFunctionObject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                   Class solidsVelocityVariance Declaration
\*---------------------------------------------------------------------------*/

class solidsVelocityVariance
:
    public cohesivePhaseFunctionObject
{
    // Private Data

        //- Solids velocity field name
        word UName_;

        //- Accumulated weight sum_t eps_s
        autoPtr<volScalarField> weightPtr_;

        //- Weighted time-mean velocity
        autoPtr<volVectorField> UMeanPtr_;

        //- Weighted variance tensor
        autoPtr<volSymmTensorField> UVariancePtr_;


    // Private Member Functions



public:

    //- Runtime type information
    TypeName("solidsVelocityVariance");


    // Constructors

        //- Construct from Time and dictionary
        solidsVelocityVariance
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~solidsVelocityVariance() = default;


    // Member Functions

        //- The weighted mean velocity
        const volVectorField& UMean() const
        {
            return UMeanPtr_();
        }

        //- The weighted variance tensor
        const volSymmTensorField& UVariance() const
        {
            return UVariancePtr_();
        }

        //- Domain averages (axial, lateral) of the variance
        Pair<scalar> averages() const;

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
