/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "frontAndBackWallStress.H"
#include "adhesiveWallLaw.H"
#include "strictEntries.H"
#include "fvMatrices.H"
#include "fvmSup.H"
#include "IOdictionary.H"
#include "zeroGradientFvPatchFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(frontAndBackWallStress, 0);

    addToRunTimeSelectionTable
    (
        option,
        frontAndBackWallStress,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fv::frontAndBackWallStress::readCoeffs(const dictionary& dict)
{
    const word what("the fvOption " + name_ + " (" + typeName + ")");
    const wordList coeffNames
    {
        "phase", "depth", "specularityCoefficient", "wallAdhesion"
    };

    // Entries flat in the option's dictionary, or in its <type>Coeffs
    const word coeffsName(modelType_ + "Coeffs");
    if (dict.found(coeffsName))
    {
        strictEntries::checkKnownEntries
        (
            dict, {"type", "active", coeffsName}, what
        );
        strictEntries::checkKnownEntries(coeffs_, coeffNames, what);
    }
    else
    {
        wordList valid(coeffNames);
        valid.append(wordList({"type", "active"}));
        strictEntries::checkKnownEntries(dict, valid, what);
    }

    const word phaseName(compat::get<word>(coeffs_, "phase"));
    if (phaseName != phaseName_)
    {
        FatalIOErrorInFunction(coeffs_)
            << what << ": the phase cannot change during a run ("
            << phaseName_ << " to " << phaseName << ")" << exit(FatalIOError);
    }

    // The depth: the 2D mesh's thickness, which sets its cell volumes,
    // unless given (a mesh of unit thickness, say)
    const scalar thickness = mesh_.bounds().span() & normal_;
    depth_ = strictEntries::readBoundedOptional<scalar>
    (
        coeffs_, "depth", thickness, strictEntries::bounds::finiteAbove(0),
        " (the distance between the front and back walls [m])"
    );
    specularity_ = strictEntries::readBounded
    (
        coeffs_, "specularityCoefficient",
        strictEntries::bounds(0, false, 1, false)
    );
    wallAdhesion_ = strictEntries::readBounded
    (
        coeffs_, "wallAdhesion", strictEntries::bounds::finiteAtLeast(0)
    );
}


void Foam::fv::frontAndBackWallStress::setNormal()
{
    // An inactive option writes nothing
    tauWall_.writeOpt() = active_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;

    normal_ = Zero;
    const Vector<label>& geometricD = mesh_.geometricD();
    const bool twoD = mesh_.nGeometricD() == 2 && mesh_.nSolutionD() == 2;
    if (twoD)
    {
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (geometricD[d] == -1)
            {
                normal_[d] = 1;
            }
        }
    }
    else if (active_)
    {
        // The walls stand for the depth a 2D mesh leaves out: a mesh that
        // resolves it (pseudo-2D, 3D) has them already, an axisymmetric one
        // has none
        FatalIOErrorInFunction(dict_)
            << "the fvOption " << name_ << " (" << typeName << ") stands for"
            << " the front and back walls on a 2D mesh (front and back"
            << " empty), but the mesh has " << mesh_.nGeometricD()
            << " geometric directions: one that resolves the depth has the"
            << " walls already (set active no, or remove the option)"
            << exit(FatalIOError);
    }
}


