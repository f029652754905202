/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Description
    The solver's input checks: the project's bounded-entry reader
    (strictEntries.H, shared with the model library and the function
    objects) and checkControlDictBeforeTime(args).

    checkControlDictBeforeTime: before the Time is created, the entries of
    system/controlDict that the stock Time divides by while it reads them
    (writeInterval; deltaT for an adjustable write), so that a zero is an
    error naming the entry, its file and the valid range, not a
    floating-point exception in Time::readDict.  The other time controls
    are checked by checkCohesiveTimeControls.H.
\*---------------------------------------------------------------------------*/

#ifndef cohesiveInputChecks_H
#define cohesiveInputChecks_H

#include "strictEntries.H"
#include "argList.H"
#include "IFstream.H"

namespace Foam
{

inline void checkControlDictBeforeTime(const argList& args)
{
    IFstream is
    (
        args.rootPath()/args.globalCaseName()/"system"/"controlDict"
    );
    if (!is.good())
    {
        // Time reports a missing controlDict itself
        return;
    }

    const dictionary controls(is);
    for (const word key : {"deltaT", "writeInterval"})
    {
        scalar value = 0;
        if (controls.readIfPresent(key, value))
        {
            strictEntries::checkRange
            (
                controls, key, value, strictEntries::bounds::above(0)
            );
        }
    }
}

} // End namespace Foam

#endif

// ************************************************************************* //
