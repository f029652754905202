/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::restartStateWriter

Description
    The handle through which a writer other than the case's write (the
    divergence guard's last good time step) writes the restart state of a
    statistics function object: its state fields and derived snapshots
    (writeState()) and, on OpenFOAM-12, its part of the function-object
    state file.

    Why a registered object: the guard is compiled into the solvers and
    does not link the function-object library, and a function object may
    sit behind OpenFOAM's timeControl wrapper, which does not give it
    out.  Each cohesivePhaseFunctionObject registers one of these in its
    mesh as "<name>:restartState" (objectName(), inline, so that the guard
    needs no link), not written by the case's write (NO_WRITE: the object
    writes its state itself, after its sample of a write time); the guard
    looks one up for each function object of the run, in the run's order
    (the order in which a normal write adds their entries to the state
    file), and calls write() with the time set back to the last good step.

    The state written is the object's in-memory one, which is that of the
    last good step: function objects execute between time steps, before
    the step that the guard rejects.

SourceFiles
    restartStateWriter.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_restartStateWriter_H
#define functionObjects_restartStateWriter_H

#include "regIOobject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class cohesivePhaseFunctionObject;

/*---------------------------------------------------------------------------*\
                     Class restartStateWriter Declaration
\*---------------------------------------------------------------------------*/

class restartStateWriter
:
    public regIOobject
{
    // Private Data

        //- The function object whose state this writes
        cohesivePhaseFunctionObject& owner_;


public:

    // Static Member Functions

        //- The registered name of the handle of function object \p name
        static word objectName(const word& name)
        {
            return name + ":restartState";
        }


    // Constructors

        //- Register "<owner's name>:restartState" in \p db
        restartStateWriter
        (
            const objectRegistry& db,
            cohesivePhaseFunctionObject& owner
        );

        //- No copy
        restartStateWriter(const restartStateWriter&) = delete;


    //- Destructor
    virtual ~restartStateWriter() = default;


    // Member Functions

        //- No data of its own
        virtual bool writeData(Ostream&) const;

        //- Write the owner's restart state at the current time, if the
        //  owner executed at this time step; true if written
        virtual bool write(const bool valid = true) const;


    // Member Operators

        //- No assignment
        void operator=(const restartStateWriter&) = delete;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
