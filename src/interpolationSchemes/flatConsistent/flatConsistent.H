/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Sweby (1984), SIAM J. Numer. Anal. 21: the TVD gradient ratio r.
-------------------------------------------------------------------------------
Class
    Foam::flatConsistent

Description
    Gradient-ratio functions r of the TVD limiters (Sweby 1984) that give the
    same limiter on both sides of every face, serial or parallel, where the
    field is flat across the face: flatConsistent<NVDTVD> for scalars (and
    other types limited on their magSqr), flatConsistent<NVDVTVDV> for the
    "V" schemes of vectors (limitedLinearV), which limit along the direction
    of the face difference.

    The ratio of the upwind-cell gradient to the face gradient,

        r = 2 (d & grad(phi)_C)/(phi_N - phi_P) - 1,

    is undefined where the field is flat across the face
    (phi_N - phi_P = 0).  OpenFOAM's NVDTVD returns +-1999 there, with the
    sign of the upwind gradient, which in a uniform region (the initial
    temperature of a bed, a zero granular temperature) is round-off of a
    Gauss sum whose sign depends on the order of the faces.  The two sides
    of a processor face then see opposite signs (the face's d and the face
    difference change sign, 0 does not), so one side takes the central
    weight and the other the upwind one, and every implicit convection
    matrix (fvm::div) is assembled differently in serial and in parallel.
    On twoPhaseEulerFoam's fluidisedBed this moves the granular temperature
    by 3e-2 (relative) after one step between 1 and 2 ranks, against 5e-8
    with upwind.

    For vectors, NVDVTVDV divides (phi_N - phi_P) & (d & grad(phi)_C) by
    |phi_N - phi_P|^2: where the velocity is uniform (a bed at rest or
    accelerating as a block) both are round-off.

    Here a face difference below a round-off threshold,

        |phi_N - phi_P| <= flatTol*max(|phi_P|, |phi_N|),   flatTol = 1e-10,

    counts as flat and gives r = 1, the smooth-field value (central weight
    for every TVD limiter).  Elsewhere r is the base class's.  The
    interpolated face value is unaffected (on a flat face every weight gives
    the same value);
    only the implicit weights of flat faces change, and they become
    independent of round-off.

SourceFiles
    consistentLimitedSchemes.C

\*---------------------------------------------------------------------------*/

#ifndef flatConsistent_H
#define flatConsistent_H

#include "NVDTVD.H"
#include "NVDVTVDV.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class flatConsistent Declaration
\*---------------------------------------------------------------------------*/

template<class LimiterFunc>
class flatConsistent
:
    public LimiterFunc
{
public:

    typedef typename LimiterFunc::phiType phiType;
    typedef typename LimiterFunc::gradPhiType gradPhiType;

    //- Relative face difference below which a face counts as flat: far
    //  above the round-off of a difference (1e-16) and of a Gauss
    //  gradient, far below any difference a solution resolves
    static constexpr scalar flatTol = 1e-10;

    flatConsistent()
    {}


    //- True where the field is flat across the face
    static bool flat(const phiType& phiP, const phiType& phiN)
    {
        return mag(phiN - phiP) <= flatTol*max(mag(phiP), mag(phiN));
    }

    scalar r
    (
        const scalar faceFlux,
        const phiType& phiP,
        const phiType& phiN,
        const gradPhiType& gradcP,
        const gradPhiType& gradcN,
        const vector& d
    ) const
    {
        return
            flat(phiP, phiN)
          ? 1
          : LimiterFunc::r(faceFlux, phiP, phiN, gradcP, gradcN, d);
    }

    //- phict = 1 - (phi_N - phi_P)/(2 d & grad(phi)_C): its smooth-field
    //  value (r = 1 means d & grad(phi)_C = phi_N - phi_P) is 1/2
    scalar phict
    (
        const scalar faceFlux,
        const phiType& phiP,
        const phiType& phiN,
        const gradPhiType& gradcP,
        const gradPhiType& gradcN,
        const vector& d
    ) const
    {
        return
            flat(phiP, phiN)
          ? 0.5
          : LimiterFunc::phict(faceFlux, phiP, phiN, gradcP, gradcN, d);
    }
};


// The names the scheme macros paste into their type names
typedef flatConsistent<NVDTVD> NVDTVDflatConsistent;
typedef flatConsistent<NVDVTVDV> NVDVTVDVflatConsistent;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
