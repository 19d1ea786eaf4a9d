// Convergence rates of the randomized QMC building blocks on a smooth 2D integrand: the RMSE
// over 32 independent randomizations at N = 64, 128, …, 4096 points, and the slope of
// log RMSE against log N fitted by least squares.
//
// Theory: plain Monte Carlo falls as N^−0.5; Owen-scrambled (0, m, 2)-nets as N^−1.5 (up to
// log factors) for smooth integrands (Owen 1997). A random digital shift only guarantees about
// N^−1 for integrands of bounded variation; on this smooth bump it does better in this range.
// Owen-scrambled Halton prefixes of 2^k points are not full 2^a 3^c blocks, so it is only
// asserted to beat N^−0.8.
//
// Margins: each fitted slope has a standard error of about 0.04 here (the RMSE at one N is
// known to ±1/√(2·32) ≈ 12 %, over a log-range of ln 64 ≈ 4.2). Measured (printed with
// LUMIS_STATS_VERBOSE=1): random −0.52, Owen −1.39, fast Owen −1.47, sobol_02 −1.41, xor −1.57,
// Owen Halton −1.0. The bounds are 4 or more standard errors away: random −0.5 ± 0.15, Owen
// (all three) steeper than −1.2, xor steeper than −0.9, Halton steeper than −0.8. A broken
// scramble (not nested: independent points) falls to the random rate and fails. No chi-square
// test here (k = 0); seeds fixed.
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/samplers/convergence.h"
#include "lumis/samplers/integrands.h"
#include "lumis/samplers/owen_scramble.h"
#include "lumis/samplers/radical_inverse.h"
#include "lumis/samplers/sobol_02.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis {
namespace {

// A point set: point i of randomization r, in [0, 1)².
using PointSet = std::function<std::array<double, 2>(uint32_t i, uint32_t r)>;

// The fitted log–log slope of the RMSE over `randomizations` at N = 2^6 … 2^12.
double rmse_slope(const PointSet& points, const char* name) {
    constexpr int randomizations = 32;
    const double exact = exact_integral(Integrand::gaussian);
    std::vector<double> ns, rmse;
    for (int m = 6; m <= 12; ++m) {
        const uint32_t n = 1u << m;
        double sum_sq = 0;
        for (int r = 0; r < randomizations; ++r) {
            double sum = 0;
            for (uint32_t i = 0; i < n; ++i) {
                const auto p = points(i, uint32_t(r));
                sum += evaluate(Integrand::gaussian, p[0], p[1]);
            }
            const double err = sum / n - exact;
            sum_sq += err * err;
        }
        ns.push_back(double(n));
        rmse.push_back(std::sqrt(sum_sq / randomizations));
    }
    const double slope = log_log_slope(ns, rmse);
    if (stats::verbose())
        std::fprintf(stderr, "%-22s RMSE at N = 64: %.3g, at 4096: %.3g, slope %.3f\n", name,
                     rmse.front(), rmse.back(), slope);
    return slope;
}

double unit(uint32_t v) { return double(to_unit_float(v)); }

template <typename R>
PointSet sobol_set(R (*make)(uint32_t)) {
    return [make](uint32_t i, uint32_t r) -> std::array<double, 2> {
        const R rx = make(uint32_t(hash_values(r, 0))), ry = make(uint32_t(hash_values(r, 1)));
        return {unit(rx(sobol_bits(i, 0))), unit(ry(sobol_bits(i, 1)))};
    };
}

TEST(QmcConvergence, RandomPointsFallAsTheSquareRootOfN) {
    const double slope = rmse_slope(
        [](uint32_t i, uint32_t r) -> std::array<double, 2> {
            Pcg32 rng(hash_values(31, r, i), 0);
            return {rng.next_double(), rng.next_double()};
        },
        "random");
    EXPECT_NEAR(slope, -0.5, 0.15);
}

TEST(QmcConvergence, OwenScrambledSobolFallsAtLeastAsNToTheMinus1Point2) {
    EXPECT_LT(rmse_slope(sobol_set<OwenRandomizer>([](uint32_t s) { return OwenRandomizer{s}; }),
                         "sobol owen"),
              -1.2);
    EXPECT_LT(
        rmse_slope(sobol_set<FastOwenRandomizer>([](uint32_t s) { return FastOwenRandomizer{s}; }),
                   "sobol fast owen"),
        -1.2);
    EXPECT_LT(rmse_slope(
                  [](uint32_t i, uint32_t r) -> std::array<double, 2> {
                      const Sobol02Point p = Sobol02(r)(i);
                      return {unit(p.x), unit(p.y)};
                  },
                  "sobol_02 (shuffled)"),
              -1.2);
}

TEST(QmcConvergence, XorShiftedSobolFallsFasterThanNToTheMinus0Point9) {
    EXPECT_LT(rmse_slope(sobol_set<XorRandomizer>([](uint32_t s) { return XorRandomizer{s}; }),
                         "sobol xor"),
              -0.9);
}

TEST(QmcConvergence, OwenScrambledHaltonBeatsRandom) {
    const double slope = rmse_slope(
        [](uint32_t i, uint32_t r) -> std::array<double, 2> {
            return {owen_scrambled_radical_inverse(2, i, hash_values(r, 0)),
                    owen_scrambled_radical_inverse(3, i, hash_values(r, 1))};
        },
        "halton owen");
    EXPECT_LT(slope, -0.8);
}

} // namespace
} // namespace lumis
