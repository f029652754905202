// Keep only the non-negative part of pPrime in the implicit phase-pressure
// operator (pUf variant: face-based rAUf1, rAUf2 of pUf/pEqn.H)
if (implicitPhasePressure)
{
    const volScalarField D(fluid.D());

    fluid.pPrimeByA() =
        rAUf1
       *fvc::interpolate(D + posPart(phase1.turbulence().pPrime()))
      + rAUf2
       *fvc::interpolate(D + posPart(phase2.turbulence().pPrime()));

    pPrimeByA = fluid.pPrimeByA()();
}
