/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Description
    carryField(f): make a field that the solver carries from one time step to
    the next part of the written state, and read it back when the start time
    has it.  Returns true when it was read (a restart).

    warnIfNotCarried(f, consequence): on a restart, warn when the start time
    lacks f's file (restartState.H), saying what that changes.
\*---------------------------------------------------------------------------*/

#ifndef carriedState_H
#define carriedState_H

#include "fvMesh.H"
#include "Time.H"
#include "restartState.H"

namespace Foam
{

template<class FieldType>
bool carryField(FieldType& f)
{
    f.writeOpt() = IOobject::AUTO_WRITE;

    const fvMesh& mesh = f.mesh();
    IOobject io
    (
        f.name(),
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (!io.typeHeaderOk<FieldType>(true))
    {
        return false;
    }

    Info<< "Reading " << f.name() << " for an exact restart" << endl;
    f = FieldType(io, mesh);
    return true;
}


template<class FieldType>
void warnIfNotCarried(const FieldType& f, const string& consequence)
{
    const IOobject io
    (
        f.name(),
        f.time().timeName(),
        f.db(),
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (!restartState::present<FieldType>(io))
    {
        restartState::warnMissing(io, consequence);
    }
}

} // End namespace Foam

#endif

// ************************************************************************* //
