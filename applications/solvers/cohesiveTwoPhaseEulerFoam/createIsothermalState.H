/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

// Isothermal beds: PIMPLE { solveEnergy no; } skips both energy equations
// (solveEnergy.H); default yes, the stock solver's path.
//
// The densities then follow p at the fixed temperature as
//     rho_i = rhoIso_i + psi_i p,
// with rhoIso_i = rho_i(p, T) - psi_i p taken from the thermo before the
// restart state replaces its density (the thermo has just evaluated its
// equation of state: perfectGas gives rhoIso = 0 to round-off, rhoConst
// rho0).  Exact for the equations of state linear in p at fixed T.
const bool solveEnergy
(
    strictEntries::readSwitch(pimple.dict(), "solveEnergy", true)
);

autoPtr<volScalarField> rhoIso1Ptr;
autoPtr<volScalarField> rhoIso2Ptr;

if (!solveEnergy)
{
    Info<< "Energy equations: not solved (solveEnergy no: isothermal)"
        << nl << endl;
    rhoIso1Ptr.reset(new volScalarField("rhoIso1", rho1 - psi1*p));
    rhoIso2Ptr.reset(new volScalarField("rhoIso2", rho2 - psi2*p));
}
else
{
    Info<< "Energy equations: solved" << nl << endl;
}
