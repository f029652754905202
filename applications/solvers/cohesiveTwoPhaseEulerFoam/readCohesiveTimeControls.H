/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "readTimeControls.H"

// Phase-fraction Courant number limit: off unless given, so that a stock
// case runs exactly as with twoPhaseEulerFoam
maxAlphaCo = runTime.controlDict().lookupOrDefault<scalar>("maxAlphaCo", GREAT);

// Tension Courant number limit (only acts where pPrime < 0)
maxTensionCo =
    runTime.controlDict().lookupOrDefault<scalar>("maxTensionCo", 0.5);

// Write the step that ends the run even when it is not a write time (see
// writeAtEnd.H)
writeAtEnd =
    strictEntries::readSwitch(runTime.controlDict(), "writeAtEnd", true);

#include "checkCohesiveTimeControls.H"
