/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | cohesiveFoam: cohesive-powder fluidization
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of cohesiveFoam, an extension of OpenFOAM.
    Distributed under the GNU General Public License v3 or later.

Class
    Foam::NVDVTVDVflatConsistent

Description
    The vector counterpart of NVDTVDflatConsistent, for the "V" schemes
    (limitedLinearV), which limit along the direction of the face
    difference.

    OpenFOAM's NVDVTVDV divides (phi_N - phi_P) & (d & grad(phi)_C) by
    |phi_N - phi_P|^2: where the velocity is uniform (a bed at rest or
    accelerating as a block) both are round-off and r, hence the implicit
    weight, is decided by round-off.  Here a face with
    |phi_N - phi_P| <= flatTol*max(|phi_P|, |phi_N|) gets the smooth-field
    r = 1; elsewhere r is NVDVTVDV's.

SourceFiles
    consistentLimitedSchemes.C

\*---------------------------------------------------------------------------*/

#ifndef NVDVTVDVflatConsistent_H
#define NVDVTVDVflatConsistent_H

#include "NVDVTVDV.H"
#include "NVDTVDflatConsistent.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class NVDVTVDVflatConsistent Declaration
\*---------------------------------------------------------------------------*/

class NVDVTVDVflatConsistent
:
    public NVDVTVDV
{
public:

    NVDVTVDVflatConsistent()
    {}


    //- True where the field is flat across the face
    static bool flat(const vector& phiP, const vector& phiN)
    {
        return
            mag(phiN - phiP)
         <= NVDTVDflatConsistent::flatTol*max(mag(phiP), mag(phiN));
    }

    scalar r
    (
        const scalar faceFlux,
        const vector& phiP,
        const vector& phiN,
        const tensor& gradcP,
        const tensor& gradcN,
        const vector& d
    ) const
    {
        if (flat(phiP, phiN))
        {
            return 1;
        }

        return NVDVTVDV::r(faceFlux, phiP, phiN, gradcP, gradcN, d);
    }

    scalar phict
    (
        const scalar faceFlux,
        const vector& phiP,
        const vector& phiN,
        const tensor& gradcP,
        const tensor& gradcN,
        const vector& d
    ) const
    {
        if (flat(phiP, phiN))
        {
            return 0.5;
        }

        return NVDVTVDV::phict(faceFlux, phiP, phiN, gradcP, gradcN, d);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
