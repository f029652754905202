/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    This file is derivative work of OpenFOAM: it follows, in OpenFOAM v1912,
        applications/solvers/multiphase/twoPhaseEulerFoam/
        phaseCompressibleTurbulenceModels/kineticTheoryModels/
        derivedFvPatchFields/JohnsonJacksonParticleSlip/
        JohnsonJacksonParticleSlipFvPatchVectorField.H
    (Copyright (C) 2014-2015 OpenFOAM Foundation).

Provenance
    Johnson & Jackson (1987), J. Fluid Mech. 176: the partial-slip wall
    condition.
-------------------------------------------------------------------------------
Class
    Foam::JohnsonJacksonParticleSlipZeroRefFvPatchVectorField

Description
    Johnson and Jackson's (1987) partial-slip wall condition for the particle
    velocity, OpenFOAM v1912's JohnsonJacksonParticleSlip with its reference
    (wall) velocity set to zero.

    The wall value is the partial-slip blend
        U_w = (1 - f) (I - n n) & U_c + f U_ref,
        f = c/(c + deltaCoeffs),
        c = pi alpha g0 phi' sqrt(3 Theta)/(6 nu alphaMax),
    with U_ref = 0 (a wall at rest).  v1912's class constructs its
    partialSlip base with the (patch, internal field) constructor, which
    allocates U_ref without initialising it, and never sets it: once Theta
    is positive (from the second time step) U_w carries whatever was in that
    memory.  Measured on the liBed2D tutorial: in serial the values were
    ~1e-310 (harmless); on 2 ranks one rank had up to 3.6e280 and the run
    ended in a floating-point exception at the second step, and another
    layout gave a wall velocity of 1 m/s on some faces that went unnoticed.
    A normal component of U_ref also lets solids through the wall.

    Usage, in 0/U.particles (same entries as JohnsonJacksonParticleSlip):
    \verbatim
    walls
    {
        type                    JohnsonJacksonParticleSlipZeroRef;
        specularityCoefficient  0.01;
        value                   uniform (0 0 0);
    }
    \endverbatim

    Reference:
        Johnson, P. C., Jackson, R. (1987).  Frictional-collisional
        constitutive relations for granular materials, with application to
        plane shearing.  J. Fluid Mech. 176, 67-93.

SourceFiles
    JohnsonJacksonParticleSlipZeroRefFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef JohnsonJacksonParticleSlipZeroRefFvPatchVectorField_H
#define JohnsonJacksonParticleSlipZeroRefFvPatchVectorField_H

#include "JohnsonJacksonParticleSlipFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
         Class JohnsonJacksonParticleSlipZeroRefFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
:
    public JohnsonJacksonParticleSlipFvPatchVectorField
{
public:

    //- Runtime type information
    TypeName("JohnsonJacksonParticleSlipZeroRef");


    // Constructors

        //- Construct from patch and internal field
        JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        );

        //- Construct from patch, internal field and dictionary
        JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const dictionary& dict
        );

        //- Construct by mapping onto a new patch
        JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
        (
            const JohnsonJacksonParticleSlipZeroRefFvPatchVectorField& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        );

        //- Construct as copy
        JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
        (
            const JohnsonJacksonParticleSlipZeroRefFvPatchVectorField& ptf
        );

        //- Construct as copy setting internal field reference
        JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
        (
            const JohnsonJacksonParticleSlipZeroRefFvPatchVectorField& ptf,
            const DimensionedField<vector, volMesh>& iF
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new JohnsonJacksonParticleSlipZeroRefFvPatchVectorField(*this)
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
                new JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
                (
                    *this,
                    iF
                )
            );
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
