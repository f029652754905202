// Keep only the non-negative part of pPrime in the implicit phase-pressure
// operator (pU variant: cell-based rAU1, rAU2 of pU/pEqn.H)
if (implicitPhasePressure)
{
    const volScalarField D(fluid.D());

    fluid.pPrimeByA() =
        fvc::interpolate
        (
            rAU1*(D + posPart(phase1.turbulence().pPrime()))
        )
      + fvc::interpolate
        (
            rAU2*(D + posPart(phase2.turbulence().pPrime()))
        );

    pPrimeByA = fluid.pPrimeByA()();
}
