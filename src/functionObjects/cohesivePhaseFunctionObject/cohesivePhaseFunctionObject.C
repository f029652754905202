/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "cohesivePhaseFunctionObject.H"
#include "uniformDimensionedFields.H"
#include "OSspecific.H"
#include "strictEntries.H"

// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::word Foam::functionObjects::cohesivePhaseFunctionObject::fieldName
(
    const dictionary& dict,
    const word& key
) const
{
    return dict.lookupOrDefault<word>
    (
        key,
        IOobject::groupName(key, phaseName_)
    );
}


Foam::IOobject
Foam::functionObjects::cohesivePhaseFunctionObject::savedFieldIO
(
    const word& name
) const
{
    return IOobject
    (
        name,
        compat::timeName(time()),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
}


Foam::tmp<Foam::surfaceScalarField>
Foam::functionObjects::cohesivePhaseFunctionObject::getFlux
(
    const word& name
) const
{
    if (foundObject<surfaceScalarField>(name))
    {
        return tmp<surfaceScalarField>
        (
            lookupObject<surfaceScalarField>(name)
        );
    }

    // postProcess on saved times: the whole field (its boundary values
    // are fluxes too, and a face field's patches are basic types)
    IOobject io(savedFieldIO(name));

    if
    (
        returnReduce
        (
            compat::typeHeaderOk<surfaceScalarField>(io),
            andOp<bool>()
        )
    )
    {
        return compat::tmpNew<surfaceScalarField>(io, mesh_);
    }

    return tmp<surfaceScalarField>();
}


bool Foam::functionObjects::cohesivePhaseFunctionObject::sampleNow()
{
    const Time& runTime = time();
    const scalar t = runTime.value();
    const scalar tol = 0.5*runTime.deltaTValue()*1e-6;

    if (t < timeStart_ - tol || t > timeEnd_ + tol)
    {
        return false;
    }

    if (runTime.timeIndex() == lastSampleIndex_ && !postProcess)
    {
        return false;
    }

    lastSampleIndex_ = runTime.timeIndex();
    return true;
}


bool Foam::functionObjects::cohesivePhaseFunctionObject::restartAllowed() const
{
    return !postProcess && !restartOnRestart_;
}


bool Foam::functionObjects::cohesivePhaseFunctionObject::stateRequired() const
{
    const Time& runTime = time();
    const scalar start = runTime.startTime().value();
    const scalar tol = 0.5e-6*runTime.deltaTValue();

    // Not at or after timeEnd: the window is closed, no sample follows (and
    // OpenFOAM's timeControl has called no execute() after timeEnd, so the
    // state fields of the later write times were never written)
    return
        restartAllowed()
     && start > timeStart_ + tol
     && start < timeEnd_ - tol;
}


void Foam::functionObjects::cohesivePhaseFunctionObject::missingState
(
    const string& what
) const
{
    FatalIOErrorInFunction(dict_)
        << type() << " '" << name() << "': the run starts at time "
        << compat::timeName(time()) << ", after timeStart = " << timeStart_
        << ", but the stored state of the earlier samples (" << what.c_str()
        << ") is missing in " << time().timePath() << nl
        << "    The averages would silently restart from scratch.  Restore"
        << " the time directory's state, or set restartOnRestart true"
        << " to average from this time on."
        << exit(FatalIOError);
}


Foam::fileName
Foam::functionObjects::cohesivePhaseFunctionObject::outputDir() const
{
    return
        time().globalPath()/compat::outputPrefix()/name()
       /time().timeName(time().startTime().value());
}


void Foam::functionObjects::cohesivePhaseFunctionObject::writeSeries
(
    const word& fName,
    const string& header,
    const UList<scalar>& values
)
{
    if (!Pstream::master())
    {
        return;
    }

    if (!seriesPtr_.valid())
    {
        seriesPtr_ = newFile(fName, header);
    }

    OFstream& os = seriesPtr_();
    os  << compat::timeName(time());
    for (const scalar v : values)
    {
        os  << ' ' << v;
    }
    os  << endl;
}


Foam::autoPtr<Foam::OFstream>
Foam::functionObjects::cohesivePhaseFunctionObject::newFile
(
    const word& fName,
    const string& header
) const
{
    autoPtr<OFstream> osPtr;

    if (Pstream::master())
    {
        const fileName dir(outputDir());
        mkDir(dir);
        osPtr.reset(new OFstream(dir/fName));
        osPtr().precision(writePrecision_);
        osPtr() << "# " << header.c_str() << nl;
    }

    return osPtr;
}


void Foam::functionObjects::cohesivePhaseFunctionObject::writeStateField
(
    const regIOobject& field
) const
{
    const unsigned int oldPrecision = IOstream::defaultPrecision(17);
    field.write();
    IOstream::defaultPrecision(oldPrecision);
}


bool Foam::functionObjects::cohesivePhaseFunctionObject::readBatchState
(
    const word& key,
    batchMeans& stats
) const
{
    dictionary state;
    if (getDict(key, state))
    {
        stats = batchMeans(state);
        return true;
    }
    else
    {
        WarningInFunction
            << type() << " '" << name() << "': no entry " << key
            << " in the function-object state of time "
            << compat::timeName(time())
            << " (uniform/functionObjects/functionObjectProperties): the"
            << " standard errors start afresh, the averages do not"
            << endl;
    }
    return false;
}


Foam::vector
Foam::functionObjects::cohesivePhaseFunctionObject::upDirection() const
{
    vector up(Zero);

    if (dict_.readIfPresent("upDirection", up))
    {
        // Given
    }
    else if (foundObject<uniformDimensionedVectorField>("g"))
    {
        up = -lookupObject<uniformDimensionedVectorField>("g").value();
    }
    else
    {
        IOobject gIO
        (
            "g",
            time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );

        #ifdef COHESIVEFOAM_ESI
        if (compat::typeHeaderOk<uniformDimensionedVectorField>(gIO))
        {
            up = -uniformDimensionedVectorField(gIO).value();
        }
        #else
        // g is a global object, read by the master: OpenFOAM-12's header
        // check (typeIOobject) would look in processor*/constant instead
        gIO.readOpt() = IOobject::READ_IF_PRESENT;
        up =
           -uniformDimensionedVectorField
            (
                gIO,
                dimensionedVector(dimAcceleration, Zero)
            ).value();
        #endif
    }

    if (mag(up) < compat::vSmall)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry upDirection of " << type() << " '" << name()
            << "': no gravity g found (constant/g) and no non-zero"
            << " upDirection given"
            << exit(FatalIOError);
    }

    return up/mag(up);
}


