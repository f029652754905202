/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Application
    Test-consistentLimitedSchemes

Description
    Evaluates limited interpolation schemes face by face on the case's mesh.
    Reads system/limiterTestDict:

        U          (1 0 0);         // uniform velocity; flux = U & Sf
        field      (...);           // one value per cell (scalar)
        schemes    ("limitedLinear 1" "consistentLimitedLinear 1" ...);

    and prints, for every internal face, one line
        row <face> <limiter of each scheme> <face value of each scheme>
    with 17 significant digits, so that
    tests/cpp/test_interpolationSchemes.py can compare the consistent schemes
    with OpenFOAM's on flat and non-flat fields.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "limitedSurfaceInterpolationScheme.H"

#include <iomanip>
#include <iostream>

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOdictionary testDict
    (
        IOobject
        (
            "limiterTestDict",
            runTime.system(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    const scalarField values(testDict.get<scalarField>("field"));
    if (values.size() != mesh.nCells())
    {
        FatalIOErrorInFunction(testDict)
            << "field has " << values.size() << " values for "
            << mesh.nCells() << " cells" << exit(FatalIOError);
    }

    volScalarField psi
    (
        IOobject("psi", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero),
        "zeroGradient"
    );
    psi.primitiveFieldRef() = values;
    psi.correctBoundaryConditions();

    const surfaceScalarField phi
    (
        IOobject("phi", runTime.timeName(), mesh),
        dimensionedVector("U", dimVelocity, testDict.get<vector>("U"))
      & mesh.Sf()
    );

    const List<string> schemes(testDict.get<List<string>>("schemes"));
    PtrList<surfaceScalarField> limiters(schemes.size());
    PtrList<surfaceScalarField> faceValues(schemes.size());
    forAll(schemes, i)
    {
        IStringStream spec(schemes[i]);
        tmp<limitedSurfaceInterpolationScheme<scalar>> scheme
        (
            limitedSurfaceInterpolationScheme<scalar>::New(mesh, phi, spec)
        );
        limiters.set(i, scheme().limiter(psi).ptr());
        faceValues.set(i, scheme().interpolate(psi).ptr());
    }

    std::cout << std::setprecision(17);
    for (label facei = 0; facei < mesh.nInternalFaces(); ++facei)
    {
        std::cout << "row " << facei;
        forAll(limiters, i)
        {
            std::cout << ' ' << limiters[i][facei];
        }
        forAll(faceValues, i)
        {
            std::cout << ' ' << faceValues[i][facei];
        }
        std::cout << '\n';
    }
    std::cout.flush();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
