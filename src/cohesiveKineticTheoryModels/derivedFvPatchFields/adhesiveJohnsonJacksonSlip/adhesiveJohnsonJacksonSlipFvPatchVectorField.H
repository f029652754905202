/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Johnson & Jackson (1987), J. Fluid Mech. 176: the collisional partial
    slip (the base class); Jenike (1964), Bull. Utah Eng. Exp. Stn. 123:
    the wall yield locus of a cohesive powder, tau_w = c_w + tan(phi_w)
    sigma_n, whose wall cohesion (adhesion) c_w this condition adds.
-------------------------------------------------------------------------------
Class
    Foam::adhesiveJohnsonJacksonSlipFvPatchVectorField

Description
    The particle-velocity wall condition JohnsonJacksonParticleSlipZeroRef
    plus the adhesion of a cohesive powder to the wall: a shear stress of
    magnitude tau_a = wallAdhesion tau_y against the slip, tau_y the yield
    stress of the cohesive kinetic theory at the wall (field
    tauYield.<phase>).  A powder adheres to a wall as it coheres, the wall
    cohesion c_w of Jenike's wall yield locus being a fraction of the
    powder's own cohesion; wallAdhesion is that fraction, 0 giving the
    Johnson-Jackson condition exactly.  The wall friction tan(phi_w)
    sigma_n is not included.

    The stress of the wall face on the solids is
        alpha rho nu_t deltaCoeffs f |U_t|,
    U_t the tangential velocity of the cell next to the wall and f the
    value fraction of the partial slip (U_w = (1 - f) U_t).  The adhesion
    adds the value fraction that gives tau_a,
        f_a = tau_a/(alpha rho nu_t deltaCoeffs |U_t|),
    to the Johnson-Jackson one, f_JJ, and
        f = min(f_JJ + f_a, 1):
    the solids slip with the Johnson-Jackson stress plus tau_a, or, where
    that would take more than the no-slip stress, the wall holds them
    (f = 1, no slip).  This is the Coulomb law of a yield stress at the
    wall, explicit in U_t (the velocity of the previous evaluation); the
    law is adhesiveWallLaw.H's, shared with the fvOption
    frontAndBackWallStress (the same walls' stress on a 2D mesh).

    Why: on Johnson-Jackson walls of specularity 0.01 a strongly cohesive
    bed lifts off the distributor as one rigid plug (the wall shear is
    about 2 Pa against the about 180 Pa per wall that would carry the
    bed, docs/model-identification.md); a cohesive powder is held by its
    adhesion to the walls.

    Usage, in 0/U.particles:
    \verbatim
    walls
    {
        type                    adhesiveJohnsonJacksonSlip;
        specularityCoefficient  0.01;   // [0, 1]
        wallAdhesion            0.1;    // c_w/tau_y, >= 0
        value                   uniform (0 0 0);
    }
    \endverbatim

    References:
    \verbatim
        Johnson, P. C., Jackson, R. (1987).  Frictional-collisional
        constitutive relations for granular materials, with application to
        plane shearing.  J. Fluid Mech. 176, 67-93.
        Jenike, A. W. (1964).  Storage and flow of solids.  Bulletin 123,
        Utah Engineering Experiment Station.
    \endverbatim

SourceFiles
    adhesiveJohnsonJacksonSlipFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef adhesiveJohnsonJacksonSlipFvPatchVectorField_H
#define adhesiveJohnsonJacksonSlipFvPatchVectorField_H

#include "JohnsonJacksonParticleSlipZeroRefFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
          Class adhesiveJohnsonJacksonSlipFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class adhesiveJohnsonJacksonSlipFvPatchVectorField
:
    public JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
{
    // Private Data

        //- Wall cohesion over the powder's yield stress, c_w/tau_y
        scalar wallAdhesion_;


public:

    //- Runtime type information
    TypeName("adhesiveJohnsonJacksonSlip");


    // Constructors

        //- Construct from patch and internal field
        adhesiveJohnsonJacksonSlipFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        );

        //- Construct from patch, internal field and dictionary
        adhesiveJohnsonJacksonSlipFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const dictionary& dict
        );

        //- Construct by mapping onto a new patch
        adhesiveJohnsonJacksonSlipFvPatchVectorField
        (
            const adhesiveJohnsonJacksonSlipFvPatchVectorField& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        );

        //- Construct as copy
        adhesiveJohnsonJacksonSlipFvPatchVectorField
        (
            const adhesiveJohnsonJacksonSlipFvPatchVectorField& ptf
        );

        //- Construct as copy setting internal field reference
        adhesiveJohnsonJacksonSlipFvPatchVectorField
        (
            const adhesiveJohnsonJacksonSlipFvPatchVectorField& ptf,
            const DimensionedField<vector, volMesh>& iF
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new adhesiveJohnsonJacksonSlipFvPatchVectorField(*this)
            );
        }

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new adhesiveJohnsonJacksonSlipFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- The Johnson-Jackson value fraction plus the adhesion's
        virtual void updateCoeffs();

        //- Write, with wallAdhesion
        virtual void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
