/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

// The time controls of system/controlDict in their valid ranges, checked
// before the first time step and whenever controlDict is re-read: a zero
// or negative value would stall the run, run it backwards or end in a
// floating-point exception (deltaT 0 divides the time to the next write).
// maxAlphaCo and maxTensionCo are read by readCohesiveTimeControls.H, maxCo
// and maxDeltaT by the stock readTimeControls.H.
{
    using namespace strictEntries;

    const dictionary& controls = runTime.controlDict();

    checkRange(controls, "deltaT", controls.get<scalar>("deltaT"),
        bounds::above(0));
    checkRange(controls, "maxCo", maxCo, bounds::above(0));
    checkRange(controls, "maxDeltaT", maxDeltaT, bounds::above(0));
    checkRange(controls, "maxAlphaCo", maxAlphaCo, bounds::above(0));
    checkRange(controls, "maxTensionCo", maxTensionCo, bounds::above(0));

    const word writeControl
    (
        controls.getOrDefault<word>("writeControl", "timeStep")
    );
    if (writeControl != "writeNow" && writeControl != "none")
    {
        checkRange
        (
            controls, "writeInterval", controls.get<scalar>("writeInterval"),
            bounds::above(0)
        );
    }
}
