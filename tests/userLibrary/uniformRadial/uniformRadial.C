/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Description
    A radial distribution model g0 = 1 + alpha/(alphaMax - alpha) (a valid,
    monotone g0 of our own), registered in the stock kinetic theory's
    radialModel table.  tests/test_platform.py copies this directory to a
    temporary place, builds it with 'source etc/bashrc; wmake libso', and
    selects it from stock twoPhaseEulerFoam through libs (...), proving the
    SDK headers, wmake and Debian's libraries fit together.
\*---------------------------------------------------------------------------*/

#include "radialModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

class uniformRadial
:
    public radialModel
{
public:

    TypeName("uniformRadial");

    explicit uniformRadial(const dictionary& dict)
    :
        radialModel(dict)
    {
        Info<< "uniformRadial: user library loaded" << endl;
    }

    virtual ~uniformRadial() = default;

    tmp<volScalarField> g0
    (
        const volScalarField& alpha,
        const dimensionedScalar& alphaMinFriction,
        const dimensionedScalar& alphaMax
    ) const
    {
        return 1 + alpha/(alphaMax - min(alpha, 0.999*alphaMax));
    }

    tmp<volScalarField> g0prime
    (
        const volScalarField& alpha,
        const dimensionedScalar& alphaMinFriction,
        const dimensionedScalar& alphaMax
    ) const
    {
        return alphaMax/sqr(alphaMax - min(alpha, 0.999*alphaMax));
    }
};

defineTypeNameAndDebug(uniformRadial, 0);
addToRunTimeSelectionTable(radialModel, uniformRadial, dictionary);

} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam
