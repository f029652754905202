/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "solidsMotion.H"
#include "cohesivePhaseFunctionObject.H"
#include "strictEntries.H"
#include "surfaceFields.H"
#include "fvcReconstruct.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::compat::Enum<Foam::functionObjects::solidsMotion::source>
Foam::functionObjects::solidsMotion::sourceNames
({
    { source::flux, "flux" },
    { source::velocity, "velocity" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::solidsMotion::solidsMotion()
:
    source_(source::flux),
    alphaPhiName_(),
    UName_(),
    dictName_()
{}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::wordList Foam::functionObjects::solidsMotion::entries()
{
    return wordList({"solidsMotion", "alphaPhi", "U"});
}


const Foam::word& Foam::functionObjects::solidsMotion::stateKey()
{
    static const word key("solidsMotion");
    return key;
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::functionObjects::solidsMotion::read
(
    const cohesivePhaseFunctionObject& fo,
    const dictionary& dict
)
{
    source_ = strictEntries::readChoice
    (
        dict, "solidsMotion", sourceNames, source::flux
    );
    alphaPhiName_ = fo.fieldName(dict, "alphaPhi");
    UName_ = fo.fieldName(dict, "U");
    dictName_ = dict.name();
}


void Foam::functionObjects::solidsMotion::checkStored
(
    const cohesivePhaseFunctionObject& fo,
    const dictionary& dict
) const
{
    // A state written before the entry existed measured eps_s U
    const word stored
    (
        fo.getProperty<word>(stateKey(), sourceNames[source::velocity])
    );

    if (stored != sourceNames[source_])
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'solidsMotion' = " << sourceNames[source_] << " in "
            << dict.name() << " differs from solidsMotion = " << stored
            << " of the stored state of " << fo.type() << " '" << fo.name()
            << "' (uniform/functionObjects/functionObjectProperties of time "
            << compat::timeName(fo.time()) << "): keep " << stored << " or set"
            << " restartOnRestart true"
            << exit(FatalIOError);
    }
}


Foam::tmp<Foam::vectorField>
Foam::functionObjects::solidsMotion::fluxDensity
(
    const cohesivePhaseFunctionObject& fo,
    const scalarField& alpha
) const
{
    if (source_ == source::velocity)
    {
        const tmp<volVectorField::Internal> tU
        (
            fo.getField<vector>(UName_, "U")
        );
        return alpha*compat::field(tU());
    }

    const tmp<surfaceScalarField> talphaPhi(fo.getFlux(alphaPhiName_));

    if (!talphaPhi.valid())
    {
        FatalErrorInFunction
            << "Entry 'solidsMotion' = flux of " << fo.type() << " '"
            << fo.name() << "' in " << dictName_ << " needs the solids'"
            << " volume flux " << alphaPhiName_ << " (entry alphaPhi): it is"
            << " neither registered (a run) nor in time "
            << compat::timeName(fo.time()) << " (postProcess on saved times:"
            << " cohesiveTwoPhaseEulerFoam writes it at every write time;"
            << " with another solver add #includeFunc writeSolidsFlux to the"
            << " run's functions).  Set solidsMotion velocity to measure"
            << " eps_s U." << fo.phaseName() << " instead (which reads a"
            << " motion into packed beds that the flux does not carry)"
            << exit(FatalError);
    }

    const tmp<volVectorField> tJ(fvc::reconstruct(talphaPhi()));
    return compat::tmpNew<vectorField>(tJ().primitiveField());
}


// ************************************************************************* //
