/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

// Keep only the non-negative part of pPrime in the implicit phase-pressure
// operator (pU variant: cell-based rAU1, rAU2 of pU/pEqn.H).
//
// pU/pEqn.H has just set
//     pPrimeByA = (rAU1 (D + pPrime1))_f + (rAU2 (D + pPrime2))_f;
// the tensile part (rAUi negPart(pPrimei))_f of each phase is taken out
// again.  A phase without tension anywhere (the gas, a compressed bed) is
// left as stock computed it, bit for bit; the turbulent-dispersion
// coefficient D is not recomputed.
if (implicitPhasePressure)
{
    const volScalarField* rAUs[2] = {&rAU1, &rAU2};
    label phasei = 0;
    for (const phaseModel* phasePtr : {&phase1, &phase2})
    {
        const volScalarField pPrime(phasePtr->turbulence().pPrime());
        if (gMin(pPrime.primitiveField()) < 0)
        {
            fluid.pPrimeByA().ref() -=
                fvc::interpolate(*rAUs[phasei]*negPart(pPrime));
        }
        ++phasei;
    }

    // The copy written for an exact restart
    pPrimeByA = fluid.pPrimeByA()();
}
