/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "cohesiveKineticTheorySource.H"
#include "cohesiveKineticTheoryModel.H"
#include "strictEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(cohesiveKineticTheorySource, 0);
    addToRunTimeSelectionTable
    (
        fvModel,
        cohesiveKineticTheorySource,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::cohesiveKineticTheorySource::cohesiveKineticTheorySource
(
    const word& name,
    const word& modelType,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    fvModel(name, modelType, mesh, dict),
    phaseName_(compat::get<word>(dict, "phase"))
{
    strictEntries::checkKnownEntries
    (
        dict,
        {"type", "libs", "phase"},
        "fvModel " + typeName
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::fv::cohesiveKineticTheorySource::addSupFields() const
{
    return wordList(1, IOobject::groupName("Theta", phaseName_));
}


void Foam::fv::cohesiveKineticTheorySource::addSup
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volScalarField& field,
    fvMatrix<scalar>& eqn
) const
{
    // Looked up here, not on construction: fvModels may be read before the
    // phases' momentum transport models exist
    const phaseCompressible::momentumTransportModel& transport =
        mesh().lookupType<phaseCompressible::momentumTransportModel>
        (
            phaseName_
        );

    if (!isA<RASModels::cohesiveKineticTheoryModel>(transport))
    {
        FatalErrorInFunction
            << "fvModel " << name() << " (" << typeName << ") adds the"
            << " cohesive terms of the RAS model "
            << RASModels::cohesiveKineticTheoryModel::typeName
            << ", but phase " << phaseName_ << " uses " << transport.type()
            << exit(FatalError);
    }

    refCast<const RASModels::cohesiveKineticTheoryModel>(transport)
        .addThetaSource(alpha, rho, field, eqn);
}


// ************************************************************************* //
