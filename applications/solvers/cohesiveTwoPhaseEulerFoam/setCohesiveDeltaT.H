/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    This file is derivative work of OpenFOAM: it follows, in OpenFOAM v1912,
        src/finiteVolume/cfdTools/general/include/setDeltaT.H
    (Copyright (C) 2011 OpenFOAM Foundation).
\*---------------------------------------------------------------------------*/

// Adjust the time step to the smallest of the Courant-number limits and
// log which criterion set it.  CoNum is the stock mixture/relative-velocity
// Courant number from CourantNos.H.
{
    // Phase-fraction Courant number: each phase's own flux
    scalar alphaCoNum = 0;
    for (const phaseModel* phasePtr : {&phase1, &phase2})
    {
        alphaCoNum = max
        (
            alphaCoNum,
            0.5*gMax
            (
                fvc::surfaceSum(mag(phasePtr->phi()))().primitiveField()
               /mesh.V().field()
            )*runTime.deltaTValue()
        );
    }

    // Tension Courant number: the speed sqrt(-pPrime/rho) of the
    // (anti-)diffusive waves where the solids pressure derivative is < 0
    scalar tensionCoNum = 0;
    scalar minPPrime = 0;
    for (const phaseModel* phasePtr : {&phase1, &phase2})
    {
        const volScalarField pPrime(phasePtr->turbulence().pPrime());
        minPPrime = min(minPPrime, gMin(pPrime.primitiveField()));
        tensionCoNum = max
        (
            tensionCoNum,
            gMax
            (
                sqrt
                (
                    max(-pPrime.primitiveField(), scalar(0))
                   /phasePtr->rho().primitiveField()
                )*cellInvDelta
            )*runTime.deltaTValue()
        );
    }

    Info<< "Phase-fraction Courant Number max: " << alphaCoNum
        << "  Tension Courant Number max: " << tensionCoNum
        << "  min(pPrime): " << minPPrime << endl;

    if (adjustTimeStep)
    {
        // The factor each criterion allows; the smallest one wins
        const scalar CoFact = maxCo/(CoNum + SMALL);
        const scalar alphaCoFact = maxAlphaCo/(alphaCoNum + SMALL);
        const scalar tensionCoFact = maxTensionCo/(tensionCoNum + SMALL);

        scalar maxDeltaTFact = CoFact;
        word limiter("maxCo");
        if (alphaCoFact < maxDeltaTFact)
        {
            maxDeltaTFact = alphaCoFact;
            limiter = "maxAlphaCo";
        }
        if (tensionCoFact < maxDeltaTFact)
        {
            maxDeltaTFact = tensionCoFact;
            limiter = "maxTensionCo";
        }

        // The stock damping of the growth
        const scalar deltaTFact =
            min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);
        if (deltaTFact < maxDeltaTFact)
        {
            limiter = "growth";
        }

        scalar deltaT = deltaTFact*runTime.deltaTValue();
        if (maxDeltaT < deltaT)
        {
            deltaT = maxDeltaT;
            limiter = "maxDeltaT";
        }

        runTime.setDeltaT(deltaT);

        Info<< "deltaT = " << runTime.deltaTValue()
            << " limited by " << limiter << endl;
    }
}
