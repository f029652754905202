/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Global
    Foam::Rtau

Description
    R_tau = tau_shear/tau_y, the one definition for the model (the field
    Rtau.<phase> of both platforms' cohesiveKineticTheory) and for the
    function objects that form R_tau from given tauShear/tauYield fields.

    A cell without yield stress (tau_y <= 0, no cohesion) gets RtauLarge, a
    large finite value far above 1, so that it never counts as R_tau < 1
    and falls in the overflow bin of any R_tau histogram, while sums and
    outputs of R_tau stay finite; every ratio is capped at it too.
    RtauLarge equals OpenFOAM's GREAT in double precision (1e15), the value
    the function objects used before.

    Header only, like strictEntries.H (no library to link).

\*---------------------------------------------------------------------------*/

#ifndef Rtau_H
#define Rtau_H

#include "dimensionedScalar.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- R_tau where there is no yield stress, and its cap
constexpr scalar RtauLarge = 1e15;

//- tauShear/tauYield, RtauLarge where tauYield <= 0, capped at RtauLarge.
//  FieldType: a volScalarField or a volScalarField::Internal
template<class FieldType>
inline tmp<FieldType> Rtau(const FieldType& tauShear, const FieldType& tauYield)
{
    const dimensionedScalar tauSmall
    (
        "tauSmall", tauYield.dimensions(), compat::vSmall
    );
    const dimensionedScalar large
    (
        "RtauLarge", tauShear.dimensions()/tauYield.dimensions(), RtauLarge
    );
    return
        pos(tauYield)*min(tauShear/max(tauYield, tauSmall), large)
      + neg0(tauYield)*large;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
