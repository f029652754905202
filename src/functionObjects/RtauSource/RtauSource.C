/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "RtauSource.H"
#include "cohesivePhaseFunctionObject.H"
#include "strictEntries.H"
#include "Rtau.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::compat::Enum<Foam::functionObjects::RtauSource::cellSet>
Foam::functionObjects::RtauSource::cellSetNames
({
    { cellSet::bed, "bed" },
    { cellSet::all, "all" },
});


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::wordList Foam::functionObjects::RtauSource::entries()
{
    return wordList({"Rtau", "tauShear", "tauYield"});
}


Foam::functionObjects::RtauSource::cellSet
Foam::functionObjects::RtauSource::readCells(const dictionary& dict)
{
    return strictEntries::readChoice
    (
        dict, "RtauCells", cellSetNames, cellSet::bed
    );
}


void Foam::functionObjects::RtauSource::checkStoredCells
(
    const cohesivePhaseFunctionObject& fo,
    const dictionary& dict,
    const cellSet cells
)
{
    const word stored
    (
        fo.getProperty<word>("RtauCells", cellSetNames[cellSet::bed])
    );

    if (stored != cellSetNames[cells])
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'RtauCells' = " << cellSetNames[cells] << " in "
            << dict.name() << " differs from RtauCells = " << stored
            << " of the stored state of " << fo.type() << " '" << fo.name()
            << "' (uniform/functionObjects/functionObjectProperties of time "
            << compat::timeName(fo.time()) << "): keep " << stored << " or set"
            << " restartOnRestart true"
            << exit(FatalIOError);
    }
}


Foam::tmp<Foam::scalarField> Foam::functionObjects::RtauSource::mask
(
    const cellSet cells,
    const scalarField& bed
)
{
    if (cells == cellSet::all)
    {
        return compat::tmpNew<scalarField>(bed.size(), scalar(1));
    }

    return compat::tmpNew<scalarField>(bed);
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::functionObjects::RtauSource::read
(
    const cohesivePhaseFunctionObject& fo,
    const dictionary& dict
)
{
    RtauName_ = fo.fieldName(dict, "Rtau");

    const bool haveShear = dict.readIfPresent("tauShear", tauShearName_);
    const bool haveYield = dict.readIfPresent("tauYield", tauYieldName_);

    if (haveShear != haveYield)
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << (haveShear ? "tauYield" : "tauShear") << " of "
            << fo.type() << " '" << fo.name() << "' is missing: give both"
            << " tauShear and tauYield, or neither (then " << RtauName_
            << " is used)"
            << exit(FatalIOError);
    }
    if (!haveShear)
    {
        tauShearName_.clear();
        tauYieldName_.clear();
    }
}


Foam::tmp<Foam::volScalarField::Internal>
Foam::functionObjects::RtauSource::field
(
    const cohesivePhaseFunctionObject& fo
) const
{
    if (tauShearName_.empty())
    {
        return fo.getField<scalar>(RtauName_, "Rtau");
    }

    tmp<volScalarField::Internal> tshear
    (
        fo.getField<scalar>(tauShearName_, "tauShear")
    );
    tmp<volScalarField::Internal> tyield
    (
        fo.getField<scalar>(tauYieldName_, "tauYield")
    );

    // tau_yield <= 0 (no cohesion): a ratio beyond any bin (Rtau.H)
    return Foam::Rtau(tshear(), tyield());
}


// ************************************************************************* //
