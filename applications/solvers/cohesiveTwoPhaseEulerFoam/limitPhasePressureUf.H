/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

// Keep only the non-negative part of pPrime in the implicit phase-pressure
// operator (pUf variant: face-based rAUf1, rAUf2 of pUf/pEqn.H).
//
// pUf/pEqn.H has just set
//     pPrimeByA = rAUf1 (D + pPrime1)_f + rAUf2 (D + pPrime2)_f;
// the tensile part rAUfi negPart(pPrimei)_f of each phase is taken out
// again, as in limitPhasePressureU.H.
if (implicitPhasePressure)
{
    const surfaceScalarField* rAUfs[2] = {&rAUf1, &rAUf2};
    label phasei = 0;
    for (const phaseModel* phasePtr : {&phase1, &phase2})
    {
        const volScalarField pPrime(phasePtr->turbulence().pPrime());
        if (gMin(pPrime.primitiveField()) < 0)
        {
            fluid.pPrimeByA().ref() -=
                *rAUfs[phasei]*fvc::interpolate(negPart(pPrime));
        }
        ++phasei;
    }

    // The copy written for an exact restart
    pPrimeByA = fluid.pPrimeByA()();
}
