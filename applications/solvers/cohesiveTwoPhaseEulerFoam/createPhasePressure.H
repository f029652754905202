// The implicit phase-pressure diffusivity pPrimeByA of the alpha equation is
// carried from one time step to the next (it is built in pEqn and used by
// the next fluid.solve()); it is written with the fields and read back so
// that a restart continues exactly.
surfaceScalarField pPrimeByA
(
    IOobject
    (
        "pPrimeByA",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimViscosity, Zero)
);

if (implicitPhasePressure)
{
    pPrimeByA.writeOpt() = IOobject::AUTO_WRITE;

    if (pPrimeByA.headerOk())
    {
        Info<< "Reading pPrimeByA for the implicit phase pressure" << nl
            << endl;
        fluid.pPrimeByA() = tmp<surfaceScalarField>(new surfaceScalarField(pPrimeByA));
    }
}
