/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Namespace
    Foam::restartState

Description
    What the solver (cohesiveTwoPhaseEulerFoam) and the cohesive kinetic
    theory carry from one time step to the next is written with the fields
    and read back on a restart, so that 0 -> T equals 0 -> T/2 -> T.  When a
    restart lacks one of these files the run goes on (it is a valid start),
    but not exactly as the uninterrupted run would: warn, naming the file
    and what changes.

    A start is a restart when its time directory was written by a run
    (it holds uniform/time) or holds carried state.

    Header only (inline): used by the solver and by the model library.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef restartState_H
#define restartState_H

#include "Time.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace restartState
{

//- Was the current time directory written by a run (uniform/time)?
inline bool writtenByRun(const Time& runTime)
{
    IOobject io
    (
        "time",
        runTime.timeName(),
        "uniform",
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    return io.typeHeaderOk<IOdictionary>(false);
}


//- Is the field file of io present (in io's instance)?
template<class FieldType>
bool present(const IOobject& io)
{
    IOobject probe(io, io.name());
    probe.readOpt() = IOobject::MUST_READ;
    return probe.typeHeaderOk<FieldType>(true);
}


//- Warn that a restart lacks the file of io, and what that changes
inline void warnMissing(const IOobject& io, const string& consequence)
{
    WarningInFunction
        << "restart from time " << io.time().timeName() << " without "
        << io.objectPath() << ": " << consequence.c_str()
        << ", so the run does not continue exactly as an uninterrupted"
        << " one would (write it with the fields: keep every file of a"
        << " written time)" << endl;
}

} // End namespace restartState
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
