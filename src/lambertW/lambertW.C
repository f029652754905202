/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
\*---------------------------------------------------------------------------*/

#include "lambertW.H"
#include "volFields.H"

#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::lambertW::method> Foam::lambertW::methodNames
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

// Newton/Halley refinement of a start value w0 of W(x), x > 0 finite
inline Foam::scalar refine(const Foam::scalar x, Foam::scalar w)
{
    constexpr Foam::scalar tol = 4*std::numeric_limits<Foam::scalar>::epsilon();

    if (x < 1)
    {
        // Halley on f(w) = w e^w - x: cubic convergence, w in [0, W(1))
        for (int iter = 0; iter < 8; ++iter)
        {
            const Foam::scalar ew = std::exp(w);
            const Foam::scalar f = w*ew - x;
            const Foam::scalar wp1 = w + 1;
            const Foam::scalar dw = f/(ew*wp1 - (w + 2)*f/(2*wp1));
            w -= dw;
            if (std::abs(dw) <= tol*std::abs(w))
            {
                break;
            }
        }
    }
    else
    {
        // Newton on g(w) = w + ln w - ln x: no exp(w), so no overflow
        // for x up to the largest double
        const Foam::scalar lnx = std::log(x);
        for (int iter = 0; iter < 8; ++iter)
        {
            const Foam::scalar g = w + std::log(w) - lnx;
            const Foam::scalar dw = g*w/(w + 1);
            w -= dw;
            if (std::abs(dw) <= tol*w)
            {
                break;
            }
        }
    }

    return w;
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

    // Below 1e-8 the series W = x - x^2 + 3x^3/2 is exact in double
    if (x < 1e-8)
    {
        return x*(1 - x*(1 - 1.5*x));
    }

    return refine(x, winitzki(x));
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
        if (x < 1e-8)
        {
            return 1 - x*(1 - 1.5*x);
        }
        return exact(x)/x;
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
    auto tresult = tmp<scalarField>::New(x.size());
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
    auto tresult = tmp<volScalarField>::New
    (
        IOobject
        (
            "WbyX(" + x.name() + ')',
            x.mesh().time().timeName(),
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
