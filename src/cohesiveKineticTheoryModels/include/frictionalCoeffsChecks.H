/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Global
    Foam::strictEntries::checkFrictionalCoeffs

Description
    The physical ranges of the coefficients of the selected frictional
    stress model (JohnsonJackson, Schaeffer, JohnsonJacksonSchaeffer: phi,
    alphaDeltaMin, Fr, eta, p), checked in its <model>Coeffs sub-dictionary
    of the kinetic-theory coefficients.  The stock models read them
    unchecked; the one checker of both platforms' cohesive kinetic theory
    (v1912's cohesiveKineticTheoryModel and OpenFOAM-12's).

    Header only, like strictEntries.H (no library to link).

\*---------------------------------------------------------------------------*/

#ifndef frictionalCoeffsChecks_H
#define frictionalCoeffsChecks_H

#include "strictEntries.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace strictEntries
{

//- Check the entries of <frictionalStressModel>Coeffs in \p dict that are
//  present (the stock defaults of those absent are not ours to check)
inline void checkFrictionalCoeffs(const dictionary& dict)
{
    const dictionary* fricPtr = compat::findDict
    (
        dict,
        compat::get<word>(dict, "frictionalStressModel") + "Coeffs"
    );
    if (!fricPtr)
    {
        return;
    }

    const dictionary& fric = *fricPtr;
    scalar value = 0;
    if (fric.readIfPresent("phi", value))
    {
        checkRange
        (
            fric, "phi", value, bounds(0, true, 90, true), "", "",
            "angle of internal friction [degrees]"
        );
    }
    if (fric.readIfPresent("alphaDeltaMin", value))
    {
        checkRange(fric, "alphaDeltaMin", value, bounds(0, true, 1, true));
    }
    if (fric.readIfPresent("Fr", value))
    {
        checkRange(fric, "Fr", value, bounds::atLeast(0));
    }
    if (fric.readIfPresent("eta", value))
    {
        checkRange(fric, "eta", value, bounds::above(0));
    }
    if (fric.readIfPresent("p", value))
    {
        checkRange(fric, "p", value, bounds::atLeast(0));
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace strictEntries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
