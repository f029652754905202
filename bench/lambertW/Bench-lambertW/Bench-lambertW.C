/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Application
    Bench-lambertW

Description
    Throughput and accuracy of Foam::lambertW (src/lambertW), run by
    bench/run.

    Usage: Bench-lambertW reference.dat [nEvaluations]

    reference.dat holds the mpmath values (columns x W(x) W(x)/x, '#'
    comments), e.g. tests/fixtures/lambertW/reference.dat.  For each method
    (winitzki, exact) prints one line

        method <name> evalsPerCpuSecond <W> evalsPerWallSecond <W>
            evalsPerCpuSecondWbyX <WbyX> evalsPerWallSecondWbyX <WbyX>
            maxRelErrW <e> maxRelErrWbyX <e> nReference <n>

    The throughput is that of the scalar functions lambertW::W(x, m) and
    lambertW::WbyX(x, m) called through the library (as the cohesion model
    calls them), on one core, over nEvaluations (default 2e7) x values
    spread log-uniformly over [1e-12, 1e12] (a table of 4096 values in a
    fixed random order, cycled, so that the inputs stay in cache and the
    timing is that of the evaluation; shuffled because the exact method
    branches on the range of x, and sorted inputs would be predicted
    perfectly, unlike the cells of a bed), default 1e7.  The loop is timed
    by the CPU clock of the thread (what one core delivers, insensitive to
    other jobs on a shared machine) and by std::chrono::steady_clock
    (wall); the sum of the results is printed so that the loop cannot be
    optimised away.

\*---------------------------------------------------------------------------*/

#include "lambertW.H"

#include <algorithm>
#include <chrono>
#include <random>
#include <cmath>
#include <ctime>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

using namespace Foam;

namespace
{

struct referencePoint
{
    double x;
    double W;
    double WbyX;
};


std::vector<referencePoint> readReference(const char* fileName)
{
    std::vector<referencePoint> points;
    std::ifstream is(fileName);
    if (!is)
    {
        std::cerr << "Bench-lambertW: cannot read " << fileName << std::endl;
        std::exit(1);
    }
    std::string line;
    while (std::getline(is, line))
    {
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#')
        {
            continue;
        }
        char* end = nullptr;
        referencePoint p;
        p.x = std::strtod(line.c_str() + first, &end);
        p.W = std::strtod(end, &end);
        p.WbyX = std::strtod(end, &end);
        points.push_back(p);
    }
    return points;
}


double relErr(const double value, const double reference)
{
    return std::abs(value - reference)/std::abs(reference);
}


double cpuSeconds()
{
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9*t.tv_nsec;
}


//- Evaluations per second of CPU time (first) and of wall clock (second)
template<class Function>
std::pair<double, double> evalsPerSecond
(
    Function f,
    const std::vector<double>& xs,
    const long nEvaluations,
    double& checksum
)
{
    const long nx = static_cast<long>(xs.size());
    const double cpuStart = cpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    double sum = 0;
    for (long i = 0; i < nEvaluations; ++i)
    {
        sum += f(xs[i % nx]);
    }
    const auto stop = std::chrono::steady_clock::now();
    const double cpu = cpuSeconds() - cpuStart;
    checksum += sum;
    const double wall = std::chrono::duration<double>(stop - start).count();
    return {nEvaluations/cpu, nEvaluations/wall};
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    if (argc < 2 || argc > 3)
    {
        std::cerr << "Usage: Bench-lambertW reference.dat [nEvaluations]"
            << std::endl;
        return 1;
    }
    const std::vector<referencePoint> reference = readReference(argv[1]);
    const long nEvaluations = argc > 2 ? std::atol(argv[2]) : 10000000L;
    if (reference.empty() || nEvaluations <= 0)
    {
        std::cerr << "Bench-lambertW: no reference points or evaluations"
            << std::endl;
        return 1;
    }

    // Inputs of the timing loop: log-uniform over [1e-12, 1e12]
    const int nx = 4096;
    std::vector<double> xs(nx);
    for (int i = 0; i < nx; ++i)
    {
        xs[i] = std::pow(10.0, -12.0 + 24.0*(i + 0.5)/nx);
    }
    std::shuffle(xs.begin(), xs.end(), std::mt19937(20261214));

    double checksum = 0;

    for
    (
        const lambertW::method m
      : {lambertW::method::winitzki, lambertW::method::exact}
    )
    {
        double errW = 0;
        double errWbyX = 0;
        for (const referencePoint& p : reference)
        {
            errW = std::max(errW, relErr(lambertW::W(p.x, m), p.W));
            errWbyX =
                std::max(errWbyX, relErr(lambertW::WbyX(p.x, m), p.WbyX));
        }

        const std::pair<double, double> rateW = evalsPerSecond
        (
            [m](const double x) { return lambertW::W(x, m); },
            xs,
            nEvaluations,
            checksum
        );
        const std::pair<double, double> rateWbyX = evalsPerSecond
        (
            [m](const double x) { return lambertW::WbyX(x, m); },
            xs,
            nEvaluations,
            checksum
        );

        std::cout << std::setprecision(6)
            << "method " << lambertW::methodNames[m]
            << " evalsPerCpuSecond " << rateW.first
            << " evalsPerWallSecond " << rateW.second
            << " evalsPerCpuSecondWbyX " << rateWbyX.first
            << " evalsPerWallSecondWbyX " << rateWbyX.second
            << " maxRelErrW " << errW
            << " maxRelErrWbyX " << errWbyX
            << " nReference " << reference.size() << '\n';
    }
    std::cout << "checksum " << std::setprecision(17) << checksum << std::endl;

    return 0;
}


// ************************************************************************* //
