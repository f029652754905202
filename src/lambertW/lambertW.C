/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Winitzki (2003), LNCS 2667: the closed form; Fritsch, Shafer & Crowley
    (1973), CACM 16: the iteration; Corless et al. (1996), Adv. Comput.
    Math. 5: the series.
\*---------------------------------------------------------------------------*/

#include "lambertW.H"
#include "volFields.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

const Foam::compat::Enum<Foam::lambertW::method>
Foam::lambertW::methodNames
({
    { method::winitzki, "winitzki" },
    { method::exact, "exact" },
});


namespace
{

// Winitzki's bracket 1 - ln(1 + L)/(2 + L), so that W = L*bracket
inline Foam::scalar winitzkiBracket(const Foam::scalar L)
{
    return 1 - std::log1p(L)/(2 + L);
}

// Relative correction eps of one Fritsch-Shafer-Crowley (FSC) step,
// w -> w (1 + eps), for w e^w = x from w > 0 and its log residual
// z = ln(x/w) - w.  The step is of fourth order: a start value with
// relative error d leaves about 4 d^4, so below 3e-5 one step is enough for
// double precision.  Being multiplicative it keeps its relative accuracy as
// x -> 0 (an absolute rounding error in z becomes a relative one in w), and
// it needs no exp(w), so no overflow up to the largest double.
inline Foam::scalar fscEps(const Foam::scalar w, const Foam::scalar z)
{
    const Foam::scalar wp1 = 1 + w;
    const Foam::scalar q = 2*wp1*(wp1 + (2.0/3.0)*z) - z;
    return z*(q - z)/(wp1*(q - 2*z));
}

// FSC step from w for x = e^t, the residual z = t - ln(w) - w without x/w
inline Foam::scalar fscStepLog(const Foam::scalar t, const Foam::scalar w)
{
    return w + w*fscEps(w, t - std::log(w) - w);
}

// Rational start value P(u)/Q(u), P and Q cubic, Q normalised by Q(0) = 1.
// The coefficients below are near-minimax fits of the relative error to
// mpmath values, so they only need to be as accurate as the FSC step
// requires (the step, not the fit, sets the final accuracy).
inline Foam::scalar rational33
(
    const Foam::scalar u,
    const Foam::scalar p0,
    const Foam::scalar p1,
    const Foam::scalar p2,
    const Foam::scalar p3,
    const Foam::scalar q1,
    const Foam::scalar q2,
    const Foam::scalar q3
)
{
    return (p0 + u*(p1 + u*(p2 + u*p3)))/(1 + u*(q1 + u*(q2 + u*q3)));
}

// Below 1e-8 the series W/x = 1 - x + 3x^2/2 is exact in double
constexpr Foam::scalar xSeries = 1e-8;

// Upper end of the rational start value in x; above it ln(x) > 1
constexpr Foam::scalar xSmall = 2.718281828459045;

// W(x)/x for xSeries <= x < xSmall to machine precision: a rational start
// value r ~ W/x (fitted over [0, 2.75], relative error below 1.9e-6) and
// one FSC step.  With
// r = w/x the residual is ln(x/w) - w = -ln(r) - x r: no division by w,
// and W/x is formed without dividing by x.
inline Foam::scalar WbyXsmall(const Foam::scalar x)
{
    const Foam::scalar r = rational33
    (
        x,
        0.99999817799616042,
        2.0899649506315723,
        0.74785082718738116,
        0.013751933683527279,
        3.0897618088773,
        2.3412298698494696,
        0.36018967214132719
    );
    return r + r*fscEps(x*r, -std::log(r) - x*r);
}

// W(x) for x >= xSmall (t = ln x >= 1) to machine precision: for t < 100 a
// rational start value in t (fitted over [0.99, 8.01] and [7.99, 100.01],
// relative error below 1e-6) and one FSC step,
// beyond (x > 2.7e43, outside the physical range) Winitzki's value, with
// L = ln(1 + x) = t there in double, and two FSC steps.
inline Foam::scalar Wlarge(const Foam::scalar x)
{
    const Foam::scalar t = std::log(x);

    if (t < 8)
    {
        const Foam::scalar w = rational33
        (
            t,
            0.56613337039391587,
            0.58072155065171827,
            0.23634195439102249,
            0.049633713528660688,
            0.37973991246921973,
            0.053161874620727675,
            -7.0259752752866448e-05
        );
        return fscStepLog(t, w);
    }
    if (t < 100)
    {
        const Foam::scalar w = rational33
        (
            t,
            0.65810927946667419,
            0.39777877209040191,
            0.21121557560395135,
            0.0055083653589744035,
            0.23886352613444017,
            0.0055443996504424232,
            -6.177831834888202e-08
        );
        return fscStepLog(t, w);
    }

    return fscStepLog(t, fscStepLog(t, t*winitzkiBracket(t)));
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::lambertW::winitzki(const scalar x)
{
    if (!(x > 0))
    {
        return 0;
    }
    if (std::isinf(x))
    {
        return x;
    }

    const scalar L = std::log1p(x);
    return L*winitzkiBracket(L);
}


Foam::scalar Foam::lambertW::exact(const scalar x)
{
    if (!(x > 0))
    {
        return 0;
    }
    if (std::isinf(x))
    {
        return x;
    }

    // A fixed number of FSC steps from a piecewise start value, no
    // iteration loop with a convergence test
    if (x < xSeries)
    {
        return x*(1 - x*(1 - 1.5*x));
    }
    if (x < xSmall)
    {
        return x*WbyXsmall(x);
    }
    return Wlarge(x);
}


Foam::scalar Foam::lambertW::W(const scalar x, const method m)
{
    return m == method::exact ? exact(x) : winitzki(x);
}


Foam::scalar Foam::lambertW::WbyX(const scalar x, const method m)
{
    if (!(x > 0))
    {
        return 1;
    }
    if (std::isinf(x))
    {
        return 0;
    }

    if (m == method::exact)
    {
        if (x < xSeries)
        {
            return 1 - x*(1 - 1.5*x);
        }
        if (x < xSmall)
        {
            return WbyXsmall(x);
        }
        return Wlarge(x)/x;
    }

    // (L/x)*bracket with L/x = log1p(x)/x: no 0/0 and no cancellation
    const scalar L = std::log1p(x);
    return (L/x)*winitzkiBracket(L);
}


Foam::scalar Foam::lambertW::dWdx(const scalar x)
{
    if (!(x > 0))
    {
        return 1;
    }
    if (std::isinf(x))
    {
        return 0;
    }

    const scalar w = exact(x);
    return WbyX(x, method::exact)/(1 + w);
}


Foam::tmp<Foam::scalarField> Foam::lambertW::WbyX
(
    const scalarField& x,
    const method m
)
{
    auto tresult = compat::tmpNew<scalarField>(x.size());
    auto& result = tresult.ref();

    std::transform
    (
        x.cbegin(),
        x.cend(),
        result.begin(),
        [m](const scalar xi) { return WbyX(xi, m); }
    );

    return tresult;
}


Foam::tmp<Foam::volScalarField> Foam::lambertW::WbyX
(
    const volScalarField& x,
    const method m
)
{
    auto tresult = compat::tmpNew<volScalarField>
    (
        IOobject
        (
            "WbyX(" + x.name() + ')',
            compat::timeName(x.mesh().time()),
            x.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        x.mesh(),
        dimensionedScalar(dimless, Zero)
    );
    auto& result = tresult.ref();

    result.primitiveFieldRef() = WbyX(x.primitiveField(), m);

    auto& bf = result.boundaryFieldRef();
    forAll(bf, patchi)
    {
        bf[patchi] = WbyX(x.boundaryField()[patchi], m);
    }

    return tresult;
}


// ************************************************************************* //