const Foam::volScalarField& Foam::fv::frontAndBackWallStress::phaseField
(
    const word& name
) const
{
    const word fieldName(IOobject::groupName(name, phaseName_));
    if (!mesh_.foundObject<volScalarField>(fieldName))
    {
        FatalErrorInFunction
            << "the fvOption " << name_ << " (" << typeName << "): no field "
            << fieldName << "; the walls' law needs the kinetic theory of"
            << " phase " << phaseName_ << " (cohesiveKineticTheory, or"
            << " kineticTheory with wallAdhesion 0)" << exit(FatalError);
    }
    return mesh_.lookupObject<volScalarField>(fieldName);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::frontAndBackWallStress::frontAndBackWallStress
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, dict, mesh),
    phaseName_(compat::get<word>(coeffs_, "phase")),
    depth_(0),
    specularity_(0),
    wallAdhesion_(0),
    normal_(Zero),
    tauWall_
    (
        IOobject
        (
            IOobject::groupName("tauFrontAndBack", phaseName_),
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("tauFrontAndBack", dimPressure, 0),
        zeroGradientFvPatchScalarField::typeName
    )
{
    setNormal();

    readCoeffs(dict_);

    fieldNames_ = wordList(1, IOobject::groupName("U", phaseName_));
    applied_.setSize(fieldNames_.size(), false);

    Info<< "    front and back walls of phase " << phaseName_ << ": depth "
        << depth_ << " m, normal " << normal_ << ", specularity "
        << specularity_ << ", wallAdhesion " << wallAdhesion_ << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField::Internal>
Foam::fv::frontAndBackWallStress::sinkCoeff
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volVectorField& U
)
{
    const volScalarField& nu = phaseField("nut");

    // The packed fraction, where v1912's Johnson-Jackson walls read it
    const scalar alphaMax = compat::get<scalar>
    (
        mesh_.lookupObject<IOdictionary>
        (
            IOobject::groupName("turbulenceProperties", phaseName_)
        ).subDict("RAS").subDict("kineticTheoryCoeffs"),
        "alphaMax"
    );

    // The distance coefficient of the plane Poiseuille profile's wall
    const scalarField d(mesh_.nCells(), 6/depth_);
    const vectorField& Uc = U.primitiveField();
    const scalarField magUt(mag(Uc - normal_*(normal_ & Uc)));
    const scalarField stressPerSpeed
    (
        adhesiveWallLaw::noSlipStressPerSpeed
        (
            alpha.primitiveField(),
            rho.primitiveField(),
            nu.primitiveField(),
            d
        )
    );

    scalarField f
    (
        adhesiveWallLaw::johnsonJacksonFraction
        (
            specularity_,
            alphaMax,
            alpha.primitiveField(),
            phaseField("gs0").primitiveField(),
            nu.primitiveField(),
            phaseField("nuFric").primitiveField(),
            phaseField("Theta").primitiveField(),
            d
        )
    );
    if (wallAdhesion_ > 0)
    {
        f = adhesiveWallLaw::valueFraction
        (
            f,
            adhesiveWallLaw::adhesionFraction
            (
                wallAdhesion_,
                phaseField("tauYield").primitiveField(),
                stressPerSpeed,
                magUt
            )
        );
    }

    tauWall_.primitiveFieldRef() = stressPerSpeed*f*magUt;
    tauWall_.correctBoundaryConditions();

    tmp<volScalarField::Internal> tK
    (
        new volScalarField::Internal
        (
            IOobject
            (
                IOobject::groupName(typeName + ":K", phaseName_),
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar("K", dimDensity/dimTime, 0)
        )
    );
    tK.ref().field() = (2/depth_)*stressPerSpeed*f;

    return tK;
}


void Foam::fv::frontAndBackWallStress::addSup
(
    const volScalarField& alpha,
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    const volVectorField& U = eqn.psi();
    const tmp<volScalarField::Internal> tK(sinkCoeff(alpha, rho, U));

    // The walls' stress against the velocity, implicit in it: S = -K U
    eqn -= fvm::Sp(tK(), U);
}


void Foam::fv::frontAndBackWallStress::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    FatalErrorInFunction
        << "the fvOption " << name_ << " (" << typeName << ") acts on the"
        << " momentum equation of phase " << phaseName_ << " of a two-fluid"
        << " solver (cohesiveTwoPhaseEulerFoam, twoPhaseEulerFoam), not on "
        << eqn.psi().name() << " of this solver" << exit(FatalError);
}


void Foam::fv::frontAndBackWallStress::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    addSup(eqn, fieldi);
}


bool Foam::fv::frontAndBackWallStress::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }
    setNormal();
    readCoeffs(dict);
    return true;
}


// ************************************************************************* //
