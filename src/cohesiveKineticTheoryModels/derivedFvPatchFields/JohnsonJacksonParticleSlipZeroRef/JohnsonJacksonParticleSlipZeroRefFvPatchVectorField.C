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

\*---------------------------------------------------------------------------*/

#include "JohnsonJacksonParticleSlipZeroRefFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

// Every constructor that builds (rather than copies) the partialSlip base
// sets the wall reference velocity: the base leaves it uninitialised

Foam::JohnsonJacksonParticleSlipZeroRefFvPatchVectorField::
JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(p, iF)
{
    refValue() = Zero;
}


Foam::JohnsonJacksonParticleSlipZeroRefFvPatchVectorField::
JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(p, iF, dict)
{
    refValue() = Zero;
}


Foam::JohnsonJacksonParticleSlipZeroRefFvPatchVectorField::
JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
(
    const JohnsonJacksonParticleSlipZeroRefFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(ptf, p, iF, mapper)
{
    // Faces the mapper does not map (new faces) are also at rest
    refValue() = Zero;
}


Foam::JohnsonJacksonParticleSlipZeroRefFvPatchVectorField::
JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
(
    const JohnsonJacksonParticleSlipZeroRefFvPatchVectorField& ptf
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(ptf)
{}


Foam::JohnsonJacksonParticleSlipZeroRefFvPatchVectorField::
JohnsonJacksonParticleSlipZeroRefFvPatchVectorField
(
    const JohnsonJacksonParticleSlipZeroRefFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(ptf, iF)
{}


// ************************************************************************* //
