// Time-step controls of cohesiveTwoPhaseEulerFoam: the stock ones (adjustTimeStep,
// maxCo, maxDeltaT) plus maxAlphaCo and maxTensionCo
#include "createTimeControls.H"

scalar maxAlphaCo(GREAT);
scalar maxTensionCo(0.5);
