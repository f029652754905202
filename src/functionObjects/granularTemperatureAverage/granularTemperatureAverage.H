/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Askarishahi, Salehi & Radl (2022), Ind. Eng. Chem. Res.: the
    micromixing measure.
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::granularTemperatureAverage

Group
    grpCohesiveFunctionObjects

Description
    Micromixing measure of Askarishahi, Salehi & Radl (2022): the
    solids-volume-fraction-weighted mean granular temperature over cells and
    sampled times,

        <Theta> = sum_t sum_cells(eps_s Theta V) / sum_t sum_cells(eps_s V)

    The cell sums are weighted by the cell volume V as well as by eps_s
    (i.e. the weight is the solids volume of the cell), so the result does
    not depend on the mesh grading.  Each sample also gives the
    instantaneous value

        Theta_instant = sum_cells(eps_s Theta V) / sum_cells(eps_s V)

    written with the running mean to Theta.dat
    (\c # time Theta_instant Theta_mean Theta_stdErr nBatches batchSize
    windowStart Theta_drift: the batch-means standard error of the mean,
    see batchMeans, NaN until two batches are closed, the time of the
    first sample, and the window's drift in standard errors, NaN until 8
    batches).  All cells count (the eps_s weight makes the freeboard
    negligible).

    Restart: the batch-means state (ThetaBatches, which holds both running
    sums), the sample count and the window start are kept in the
    function-object state.  A state written before the standard errors
    existed (sumAlphaThetaV and sumAlphaV alone) still restarts: its sums
    continue the mean, the error starts afresh (with a warning).

Usage
    \verbatim
    granularTemperatureAverage
    {
        type        granularTemperatureAverage;
        libs        ("libcohesiveFunctionObjects.so");
        phase       particles;
        Theta       Theta.particles;    // default Theta.<phase>
        timeStart   0;
    }
    \endverbatim

SourceFiles
    granularTemperatureAverage.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_granularTemperatureAverage_H
#define functionObjects_granularTemperatureAverage_H

#include "cohesivePhaseFunctionObject.H"
#include "batchMeans.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                  Class granularTemperatureAverage Declaration
\*---------------------------------------------------------------------------*/

class granularTemperatureAverage
:
    public cohesivePhaseFunctionObject
{
    // Private Data

        //- Granular temperature field name
        word ThetaName_;

        //- The mean sum_t sum_cells(eps_s Theta V)/sum_t sum_cells(eps_s V)
        //  and its standard error (the one copy of the running sums)
        batchMeans ThetaBatches_;

        //- Time of the first sample of the window (restart state)
        scalar windowStart_;


public:

    //- Runtime type information
    TypeName("granularTemperatureAverage");


    // Constructors

        //- Construct from Time and dictionary
        granularTemperatureAverage
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~granularTemperatureAverage() = default;


    // Member Functions

        //- The running mean
        scalar ThetaMean() const
        {
            return ThetaBatches_.value();
        }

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
