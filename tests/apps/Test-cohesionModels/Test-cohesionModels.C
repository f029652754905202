/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Application
    Test-cohesionModels

    The same application on both platforms (Make/options): on OpenFOAM-12
    the closures and Lambert W are in its one libcohesiveKineticTheoryModels
    (src/multiphaseEuler).  No comment in Make/options: v1912's wmake passes
    it through the C preprocessor, which refuses a '#' comment.

Description
    Evaluates a cohesion model cell by cell on the case's mesh.  Reads
    system/cohesionTestDict:

        alphaMax   0.63;            // of the kinetic theory
        rho        1500;            // particle density [kg/m^3]
        d          148e-6;          // particle diameter [m]
        g          9.81;            // |g| [m/s^2]
        model      { cohesionModel Gu; GuCoeffs { ... } }
        alpha      (...);           // one value per cell
        Theta      (...);
        gammaDot   (...);

    and prints, one line per cell starting with 'row', 17 significant digits:
        alpha Theta gammaDot sigmaC tauY WbyX muCoh pTensile pForceChain
        pCoh pPrime dissipationCoeff
    so that tests/cpp/test_cohesionModels.py can check every closure against
    hand-computed values and the derivative against finite differences.
    A bad model dictionary ends in the model's own FatalIOError.

    The same source builds on OpenFOAM-12 (src/compat; Make/options picks
    the libraries by WM_PROJECT_VERSION), so that both platforms' closures
    can be compared row by row (tests/cpp/test_openfoam12_port.py).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "volFields.H"
#include "cohesionModel.H"

#include <iomanip>
#include <iostream>

using namespace Foam;

// A field on the mesh from a list of cell values (zero-gradient boundaries)
static volScalarField cellField
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims,
    const scalarField& values
)
{
    volScalarField f
    (
        IOobject(name, compat::timeName(mesh.time()), mesh),
        mesh,
        dimensionedScalar(dims, Zero),
        "zeroGradient"
    );
    f.primitiveFieldRef() = values;
    f.correctBoundaryConditions();
    return f;
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"
    #include "createTime.H"

    // The mesh of the case (createMesh.H differs between the platforms)
    fvMesh mesh
    (
        IOobject
        (
            fvMesh::defaultRegion,
            compat::timeName(runTime),
            runTime,
            IOobject::MUST_READ
        )
    );

    IOdictionary testDict
    (
        IOobject
        (
            "cohesionTestDict",
            runTime.system(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    const label n = mesh.nCells();
    auto readCells = [&](const word& key)
    {
        scalarField values(compat::get<scalarField>(testDict, key));
        if (values.size() != n)
        {
            FatalIOErrorInFunction(testDict)
                << key << " has " << values.size() << " values for " << n
                << " cells" << exit(FatalIOError);
        }
        return values;
    };

    const volScalarField alpha
    (
        cellField(mesh, "alpha", dimless, readCells("alpha"))
    );
    const volScalarField Theta
    (
        cellField(mesh, "Theta", sqr(dimVelocity), readCells("Theta"))
    );
    const volScalarField gammaDot
    (
        cellField(mesh, "gammaDot", inv(dimTime), readCells("gammaDot"))
    );
    const volScalarField rho
    (
        cellField
        (
            mesh,
            "rho",
            dimDensity,
            scalarField(n, compat::get<scalar>(testDict, "rho"))
        )
    );
    const volScalarField d
    (
        cellField
        (
            mesh,
            "d",
            dimLength,
            scalarField(n, compat::get<scalar>(testDict, "d"))
        )
    );
    const dimensionedScalar magG
    (
        "magG", dimAcceleration, compat::get<scalar>(testDict, "g")
    );
    const dimensionedScalar alphaMax
    (
        "alphaMax", dimless, compat::get<scalar>(testDict, "alphaMax")
    );

    autoPtr<kineticTheoryModels::cohesionModel> model
    (
        kineticTheoryModels::cohesionModel::New
        (
            testDict.subDict("model"),
            alphaMax
        )
    );

    const volScalarField sigmaC(model->sigmaC(rho, d, magG));
    const volScalarField tauY(model->tauYield(alpha, sigmaC));
    const volScalarField WbyX(model->WbyX(Theta, rho, tauY));
    const volScalarField muCoh(model->viscosity(tauY, WbyX, gammaDot));
    const volScalarField pT(model->pTensile(alpha, sigmaC));
    const volScalarField pFC(model->pForceChain(alpha, sigmaC));
    const volScalarField pCoh(model->pressure(alpha, sigmaC));
    const volScalarField pPrime(model->pressurePrime(alpha, sigmaC));
    const volScalarField K(model->dissipationCoeff(tauY, WbyX, d));

    std::cout << std::setprecision(17);
    forAll(alpha, celli)
    {
        std::cout << "row ";
        for
        (
            const volScalarField* f
          : {&alpha, &Theta, &gammaDot, &sigmaC, &tauY, &WbyX, &muCoh, &pT,
             &pFC, &pCoh, &pPrime, &K}
        )
        {
            std::cout << (*f)[celli] << ' ';
        }
        std::cout << '\n';
    }

    return 0;
}
