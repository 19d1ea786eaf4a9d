// Chi-square harness for samplers of points in the unit square: does sample(u) draw points p with
// density q(p) on [0,1)²? See stats/chi2.h for the method and the significance level.
//
// The square is cut into cells × cells equal cells; points outside it fall into one "outside"
// cell (expected count 0: q lives on the square), rejected draws into one "lost" cell (expected
// N·(1 − ∫q)). Expected counts are N·∫cell q, integrated adaptively (stats/quadrature.h) to a
// small fraction of each cell's √E. Users: the bilinear warp, and direction samplers tested in
// the area parametrization of the polygon they aim at (tests/sampling/spherical_polygons.h),
// where a thin or edge-on polygon is not thin.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lumis/math/vec.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/grid_chi2.h"
#include "lumis/sampling/stats/quadrature.h"

namespace lumis::stats {

struct SquareChi2Config {
    int cells = 40; // per side
    int64_t samples = 1'000'000;
    uint64_t seed = 1;
    double tolerance_sigma = 0.02; // integration error per cell, in units of √E
    int max_regions_per_cell = 250;
    double min_expected = 5.0;
};

struct SquareChi2Result {
    double p_value = 1; // Šidák combination of grid, rows and columns: one test for the caller
    GridChi2 tests;
    double density_integral = 0; // ∫q over the square
    int64_t lost = 0, outside = 0;
    std::string message;
};

using SquareSampler = std::function<std::optional<Vec2>(Vec2 u)>;
using SquareDensity = std::function<double(double x, double y)>;

// Draws cfg.samples points (u from Pcg32(mix_bits(seed), seed)) and tests them against q.
inline SquareChi2Result chi2_square_test(const SquareSampler& sample, const SquareDensity& q,
                                         const SquareChi2Config& cfg = {}) {
    const int n = cfg.cells;
    const double samples = double(cfg.samples);
    std::vector<double> observed(n * n, 0.0), expected(n * n, 0.0);
    SquareChi2Result r;
    Pcg32 rng(mix_bits(cfg.seed), cfg.seed);
    for (int64_t k = 0; k < cfg.samples; ++k) {
        const float u0 = rng.next_float(), u1 = rng.next_float();
        const std::optional<Vec2> p = sample(Vec2(u0, u1));
        if (!p) {
            ++r.lost;
            continue;
        }
        if (!(p->x >= 0 && p->x < 1 && p->y >= 0 && p->y < 1)) {
            ++r.outside;
            continue;
        }
        observed[int(p->y * n) * n + int(p->x * n)] += 1.0;
    }
    const double tau = cfg.tolerance_sigma;
    auto tol = [&](double v) {
        return tau * std::max(std::sqrt(std::max(v, 0.0) * samples), 0.1) / samples;
    };
    const auto f = [&](double y, double x) { return q(x, y); };
    int capped = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const IntegralEstimate e =
                integrate_adaptive(f, double(i) / n, double(i + 1) / n, double(j) / n,
                                   double(j + 1) / n, tol, cfg.max_regions_per_cell);
            expected[i * n + j] = samples * e.value;
            r.density_integral += e.value;
            capped += !e.converged;
        }
    const double expected_lost = samples * std::max(0.0, 1.0 - r.density_integral);
    r.tests = grid_chi2(observed, expected, n, n, {double(r.outside), double(r.lost)},
                        {0.0, expected_lost}, cfg.min_expected);
    r.p_value = r.tests.p_value;
    r.message = fmt::format(
        "chi-square square test: N = {}, seed {}, {}×{} cells; grid X² = {:.1f} (dof {}, p = "
        "{:.3g}), rows p = {:.3g}, columns p = {:.3g}; combined p = {:.3g}; ∫q = {:.6f} ({} cells "
        "at the region cap); lost {} (expected {:.1f}), outside {}\n",
        cfg.samples, cfg.seed, n, n, r.tests.grid.statistic, r.tests.grid.dof, r.tests.grid.p_value,
        r.tests.rows.p_value, r.tests.columns.p_value, r.p_value, r.density_integral, capped,
        r.lost, expected_lost, r.outside);
    if (verbose())
        fmt::print(stderr, "[stats] square seed {}: p = {:.3g}, ∫q = {:.6f}\n", cfg.seed, r.p_value,
                   r.density_integral);
    return r;
}

} // namespace lumis::stats
