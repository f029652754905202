/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

// Time-step controls of cohesiveTwoPhaseEulerFoam: the stock ones
// (adjustTimeStep, maxCo, maxDeltaT) plus maxAlphaCo, maxTensionCo and
// writeAtEnd
#include "createTimeControls.H"

scalar maxAlphaCo(GREAT);
scalar maxTensionCo(0.5);
bool writeAtEnd(true);
#include "readCohesiveTimeControls.H"

// 1/|d| of each cell for the tension Courant number: half the sum of its face
// areas over its volume (the mesh is static in twoPhaseEulerFoam)
const scalarField cellInvDelta
(
    0.5*fvc::surfaceSum(mesh.magSf())().primitiveField()/mesh.V().field()
);
