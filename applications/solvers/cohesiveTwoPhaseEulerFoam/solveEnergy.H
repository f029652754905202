/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

// The energy equations of the PIMPLE loop, or for an isothermal bed
// (PIMPLE { solveEnergy no; }, createIsothermalState.H) only the densities
// at the fixed temperature from the current p, where the energy path has
// thermo.correct().
//
// Why not thermo.correct() without the energy solve: it recomputes T from
// the unchanged he by a Newton iteration that stops at its tolerance, so T
// drifts with p (~1e-6 relative, measured).  Why the densities must still
// be reset: the pressure equation updates them by psi (p_rgh - p_rgh_0)
// only, which misses the psi gh change of rho_mixture in p = p_rgh +
// rho gh (about 1e-8 of rho.air after 40 steps of the stock fluidisedBed,
// up to ~1e-2 across a bubbling bed's height if never reset).
// What an isothermal bed neglects is the energy equations' compression
// work, interphase heat exchange and the potential-energy term.
if (solveEnergy)
{
    #include "EEqns.H"
}
else
{
    rho1 = rhoIso1Ptr() + psi1*p;
    rho2 = rhoIso2Ptr() + psi2*p;
}
