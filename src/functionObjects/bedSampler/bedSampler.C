/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "bedSampler.H"
#include "strictEntries.H"
#include "Pstream.H"
#include "ops.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::bedSampler::bedSampler()
:
    alphaMin_(0.05),
    emulsionAlpha_(0.3)
{}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::wordList Foam::functionObjects::bedSampler::entries()
{
    return wordList({"alphaMin", "emulsionAlpha"});
}


Foam::scalar Foam::functionObjects::bedSampler::readAlphaMin
(
    const dictionary& dict
)
{
    using namespace strictEntries;

    return readBounded(dict, "alphaMin", 0.05, bounds(0, false, 1, true));
}


Foam::tmp<Foam::scalarField> Foam::functionObjects::bedSampler::bed
(
    const scalarField& alpha,
    const scalar alphaMin
)
{
    return pos(alpha - alphaMin);
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::functionObjects::bedSampler::sums::operator+=(const sums& s)
{
    bedV += s.bedV;
    bedAlphaV += s.bedAlphaV;
    emulsionV += s.emulsionV;
    emulsionAlphaV += s.emulsionAlphaV;
    bedAlphaSpeedV += s.bedAlphaSpeedV;
}


void Foam::functionObjects::bedSampler::read(const dictionary& dict)
{
    using namespace strictEntries;

    alphaMin_ = readAlphaMin(dict);
    emulsionAlpha_ =
        readBounded(dict, "emulsionAlpha", 0.3, bounds(0, true, 1, false));
}


Foam::functionObjects::bedSampler::sums
Foam::functionObjects::bedSampler::sample
(
    const scalarField& alpha,
    const vectorField& J,
    const scalarField& V,
    const scalarField& bedV
) const
{
    const scalarField emulsionV(pos0(alpha - emulsionAlpha_)*V);

    // One reduction for the five sums
    scalarList local
    ({
        sum(bedV),
        sum(alpha*bedV),
        sum(emulsionV),
        sum(alpha*emulsionV),
        sum(mag(J)*bedV)
    });
    Pstream::listCombineGather(local, plusEqOp<scalar>());
    Pstream::listCombineScatter(local);

    sums s;
    s.bedV = local[0];
    s.bedAlphaV = local[1];
    s.emulsionV = local[2];
    s.emulsionAlphaV = local[3];
    s.bedAlphaSpeedV = local[4];
    return s;
}


// ************************************************************************* //

