/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    This file is derivative work of OpenFOAM: it follows, in OpenFOAM v1912,
        src/finiteVolume/interpolation/surfaceInterpolation/limitedSchemes/
        limitedLinear/limitedLinear.C
    and its vanLeer, MUSCL and Minmod namesakes (Copyright (C) 2011-2012
    OpenFOAM Foundation).

Provenance
    Sweby (1984), SIAM J. Numer. Anal. 21: TVD limiters; van Leer (1974,
    1979): vanLeer and MUSCL.
-------------------------------------------------------------------------------
Description
    TVD schemes whose limiter is the same on both sides of every face where
    the field is flat across it (flatConsistent), so that serial and
    decomposed runs assemble the same implicit convection matrices.  They
    take the same arguments as their OpenFOAM namesakes:

        div(alphaRhoPhi.particles,Theta.particles)
            Gauss consistentLimitedLinear 1;
        "div\(phi,alpha.*\)"    Gauss consistentVanLeer;
        "div\(phi.*,U.*\)"      Gauss consistentLimitedLinearV 1;

    OpenFOAM's own limiter classes are used unchanged; only the gradient
    ratio r they are given differs, and only on flat faces.

\*---------------------------------------------------------------------------*/

#include "LimitedScheme.H"
#include "limitedLinear.H"
#include "vanLeer.H"
#include "MUSCL.H"
#include "Minmod.H"
#include "flatConsistent.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// Every value type of OpenFOAM's makeLimitedSurfaceInterpolationScheme, the
// non-scalar ones limited on their magSqr as there
#define makeConsistentLimitedScheme(SS, LIMITER)                              \
    makeLimitedSurfaceInterpolationTypeScheme                                  \
        (SS, LIMITER, NVDTVDflatConsistent, magSqr, scalar)                    \
    makeLimitedSurfaceInterpolationTypeScheme                                  \
        (SS, LIMITER, NVDTVDflatConsistent, magSqr, vector)                    \
    makeLimitedSurfaceInterpolationTypeScheme                                  \
        (SS, LIMITER, NVDTVDflatConsistent, magSqr, sphericalTensor)           \
    makeLimitedSurfaceInterpolationTypeScheme                                  \
        (SS, LIMITER, NVDTVDflatConsistent, magSqr, symmTensor)                \
    makeLimitedSurfaceInterpolationTypeScheme                                  \
        (SS, LIMITER, NVDTVDflatConsistent, magSqr, tensor)

namespace Foam
{
    makeConsistentLimitedScheme(consistentLimitedLinear, limitedLinearLimiter)
    makeConsistentLimitedScheme(consistentVanLeer, vanLeerLimiter)
    makeConsistentLimitedScheme(consistentMUSCL, MUSCLLimiter)
    makeConsistentLimitedScheme(consistentMinmod, MinmodLimiter)

    // limited along the direction of the face difference, vectors only
    makeLimitedSurfaceInterpolationTypeScheme
    (
        consistentLimitedLinearV,
        limitedLinearLimiter,
        NVDVTVDVflatConsistent,
        null,
        vector
    )
}

// ************************************************************************* //
