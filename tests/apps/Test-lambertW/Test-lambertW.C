/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Application
    Test-lambertW

Description
    Evaluates Foam::lambertW at the x values read from standard input (one
    per line, '#' comments skipped) and prints, per line,
        x  exact(x)  winitzki(x)  WbyX_exact(x)  WbyX_winitzki(x)  dWdx(x)
    in 17 significant digits, together with the field (volScalarField-free)
    path of WbyX, so that tests/cpp/test_lambertW.py compares both with the
    stored high-precision reference.  "inf", "nan" and "0" are accepted.

\*---------------------------------------------------------------------------*/

#include "lambertW.H"
#include "scalarField.H"

#include <iostream>
#include <iomanip>
#include <string>
#include <vector>
#include <cstdlib>
#include <cstring>

using namespace Foam;

int main()
{
    std::vector<scalar> xs;
    std::string line;
    while (std::getline(std::cin, line))
    {
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#')
        {
            continue;
        }
        xs.push_back(std::strtod(line.c_str() + first, nullptr));
    }

    scalarField xf(xs.size());
    forAll(xf, i)
    {
        xf[i] = xs[i];
    }
    const scalarField fieldExact(lambertW::WbyX(xf, lambertW::method::exact));
    const scalarField fieldWinitzki
    (
        lambertW::WbyX(xf, lambertW::method::winitzki)
    );

    std::cout << std::setprecision(17);
    forAll(xf, i)
    {
        const scalar x = xf[i];
        const scalar wbyxExact = lambertW::WbyX(x, lambertW::method::exact);
        const scalar wbyxWinitzki =
            lambertW::WbyX(x, lambertW::method::winitzki);

        // The field path must agree bit for bit with the scalar path
        if
        (
            std::memcmp(&wbyxExact, &fieldExact[i], sizeof(scalar)) != 0
         || std::memcmp(&wbyxWinitzki, &fieldWinitzki[i], sizeof(scalar)) != 0
        )
        {
            std::cerr << "field and scalar WbyX differ at x = " << x << '\n';
            return 1;
        }

        std::cout
            << x << ' '
            << lambertW::exact(x) << ' '
            << lambertW::winitzki(x) << ' '
            << wbyxExact << ' '
            << wbyxWinitzki << ' '
            << lambertW::dWdx(x) << '\n';
    }

    return 0;
}
