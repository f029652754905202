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
        JohnsonJacksonParticleSlipFvPatchVectorField.C
    (Copyright (C) 2014-2016 OpenFOAM Foundation).

Provenance
    Johnson & Jackson (1987), J. Fluid Mech. 176: the partial-slip wall
    condition.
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
