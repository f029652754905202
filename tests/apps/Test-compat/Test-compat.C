/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Application
    Test-compat

Description
    Reads the dictionary file given as the argument through src/compat
    (cohesiveFoamCompat.H) and prints one "key value" line per call, so that
    tests/cpp/test_compat.py checks that both platforms (v1912 and OpenFOAM-12)
    give the same answers:
        a, b       compat::getOrDefault<scalar> (present, absent: 7)
        n          compat::get<label>
        w          compat::readEntry of a word
        m          compat::Enum::get
        mDefault   compat::Enum::getOrDefault of an absent entry (winitzki)
        names      compat::Enum::names
        found      compat::Enum::found of "exact" and "bogus"
        value      compat::Enum::operator[](word) and back
        tmpNew     sum of compat::tmpNew<scalarField>(3, 2.5)
    An entry "bad" is read with compat::Enum::get: an unknown name there is a
    FatalIOError (non-zero exit) whose message lists the valid names.

\*---------------------------------------------------------------------------*/

#include "cohesiveFoamCompat.H"
#include "IFstream.H"
#include "scalarField.H"

#include <iostream>

using namespace Foam;

namespace
{

enum class method { winitzki, exact };

const compat::Enum<method> methodNames
({
    { method::winitzki, "winitzki" },
    { method::exact, "exact" },
});

const char* yesNo(const bool b)
{
    return b ? "yes" : "no";
}

} // End anonymous namespace


// compat::findObject and compat::timeName need a case: they are compiled
// here on both platforms, and run by the solver tests
const regIOobject* findG(const objectRegistry& db)
{
    return compat::findObject<regIOobject>(db, "g");
}

word timeNameOf(const Time& runTime)
{
    return compat::timeName(runTime);
}


int main(int argc, char* argv[])
{
    if (argc != 2)
    {
        std::cerr << "Usage: Test-compat <dictionary file>\n";
        return 2;
    }

    IFstream is(argv[1]);
    const dictionary dict(is);

    word w;
    compat::readEntry(dict, "w", w);

    const method m = methodNames.get("m", dict);
    const method mDefault =
        methodNames.getOrDefault("absent", dict, method::winitzki);

    Info<< "a " << compat::getOrDefault<scalar>(dict, "a", 0) << nl
        << "b " << compat::getOrDefault<scalar>(dict, "b", 7) << nl
        << "n " << compat::get<label>(dict, "n") << nl
        << "w " << w << nl
        << "m " << methodNames[m] << nl
        << "mDefault " << methodNames[mDefault] << nl
        << "names";
    // word by word: the two platforms write a list of words differently
    for (const word& name : methodNames.names())
    {
        Info<< ' ' << name;
    }
    Info<< nl
        << "found " << yesNo(methodNames.found("exact")) << ' '
        << yesNo(methodNames.found("bogus")) << nl
        << "value " << methodNames[methodNames["exact"]] << nl
        << "tmpNew "
        << sum(compat::tmpNew<scalarField>(label(3), scalar(2.5))()) << endl;

    if (dict.found("bad"))
    {
        methodNames.get("bad", dict);
        Info<< "bad accepted" << endl;
    }

    return 0;
}


// ************************************************************************* //
