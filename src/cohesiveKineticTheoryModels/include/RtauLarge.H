/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Global
    Foam::RtauLarge

Description
    R_tau = tau_shear/tau_y of a cell without yield stress (tau_y <= 0, no
    cohesion): a large finite value, far above 1, so that such a cell never
    counts as R_tau < 1 and falls in the overflow bin of any R_tau
    histogram, while sums and outputs of R_tau stay finite.  The one
    definition for the model (the field Rtau.<phase>) and the function
    objects that form R_tau from given tauShear/tauYield fields.  Equal to
    OpenFOAM's GREAT in double precision (1e15), the value the function
    objects used before.

    Header only, like strictEntries.H (no library to link).

\*---------------------------------------------------------------------------*/

#ifndef RtauLarge_H
#define RtauLarge_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- R_tau where there is no yield stress
constexpr scalar RtauLarge = 1e15;

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