void Foam::functionObjects::cohesivePhaseFunctionObject::reduceList
(
    scalarList& values
)
{
    Pstream::listCombineGather(values, plusEqOp<scalar>());
    Pstream::listCombineScatter(values);
}


void Foam::functionObjects::cohesivePhaseFunctionObject::writeHistogram
(
    Ostream& os,
    const scalarList& upperEdges,
    const scalarList& counts
)
{
    const scalar total = sum(counts);
    scalar cumulative = 0;

    forAll(counts, bini)
    {
        cumulative += counts[bini];
        os  << upperEdges[bini] << ' ' << counts[bini] << ' '
            << (total > 0 ? cumulative/total : 0) << nl;
    }
    os.flush();
}


void Foam::functionObjects::cohesivePhaseFunctionObject::checkKnownEntries
(
    const dictionary& dict,
    const wordList& own
) const
{
    // OpenFOAM's: functionObject, regionFunctionObject and timeControl
    // (v1912), then the entries of this base class
    static const wordList common
    ({
        "type", "libs", "functionObjectLibs", "enabled", "log", "region",
        "subRegion", "timeStart", "timeEnd", "deltaTCoeff", "triggerStart",
        "triggerEnd", "executeControl", "executeInterval", "writeControl",
        "writeInterval", "outputControl", "outputInterval",
        "phase", "alpha", "restartOnRestart", "writePrecision",
        "upDirection"
    });

    wordList valid(common);

    #ifdef COHESIVEFOAM_FOUNDATION
    // OpenFOAM-12's function-object controls (timeControlFunctionObject)
    valid.append
    (
        wordList
        ({
            "startTime", "endTime", "executeTimes",
            "executeFrequencies", "writeTimes", "writeFrequencies",
            "writeRepeat"
        })
    );
    #endif

    valid.append(own);

    strictEntries::checkKnownEntries(dict, valid, type() + " '" + name() + "'");
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::cohesivePhaseFunctionObject::cohesivePhaseFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    compat::fvMeshFunctionObject(name, runTime, dict),
    dict_(dict),
    phaseName_("particles"),
    alphaName_(),
    timeStart_(0),
    timeEnd_(GREAT),
    restartOnRestart_(false),
    writePrecision_(12),
    nSamples_(0),
    lastSampleIndex_(-1),
    lastExecuteIndex_(-1),
    seriesPtr_(),
    restartStateWriterPtr_()
{
    cohesivePhaseFunctionObject::read(dict);

    restartStateWriterPtr_.reset(new restartStateWriter(mesh_, *this));
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

bool Foam::functionObjects::cohesivePhaseFunctionObject::read
(
    const dictionary& dict
)
{
    compat::fvMeshFunctionObject::read(dict);

    dict_ = dict;
    phaseName_ = dict.lookupOrDefault<word>("phase", "particles");
    alphaName_ = fieldName(dict, "alpha");

    // Unknown phase: during a run the phase fraction must be registered
    if
    (
        !postProcess
     && !dict.found("alpha")
     && !foundObject<volScalarField>(alphaName_)
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entry phase = " << phaseName_ << " of " << type() << " '"
            << this->name() << "': no phase fraction field " << alphaName_
            << " in the mesh registry (unknown phase)"
            << exit(FatalIOError);
    }

    timeStart_ = dict.lookupOrDefault<scalar>("timeStart", 0);
    timeEnd_ = dict.lookupOrDefault<scalar>("timeEnd", GREAT);

    if (timeStart_ > timeEnd_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry timeStart = " << timeStart_ << " of " << type() << " '"
            << this->name() << "' is after timeEnd = " << timeEnd_
            << ": valid range is timeStart <= timeEnd"
            << exit(FatalIOError);
    }

    // A window after the run's end samples nothing: say so now, not with
    // empty outputs at the end
    if (!postProcess && timeStart_ > time().endTime().value())
    {
        WarningInFunction
            << type() << " '" << this->name() << "': timeStart = "
            << timeStart_ << " is after the run's endTime = "
            << time().endTime().value() << " (" << dict.name()
            << "): it will take no sample" << endl;
    }

    restartOnRestart_ =
        strictEntries::readSwitch(dict, "restartOnRestart", false);
    writePrecision_ = strictEntries::readBoundedLabel
    (
        dict, "writePrecision", 12, strictEntries::bounds(1, false, 17, false)
    );

    return true;
}


bool Foam::functionObjects::cohesivePhaseFunctionObject::execute()
{
    lastExecuteIndex_ = time().timeIndex();

    if (sampleNow())
    {
        sample();
    }

    // The case's write time, not the object's: a restart from any written
    // time must find the state of that time (the state dictionary is
    // written by functionObjectList after execute(), the state fields here)
    if (time().writeTime())
    {
        writeRestartState();
    }

    return true;
}


void Foam::functionObjects::cohesivePhaseFunctionObject::writeRestartState()
{
    writeState();

    #ifdef COHESIVEFOAM_FOUNDATION
    // v1912's functionObjectList writes the state after execute()
    writeProperties();
    #endif
}


bool Foam::functionObjects::cohesivePhaseFunctionObject::write()
{
    return true;
}


bool Foam::functionObjects::cohesivePhaseFunctionObject::end()
{
    if (postProcess)
    {
        writeState();
    }

    return true;
}


// ************************************************************************* //
