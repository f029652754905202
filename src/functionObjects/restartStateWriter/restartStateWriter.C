/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "restartStateWriter.H"
#include "cohesivePhaseFunctionObject.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::restartStateWriter::restartStateWriter
(
    const objectRegistry& db,
    cohesivePhaseFunctionObject& owner
)
:
    regIOobject
    (
        IOobject
        (
            objectName(owner.name()),
            db.time().constant(),
            db,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        )
    ),
    owner_(owner)
{}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

bool Foam::functionObjects::restartStateWriter::writeData(Ostream&) const
{
    return true;
}


bool Foam::functionObjects::restartStateWriter::write(const bool) const
{
    // As a normal write of this step: the state only if the object ran at
    // it (outside its window OpenFOAM's timeControl does not run it)
    if (owner_.executedAt(db().time().timeIndex()))
    {
        owner_.writeRestartState();
        return true;
    }
    return false;
}


// ************************************************************************* //
