/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Application
    Test-agglomerates

Description
    A stand-in solver for the in-run tests of the function objects
    (tests/cpp/test_agglomerates.py): it advances the time of a case and, at
    each new time, reads the fields named by -fields from that time's
    directory (written beforehand by the test) into registered fields, then
    writes the case, so that the controlDict's function objects execute and
    store their state exactly as in a solver run (restarts included).  No
    equation is solved, so a restart is exact by construction and any
    difference comes from the function objects.

Usage
    Test-agglomerates [-fields '(alpha.particles pTensile.particles ...)']

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addOption
    (
        "fields",
        "wordList",
        "the fields replayed, default"
        " (alpha.particles pTensile.particles pCompressive.particles)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    wordList names
    ({
        "alpha.particles", "pTensile.particles", "pCompressive.particles"
    });
    args.readListIfPresent("fields", names);

    PtrList<volScalarField> fields(names.size());
    forAll(names, i)
    {
        fields.set
        (
            i,
            new volScalarField
            (
                IOobject
                (
                    names[i],
                    runTime.timeName(),
                    mesh,
                    IOobject::MUST_READ,
                    IOobject::NO_WRITE
                ),
                mesh
            )
        );
    }

    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << endl;

        forAll(fields, i)
        {
            const volScalarField frame
            (
                IOobject
                (
                    names[i],
                    runTime.timeName(),
                    mesh,
                    IOobject::MUST_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                mesh
            );
            fields[i] == frame;
        }

        runTime.write();
    }

    Info<< "End" << endl;

    return 0;
}


// ************************************************************************* //
