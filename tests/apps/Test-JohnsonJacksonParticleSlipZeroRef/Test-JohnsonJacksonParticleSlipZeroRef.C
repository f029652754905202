/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Application
    Test-JohnsonJacksonParticleSlipZeroRef

Description
    Builds the wall condition of a patch (argument -patch) through each of
    its constructors (from a dictionary, from patch and field, by mapping,
    by copy) for a type (argument -type), after filling freed heap memory of
    the same size with 1e300 so that an uninitialised wall reference
    velocity shows, and prints one line per constructor
        ref <constructor> <max |refValue|>
    for tests/cpp/test_kineticTheoryBoundaryConditions.py.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "partialSlipFvPatchFields.H"
#include "directFvPatchFieldMapper.H"

#include <iomanip>
#include <iostream>

using namespace Foam;

// Leaves freed blocks the size of the patch's vector list holding 1e300, so
// that a list allocated next without initialisation is visibly not zero
static void dirtyHeap(const label n)
{
    // held together, then all freed: the next allocations of this size
    // take these blocks
    List<List<vector>> junk(64);
    for (List<vector>& block : junk)
    {
        block.setSize(n, vector::uniform(1e300));
    }
}

static scalar maxRef(const fvPatchVectorField& pf)
{
    // component-wise: mag() of the junk would overflow
    return cmptMax
    (
        gMax
        (
            cmptMag(refCast<const partialSlipFvPatchVectorField>(pf).refValue())
        )
    );
}

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addOption("patch", "name", "the wall patch");
    argList::addOption("type", "name", "the patch field type");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word patchName(args.get<word>("patch"));
    const word type(args.get<word>("type"));
    const label patchi = mesh.boundaryMesh().findPatchID(patchName);
    if (patchi < 0)
    {
        FatalErrorInFunction << "no patch " << patchName << exit(FatalError);
    }
    const fvPatch& patch = mesh.boundary()[patchi];

    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    );

    std::cout << std::setprecision(17);

    IStringStream spec
    (
        "type " + type
      + "; specularityCoefficient 0.01; value uniform (0 0 0);"
    );
    const dictionary dict(spec);

    dirtyHeap(patch.size());
    tmp<fvPatchVectorField> fromDict
    (
        fvPatchVectorField::New(patch, U.ref(), dict)
    );
    std::cout << "ref dictionary " << maxRef(fromDict()) << '\n';

    dirtyHeap(patch.size());
    tmp<fvPatchVectorField> fromPatch
    (
        fvPatchVectorField::New(type, patch, U.ref())
    );
    std::cout << "ref patch " << maxRef(fromPatch()) << '\n';

    dirtyHeap(patch.size());
    const labelList addressing(Foam::identity(patch.size()));
    const directFvPatchFieldMapper mapper(addressing);
    tmp<fvPatchVectorField> mapped
    (
        fvPatchVectorField::New(fromDict(), patch, U.ref(), mapper)
    );
    std::cout << "ref mapped " << maxRef(mapped()) << '\n';

    dirtyHeap(patch.size());
    tmp<fvPatchVectorField> copied(fromDict().clone());
    std::cout << "ref copy " << maxRef(copied()) << '\n';
    std::cout.flush();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
