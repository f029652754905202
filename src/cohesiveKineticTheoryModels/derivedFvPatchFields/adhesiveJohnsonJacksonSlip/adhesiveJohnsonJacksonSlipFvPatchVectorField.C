/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "adhesiveJohnsonJacksonSlipFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "strictEntries.H"
#include "adhesiveWallLaw.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        adhesiveJohnsonJacksonSlipFvPatchVectorField
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::adhesiveJohnsonJacksonSlipFvPatchVectorField::
adhesiveJohnsonJacksonSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    JohnsonJacksonParticleSlipZeroRefFvPatchVectorField(p, iF),
    wallAdhesion_(0)
{}


Foam::adhesiveJohnsonJacksonSlipFvPatchVectorField::
adhesiveJohnsonJacksonSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    JohnsonJacksonParticleSlipZeroRefFvPatchVectorField(p, iF, dict),
    wallAdhesion_
    (
        strictEntries::readBounded
        (
            dict, "wallAdhesion", strictEntries::bounds::finiteAtLeast(0)
        )
    )
{
    strictEntries::checkKnownEntries
    (
        dict,
        {"type", "value", "specularityCoefficient", "wallAdhesion",
         "patchType"},
        "the wall condition " + type() + " of patch " + p.name()
    );
}


Foam::adhesiveJohnsonJacksonSlipFvPatchVectorField::
adhesiveJohnsonJacksonSlipFvPatchVectorField
(
    const adhesiveJohnsonJacksonSlipFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    JohnsonJacksonParticleSlipZeroRefFvPatchVectorField(ptf, p, iF, mapper),
    wallAdhesion_(ptf.wallAdhesion_)
{}


Foam::adhesiveJohnsonJacksonSlipFvPatchVectorField::
adhesiveJohnsonJacksonSlipFvPatchVectorField
(
    const adhesiveJohnsonJacksonSlipFvPatchVectorField& ptf
)
:
    JohnsonJacksonParticleSlipZeroRefFvPatchVectorField(ptf),
    wallAdhesion_(ptf.wallAdhesion_)
{}


Foam::adhesiveJohnsonJacksonSlipFvPatchVectorField::
adhesiveJohnsonJacksonSlipFvPatchVectorField
(
    const adhesiveJohnsonJacksonSlipFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    JohnsonJacksonParticleSlipZeroRefFvPatchVectorField(ptf, iF),
    wallAdhesion_(ptf.wallAdhesion_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::adhesiveJohnsonJacksonSlipFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    // The Johnson-Jackson value fraction (the base marks the patch updated)
    JohnsonJacksonParticleSlipZeroRefFvPatchVectorField::updateCoeffs();

    if (wallAdhesion_ <= 0)
    {
        return;
    }

    const word& phase = internalField().group();
    const word tauYName(IOobject::groupName("tauYield", phase));
    if (!db().foundObject<volScalarField>(tauYName))
    {
        FatalErrorInFunction
            << type() << " on patch " << patch().name() << " of "
            << internalField().name() << ": no field " << tauYName
            << " (the yield stress of the cohesive kinetic theory): use it"
            << " with the cohesiveKineticTheory model, or set"
            << " wallAdhesion 0" << exit(FatalError);
    }

    const fvPatchScalarField& tauY =
        patch().lookupPatchField<volScalarField, scalar>(tauYName);
    const fvPatchScalarField& alpha =
        patch().lookupPatchField<volScalarField, scalar>
        (
            IOobject::groupName("alpha", phase)
        );
    const fvPatchScalarField& rho =
        patch().lookupPatchField<volScalarField, scalar>
        (
            IOobject::groupName("thermo:rho", phase)
        );
    const fvPatchScalarField& nut =
        patch().lookupPatchField<volScalarField, scalar>
        (
            IOobject::groupName("nut", phase)
        );

    // The tangential velocity of the wall cells
    const vectorField n(patch().nf());
    const vectorField Uc(patchInternalField());
    const scalarField magUt(mag(Uc - n*(n & Uc)));

    // The share of the no-slip wall's stress the adhesion takes (f_a >= 1:
    // the wall holds the solids), added to the Johnson-Jackson fraction
    valueFraction() = adhesiveWallLaw::valueFraction
    (
        valueFraction(),
        adhesiveWallLaw::adhesionFraction
        (
            wallAdhesion_,
            tauY,
            adhesiveWallLaw::noSlipStressPerSpeed
            (
                alpha, rho, nut, patch().deltaCoeffs()
            ),
            magUt
        )
    );
}


void Foam::adhesiveJohnsonJacksonSlipFvPatchVectorField::write
(
    Ostream& os
) const
{
    JohnsonJacksonParticleSlipZeroRefFvPatchVectorField::write(os);
    os.writeEntry("wallAdhesion", wallAdhesion_);
}


// ************************************************************************* //
