/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Johnson & Jackson (1987), J. Fluid Mech. 176: the collisional partial
    slip; Jenike (1964), Bull. Utah Eng. Exp. Stn. 123: the wall cohesion
    c_w of a cohesive powder's wall yield locus.  The Johnson-Jackson value
    fraction is written in the form of v1912's JohnsonJacksonParticleSlip
    (the same quantities, the same order of operations).
-------------------------------------------------------------------------------
Namespace
    Foam::adhesiveWallLaw

Description
    The wall law of a cohesive powder, one source for the particle-wall
    condition adhesiveJohnsonJacksonSlip (the side walls, resolved) and the
    fvOption frontAndBackWallStress (the front and back walls of a
    pseudo-2D bed that a 2D mesh does not resolve).

    A partial-slip wall at distance coefficient d (1/distance of the wall
    from the cell value it acts on) exerts the shear stress
        tau_w = alpha rho nu d f |U_t|
    on the solids, U_t their tangential velocity and f the value fraction
    (f = 0 free slip, f = 1 no slip):
        f_JJ = c/(c + d),
        c    = pi alpha g0 phi sqrt(3 Theta)/(6 (nu - nu_fric) alphaMax)
    is Johnson and Jackson's collisional slip (specularity phi), and
        f_a  = c_w/(alpha rho nu d |U_t|),  c_w = wallAdhesion tau_y
    adds the wall cohesion, so that
        f = min(f_JJ + f_a, 1):
    the solids slip with the Johnson-Jackson stress plus c_w, or, where that
    would exceed the no-slip stress, the wall holds them.

SourceFiles
    adhesiveWallLaw.H (inline)

\*---------------------------------------------------------------------------*/

#ifndef adhesiveWallLaw_H
#define adhesiveWallLaw_H

#include "scalarField.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace adhesiveWallLaw
{

//- Johnson and Jackson's value fraction c/(c + d)
inline tmp<scalarField> johnsonJacksonFraction
(
    const scalar specularity,
    const scalar alphaMax,
    const scalarField& alpha,
    const scalarField& gs0,
    const scalarField& nu,
    const scalarField& nuFric,
    const scalarField& Theta,
    const scalarField& d
)
{
    const scalarField c
    (
        constant::mathematical::pi
       *alpha
       *gs0
       *specularity
       *sqrt(3*Theta)
       /max(6*(nu - nuFric)*alphaMax, SMALL)
    );

    return c/(c + d);
}


//- The no-slip wall's stress per unit of f and of |U_t|, alpha rho nu d
inline tmp<scalarField> noSlipStressPerSpeed
(
    const scalarField& alpha,
    const scalarField& rho,
    const scalarField& nu,
    const scalarField& d
)
{
    return alpha*rho*nu*d;
}


//- The value fraction of the wall cohesion wallAdhesion tau_y: tau_a over
//  the stress noSlipStressPerSpeed |U_t| of the no-slip wall (>= 1: the
//  wall alone holds the solids)
inline tmp<scalarField> adhesionFraction
(
    const scalar wallAdhesion,
    const scalarField& tauY,
    const scalarField& stressPerSpeed,
    const scalarField& magUt
)
{
    const scalarField stressPerF(stressPerSpeed*magUt);

    return wallAdhesion*max(tauY, scalar(0))/max(stressPerF, VSMALL);
}


//- The value fraction of both: min(f_slip + f_a, 1)
inline tmp<scalarField> valueFraction
(
    const scalarField& fSlip,
    const scalarField& fAdhesion
)
{
    return min(fSlip + fAdhesion, scalar(1));
}


} // End namespace adhesiveWallLaw
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
