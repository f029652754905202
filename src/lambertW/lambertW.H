/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Winitzki (2003), LNCS 2667: the closed form; Fritsch, Shafer & Crowley
    (1973), CACM 16: the iteration; Corless et al. (1996), Adv. Comput.
    Math. 5: the series.
-------------------------------------------------------------------------------
Namespace
    Foam::lambertW

Description
    The principal branch W0 of the Lambert W function (W e^W = x, x >= 0)
    and the ratio W(x)/x that enters the cohesive (Lambert-W) viscosity and
    the cohesive dissipation of Gu et al. (2019).

    Two evaluations, selected by name (lambertW::methodNames):

    - winitzki: the closed form of Winitzki (2003),
          W ~ L (1 - ln(1 + L)/(2 + L)),   L = ln(1 + x),
      the choice of the reference study; its relative error is below 2 %
      over x > 0 (maximum 1.97 % near x = 2), exact at 0 and asymptotically
      exact as x -> infinity.
    - exact: W to machine precision (relative error below 4e-16) with a
      fixed number of Fritsch-Shafer-Crowley (FSC) steps on w + ln w = ln x
      (fourth order, no e^w, so no overflow) and no convergence test, from
      a piecewise start value: the series below x = 1e-8 (exact there),
      near-minimax rational fits in x below e and in t = ln x for
      1 <= t < 100, each accurate to 2e-6 so that one FSC step is enough,
      and Winitzki's value with two steps beyond: one or two logarithms
      per evaluation.

    W(x)/x is formed without cancellation as x -> 0: log1p(x)/x is used for
    L/x (winitzki), the rational fit of W/x itself below e (exact), and the
    limit 1 is returned at x = 0.  At x = +inf, W = +inf and
    W/x = 0.  Negative x (outside the physical range here) is treated as 0.

    References:
    \verbatim
        Winitzki, S. (2003).
        Uniform approximations for transcendental functions.
        Lecture Notes in Computer Science 2667, 780-789.

        Fritsch, F.N., Shafer, R.E., Crowley, W.P. (1973).
        Algorithm 443: Solution of the transcendental equation w e^w = x.
        Communications of the ACM 16(2), 123-124.

        Corless, R.M., Gonnet, G.H., Hare, D.E.G., Jeffrey, D.J.,
        Knuth, D.E. (1996).
        On the Lambert W function.
        Advances in Computational Mathematics 5, 329-359.
    \endverbatim

SourceFiles
    lambertW.C

\*---------------------------------------------------------------------------*/

#ifndef lambertW_H
#define lambertW_H

#include "scalarField.H"
#include "volFieldsFwd.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace lambertW
{

//- How W is evaluated
enum class method
{
    winitzki,
    exact
};

//- Names of the methods, for dictionary input
extern const compat::Enum<method> methodNames;


// Scalar functions

    //- Winitzki's approximation of W(x)
    scalar winitzki(const scalar x);

    //- W(x) to machine precision
    scalar exact(const scalar x);

    //- W(x) with the given method
    scalar W(const scalar x, const method m);

    //- W(x)/x with the given method, 1 at x = 0, 0 at x = +inf
    scalar WbyX(const scalar x, const method m);

    //- dW/dx = W/(x (1 + W)), 1 at x = 0 (of the exact W)
    scalar dWdx(const scalar x);


// Field functions

    //- W(x)/x of a field
    tmp<scalarField> WbyX(const scalarField& x, const method m);

    //- W(x)/x of a volScalarField (internal and boundary values)
    tmp<volScalarField> WbyX(const volScalarField& x, const method m);

} // End namespace lambertW
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
