/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::cohesivePhaseFunctionObject

Description
    Abstract base of the cohesiveFoam statistics function objects
    (shearYieldRatio, solidsVelocityVariance, granularTemperatureAverage,
    bedStatistics, fluidizationRegime, agglomerates).  It holds what they
    share (R_tau is not among it: RtauSource, a member of the objects that
    use it):

    - the phase (entry \c phase, default \c particles) and the field names
      derived from it (\c alpha.<phase>, \c U.<phase>, ...), each overridable
      by its own entry;
    - the sampling window [\c timeStart, \c timeEnd]: every execute() with the
      time in the window is one sample; all samples weigh the same (with a
      fixed time step this is the time average; with postProcess it is the
      average over the selected saved times);
    - field access: a field is taken from the mesh registry; when it is not
      there (postProcess on saved times, fields not pre-loaded) its internal
      field is read from the current time directory (without boundary
      conditions, so no solver library is needed).  A field found in neither
      is a FatalIOError naming the entry that gave the field name;
    - output files under postProcessing/<name>/<startTime>/ (master only):
      a time series appended at each sample and snapshot files rewritten at
      write times and at the end;
    - restart: scalars and histograms are kept in the function-object state
      (<time>/uniform/functionObjects/functionObjectProperties), per-cell
      accumulators as fields written to the time directories with 17
      digits, so that a run 0 -> T and a run 0 -> T/2 -> T accumulate the
      same statistics.  The state is stored at every write time of the case
      (execute() does it, whatever the object's own writeControl: a restart
      can start from any written time) and read on construction unless
      \c restartOnRestart is true or the object runs in postProcess mode
      (which always starts afresh over the selected times).  A restart that
      starts after timeStart without the stored state is a fatal error
      naming the missing file (the averages would silently lose the earlier
      samples); \c restartOnRestart true starts them afresh on purpose.
      A restart at or after timeEnd needs none (no sample follows).

    On OpenFOAM-12 the base class is the Foundation's fvMeshFunctionObject
    with v1912's state and time() added (src/compat/
    fvMeshFunctionObjectCompat.H): the same files, the same state file.

    All reductions are global (gSum, reduce, listCombineGather), so serial
    and decomposed runs give the same statistics up to round-off.

    Why not OpenFOAM's functionObjects::writeFile and time controls (v1912)
    for the files and the window, which they would otherwise give:

    - writeFile::createFile() appends ".dat" and, when the file exists,
      opens <name>_<startTime>.dat instead: a second postProcess over the
      same times would leave a stale regime.dat (which cohesivefoam reads)
      beside a new regime_0.dat, and the snapshots (RtauCDF.dat,
      alphaCDF.dat, ...), rewritten at every write time, would go to
      another file after the first write.  Its initStream() sets
      scientific format and a field width (the integer columns nSamples,
      nBatches, batchSize would read 5.000000000000e+01), its header
      writer pads the header with spaces, and writeFile::read() takes
      writePrecision unchecked with the default 6 where ours is bounded
      [1, 17], default 12.  Adopting it would change every .dat file;
      what would stay of it is the output directory, which is the same
      (postProcessing/<name>/<startTime>; it adds the region name for a
      mesh region other than region0, ours does not).
    - OpenFOAM's timeControl already wraps every object whose dictionary
      has timeStart/timeEnd or an execute/writeControl (all templates do),
      but its window is [timeStart - deltaT/2, timeEnd + deltaT/2]
      (timeControl::active()): alone, it would sample a step up to half a
      step before timeStart or after timeEnd (with an adjustable time
      step, a different set of steps than the entries say).  Ours is the
      closed window to round-off (5e-7 deltaT), and timeStart
      also decides whether a restart needs the stored state
      (stateRequired()); execute() guards against a second sample in one
      time step.  So the window stays ours, inside the stock one.

    Common entries:
    \table
        Property        | Description                   | Required | Default
        phase           | dispersed phase name          | no  | particles
        alpha           | solids volume fraction field  | no  | alpha.<phase>
        timeStart       | first sampled time            | no  | 0
        timeEnd         | last sampled time             | no  | GREAT
        restartOnRestart| discard the stored state      | no  | false
        writePrecision  | digits of the .dat files      | no  | 12
        notes           | anything, ignored (user notes)| no  |
    \endtable

    Any other entry that the object, OpenFOAM's function-object controls
    (type, libs, enabled, log, region, timeStart, timeEnd, executeControl,
    writeControl, ...) do not read is a fatal error naming it and the valid
    entries (src/cohesiveKineticTheoryModels/include/strictEntries.H).

    Reference:
    \verbatim
        Askarishahi, M., Salehi, M.-S., Radl, S. (2022).
        Capability of the TFM approach to predict fluidization of cohesive
        powders. Industrial & Engineering Chemistry Research.
    \endverbatim

SourceFiles
    cohesivePhaseFunctionObject.C
    cohesivePhaseFunctionObjectTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_cohesivePhaseFunctionObject_H
#define functionObjects_cohesivePhaseFunctionObject_H

#include "fvMeshFunctionObjectCompat.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "OFstream.H"
#include "batchMeans.H"
#include "restartStateWriter.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                 Class cohesivePhaseFunctionObject Declaration
\*---------------------------------------------------------------------------*/

class cohesivePhaseFunctionObject
:
    public compat::fvMeshFunctionObject
{
protected:

    // Protected Data

        //- Copy of the configuration (for error messages)
        dictionary dict_;

        //- Dispersed phase name
        word phaseName_;

        //- Solids volume fraction field name
        word alphaName_;

        //- Sampling window
        scalar timeStart_;
        scalar timeEnd_;

        //- Discard a stored state on construction
        bool restartOnRestart_;

        //- Digits of the .dat files
        label writePrecision_;

        //- Number of samples accumulated so far
        scalar nSamples_;

        //- Time index of the last sample (no double sampling)
        label lastSampleIndex_;

        //- Time index of the last execute() (OpenFOAM's timeControl does
        //  not call it outside the object's window)
        label lastExecuteIndex_;

        //- Time series file (master only, opened at the first sample)
        autoPtr<OFstream> seriesPtr_;

        //- The handle through which the divergence guard writes this
        //  object's restart state (restartStateWriter)
        autoPtr<restartStateWriter> restartStateWriterPtr_;


    // Protected Member Functions

        //- FatalIOError for an entry of \p dict that neither this object
        //  (\p own), the common entries, OpenFOAM's function-object
        //  controls nor 'notes' are: a typo is not silently ignored
        void checkKnownEntries
        (
            const dictionary& dict,
            const wordList& own
        ) const;

        //- Is this execute() a sample?  Also updates lastSampleIndex_
        bool sampleNow();

        //- Restart from a stored state?
        bool restartAllowed() const;

        //- Take one sample (execute() calls it inside the window)
        virtual void sample() = 0;

        //- Store the restart state and rewrite the snapshots
        virtual void writeState() = 0;

        //- Is a stored state required?  On a restart (not postProcess, not
        //  restartOnRestart) that starts inside the window, after
        //  timeStart and before timeEnd, the samples of the window before
        //  the start time live only in the stored state
        bool stateRequired() const;

        //- FatalIOError for a required state that is missing: \p what
        //  names the missing entry or file
        void missingState(const string& what) const;

        //- The output directory postProcessing/<name>/<startTime>
        fileName outputDir() const;

        //- Append a line to the time series (opened with \p header first)
        //  Master only; \p values are written after the time
        void writeSeries
        (
            const word& fName,
            const string& header,
            const UList<scalar>& values
        );

        //- New snapshot file (master only, else null)
        autoPtr<OFstream> newFile
        (
            const word& fName,
            const string& header
        ) const;

        //- Make a zero-initialised, unregistered-for-auto-write state field;
        //  read back from the start time when restarting and present
        template<class Type>
        tmp<GeometricField<Type, fvPatchField, volMesh>> newStateField
        (
            const word& name,
            const dimensionSet& dims
        ) const;

        //- Store \p value in the function-object state with 17 digits
        //  (lists are turned into tokens at the default precision)
        template<class Type>
        void setPreciseProperty(const word& key, const Type& value)
        {
            const unsigned int oldPrecision = IOstream::defaultPrecision(17);
            setProperty(key, value);
            IOstream::defaultPrecision(oldPrecision);
        }

        //- Restore \p stats from the function-object state entry \p key;
        //  without it (a state written before the standard errors existed)
        //  the errors start afresh, with a warning, and false is returned
        //  (the caller adds the state's earlier sums to \p stats)
        bool readBatchState(const word& key, batchMeans& stats) const;

        //- Write a state field with 17 significant digits
        void writeStateField(const regIOobject& field) const;

        //- The IOobject of field \p name in the current time directory,
        //  to be read, unregistered (postProcess on saved times)
        IOobject savedFieldIO(const word& name) const;

        //- Unit vector against gravity (from g, or entry \c upDirection)
        vector upDirection() const;

        //- Bin counts reduced over processors
        static void reduceList(scalarList& values);

        //- Write a histogram: upper edge, count, cumulative fraction
        static void writeHistogram
        (
            Ostream& os,
            const scalarList& upperEdges,
            const scalarList& counts
        );


public:

    // Constructors

        //- Construct from Time and dictionary
        cohesivePhaseFunctionObject
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~cohesivePhaseFunctionObject() = default;


    // Member Functions

        //- Write the restart state at the current time: the state fields
        //  and snapshots (writeState()) and, on OpenFOAM-12, this object's
        //  part of the function-object state file (v1912's
        //  functionObjectList writes that file itself)
        void writeRestartState();

        //- Was execute() called at time index \p timeIndex?  (Only then
        //  does a write at that step hold this object's state)
        bool executedAt(const label timeIndex) const
        {
            return lastExecuteIndex_ == timeIndex;
        }

        //- Field name from entry \p key, default \p key + "." + phase
        word fieldName(const dictionary& dict, const word& key) const;

        //- Is the field in the registry or in the current time directory?
        template<class Type>
        bool foundField(const word& name) const;

        //- The internal field of \p name from the registry or from disk;
        //  FatalIOError naming \p entry when not found
        template<class Type>
        tmp<DimensionedField<Type, volMesh>> getField
        (
            const word& name,
            const word& entry
        ) const;

        //- The dispersed phase's name (entry phase)
        const word& phaseName() const
        {
            return phaseName_;
        }

        //- The face field \p name (a flux) from the registry or, when not
        //  there, from the current time directory; empty when in neither
        tmp<surfaceScalarField> getFlux(const word& name) const;

        //- Read the common entries
        virtual bool read(const dictionary& dict);

        //- Sample when the time is in the window; store the state at every
        //  write time of the case
        virtual bool execute();

        //- Nothing: the state is stored by execute() at the case's write
        //  times, the time series at every sample
        virtual bool write();

        //- postProcess: store the state and snapshots of the selected times
        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "cohesivePhaseFunctionObjectTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
