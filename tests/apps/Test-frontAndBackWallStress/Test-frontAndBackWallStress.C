/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Application
    Test-frontAndBackWallStress

Description
    Builds the fvOption frontAndBackWallStress of the case's
    constant/fvOptions (its first sub-dictionary) on uniform solids fields
    given as options (-alpha, -rho, -nu, -nuFric, -gs0, -Theta, -tauY, -Ux,
    -Uy and -alphaMax, the packed fraction its dictionary lookup finds),
    adds its sink to an empty momentum matrix of U.particles and prints
        K <sink coefficient of cell 0 [kg/m^3/s]>
        tau <wall stress of cell 0 [Pa]>
        uniform <1 if every cell has cell 0's K and tau, else 0>
    or, for an inactive option, "inactive 1",
    for tests/cpp/test_frontAndBackWallStress.py, which evaluates the wall
    law independently.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fvOption.H"
#include "IOdictionary.H"

#include <iomanip>
#include <iostream>

using namespace Foam;

int main(int argc, char *argv[])
{
    const wordList names
    {
        "alpha", "rho", "nu", "nuFric", "gs0", "Theta", "tauY", "Ux", "Uy",
        "alphaMax"
    };
    for (const word& name : names)
    {
        argList::addOption(name, "value", "uniform value of " + name);
    }

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const auto value = [&](const word& name)
    {
        return args.get<scalar>(name);
    };
    const auto field = [&](const word& name, const dimensionSet& dims)
    {
        return new volScalarField
        (
            IOobject
            (
                IOobject::groupName(name, "particles"),
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedScalar(name, dims, value(name)),
            zeroGradientFvPatchScalarField::typeName
        );
    };

    // Registered with the mesh, where the option looks them up
    autoPtr<volScalarField> alpha(field("alpha", dimless));
    autoPtr<volScalarField> rho(field("rho", dimDensity));
    autoPtr<volScalarField> nut(field("nu", dimViscosity));
    nut->rename("nut.particles");
    autoPtr<volScalarField> nuFric(field("nuFric", dimViscosity));
    autoPtr<volScalarField> gs0(field("gs0", dimless));
    autoPtr<volScalarField> Theta(field("Theta", sqr(dimVelocity)));
    autoPtr<volScalarField> tauY(field("tauY", dimPressure));
    tauY->rename("tauYield.particles");

    volVectorField U
    (
        IOobject
        (
            "U.particles",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector
        (
            "U", dimVelocity, vector(value("Ux"), value("Uy"), 0)
        ),
        zeroGradientFvPatchVectorField::typeName
    );

    IOdictionary turbulence
    (
        IOobject
        (
            "turbulenceProperties.particles",
            runTime.constant(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    );
    dictionary kineticTheoryCoeffs;
    kineticTheoryCoeffs.add("alphaMax", value("alphaMax"));
    dictionary RAS;
    RAS.add("kineticTheoryCoeffs", kineticTheoryCoeffs);
    turbulence.add("RAS", RAS);

    const IOdictionary options
    (
        IOobject
        (
            "fvOptions",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    const entry* optionEntry = nullptr;
    for (const entry& e : options)
    {
        if (e.isDict())
        {
            optionEntry = &e;
            break;
        }
    }
    if (!optionEntry)
    {
        FatalErrorInFunction
            << "no option in constant/fvOptions" << exit(FatalError);
    }

    autoPtr<fv::option> option
    (
        fv::option::New(optionEntry->keyword(), optionEntry->dict(), mesh)
    );

    if (!option->isActive())
    {
        std::cout << "inactive 1" << std::endl;
        return 0;
    }

    fvVectorMatrix eqn(U, dimDensity*dimVelocity*dimVolume/dimTime);
    option->addSup(alpha(), rho(), eqn, 0);

    // S = -K U on the right-hand side: diag = -K V
    const scalarField K(-eqn.diag()/mesh.V());
    const volScalarField& tau =
        mesh.lookupObject<volScalarField>("tauFrontAndBack.particles");

    const bool uniform =
        max(mag(K - K[0])) <= 1e-12*mag(K[0])
     && max(mag(tau.primitiveField() - tau[0])) <= 1e-12*mag(tau[0]);

    std::cout
        << std::setprecision(17)
        << "K " << K[0] << '\n'
        << "tau " << tau[0] << '\n'
        << "uniform " << (uniform ? 1 : 0) << std::endl;

    return 0;
}


// ************************************************************************* //
