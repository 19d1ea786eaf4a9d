// Chi-square harness for samplers of points in a disk (square → disk warps, disk lights), in the
// area measure: does sample(u) draw points p with density pdf(p) per unit area?
// See stats/chi2.h for the method and the significance level.
//
// The disk of radius R around the origin is cut into rings of equal area (equal steps of r²)
// times equal angular sectors; points with |p| > R fall into one "outside" cell, rejected draws
// into one "lost" cell (expected N·(1 − ∫pdf)). Expected counts are N·∫cell pdf dA, integrated
// adaptively in (r²/R², φ), where dA = R²/2 d(r²/R²) dφ.
#pragma once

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

struct DiskChi2Config {
    double radius = 1.0;
    int radial_cells = 20;  // rings of equal area
    int angular_cells = 40; // sectors
    int64_t samples = 1'000'000;
    uint64_t seed = 1;
    double tolerance_sigma = 0.02; // integration error per cell, in units of √E
    int max_regions_per_cell = 250;
    double min_expected = 5.0;
};

using PointSampler = std::function<std::optional<Vec2>(Vec2 u)>;
using AreaPdf = std::function<float(Vec2 p)>;

struct DiskChi2Result {
    double p_value = 1; // Šidák combination of grid, radial and angular tests
    Chi2Result grid, radial_marginal, angular_marginal;
    double statistic = 0;
    int dof = 0;
    double pdf_integral = 0; // ∫ pdf dA over the disk
    int64_t samples = 0, lost = 0, outside = 0, invalid = 0;
    double expected_lost = 0;
    std::string message;
};

// ∫ pdf dA over the disk of radius R (the pdf is assumed zero outside it).
inline IntegralEstimate integrate_disk(const AreaPdf& pdf, double radius = 1.0, int rings = 20,
                                       int sectors = 40, double rel_tolerance = 1e-4,
                                       double abs_tolerance = 1e-9) {
    const double two_pi = 2.0 * kPiD;
    const double per_cell = abs_tolerance / (rings * sectors);
    auto tol = [per_cell, rel_tolerance](double v) {
        return rel_tolerance * std::abs(v) + per_cell;
    };
    auto integrand = [&](double s, double phi) {
        const double r = radius * std::sqrt(s);
        const Vec2 p(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)));
        return double(pdf(p)) * 0.5 * radius * radius;
    };
    IntegralEstimate total;
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < sectors; ++j) {
            const IntegralEstimate e =
                integrate_adaptive(integrand, double(i) / rings, double(i + 1) / rings,
                                   j * two_pi / sectors, (j + 1) * two_pi / sectors, tol);
            total.value += e.value;
            total.error += e.error;
            total.converged = total.converged && e.converged;
            total.finite = total.finite && e.finite;
        }
    return total;
}

inline double pdf_integral_disk(const AreaPdf& pdf, double radius = 1.0) {
    return integrate_disk(pdf, radius).value;
}

// Draws cfg.samples points (u from Pcg32(mix_bits(seed), seed)) and tests them against pdf.
inline DiskChi2Result chi2_disk_test(const PointSampler& sample, const AreaPdf& pdf,
                                     const DiskChi2Config& cfg = {}) {
    const int nr = cfg.radial_cells, na = cfg.angular_cells, cells = nr * na;
    const double two_pi = 2.0 * kPiD, dphi = two_pi / na;
    const double n_samples = static_cast<double>(cfg.samples), R = cfg.radius;
    DiskChi2Result r;
    r.samples = cfg.samples;

    std::vector<double> observed(cells, 0.0);
    Pcg32 rng(mix_bits(cfg.seed), cfg.seed);
    for (int64_t k = 0; k < cfg.samples; ++k) {
        const float u0 = rng.next_float();
        const float u1 = rng.next_float();
        const std::optional<Vec2> p = sample(Vec2(u0, u1));
        if (!p) {
            ++r.lost;
            continue;
        }
        if (!std::isfinite(p->x) || !std::isfinite(p->y)) {
            ++r.invalid;
            ++r.lost;
            continue;
        }
        const double s = (double(p->x) * p->x + double(p->y) * p->y) / (R * R);
        if (s > 1.0) {
            ++r.outside;
            continue;
        }
        double phi = std::atan2(p->y, p->x); // float: ample for binning
        if (phi < 0) phi += two_pi;
        const int i = std::clamp(static_cast<int>(s * nr), 0, nr - 1);
        const int j = std::clamp(static_cast<int>(phi / dphi), 0, na - 1);
        observed[i * na + j] += 1.0;
    }

    std::vector<double> expected(cells, 0.0);
    auto integrand = [&](double s, double phi) {
        const double rad = R * std::sqrt(s);
        const Vec2 p(static_cast<float>(rad * std::cos(phi)),
                     static_cast<float>(rad * std::sin(phi)));
        return double(pdf(p)) * 0.5 * R * R;
    };
    const double tau = cfg.tolerance_sigma;
    auto cell_tol = [tau, n_samples](double p) {
        return tau * std::max(std::sqrt(std::max(p, 0.0) * n_samples), 0.1) / n_samples;
    };
    bool finite = true;
    for (int i = 0; i < nr; ++i)
        for (int j = 0; j < na; ++j) {
            const IntegralEstimate e =
                integrate_adaptive(integrand, double(i) / nr, double(i + 1) / nr, j * dphi,
                                   (j + 1) * dphi, cell_tol, cfg.max_regions_per_cell);
            expected[i * na + j] = n_samples * e.value;
            r.pdf_integral += e.value;
            finite = finite && e.finite;
        }
    r.expected_lost = n_samples * std::max(0.0, 1.0 - r.pdf_integral);
    // The pdf lives on the disk: nothing is expected outside it.
    const GridChi2 g = grid_chi2(observed, expected, nr, na, {double(r.outside), double(r.lost)},
                                 {0.0, r.expected_lost}, cfg.min_expected);
    r.grid = g.grid;
    r.radial_marginal = g.rows;
    r.angular_marginal = g.columns;
    r.statistic = g.grid.statistic;
    r.dof = g.grid.dof;
    r.p_value = finite ? g.p_value : 0.0;

    std::string m =
        fmt::format("chi-square disk test: N = {}, seed {}, {} rings × {} sectors, radius {}\n",
                    cfg.samples, cfg.seed, nr, na, R);
    auto line = [](const char* name, const Chi2Result& t) {
        return fmt::format("  {:<10} X² = {:.1f}, dof = {}, p = {:.3g}\n", name, t.statistic, t.dof,
                           t.p_value);
    };
    m += line("grid:", r.grid) + line("rings:", r.radial_marginal) +
         line("sectors:", r.angular_marginal);
    m += fmt::format("  combined p = {:.3g}; ∫pdf dA = {:.6f}{}; lost {} (expected {:.1f}), "
                     "outside the disk {}, invalid {}\n",
                     r.p_value, r.pdf_integral, finite ? "" : " (PDF RETURNED NaN/∞)", r.lost,
                     r.expected_lost, r.outside, r.invalid);
    m += "  rings (O, E, z):";
    for (int i = 0; i < nr; ++i) {
        double o = 0, e = 0;
        for (int j = 0; j < na; ++j) {
            o += observed[i * na + j];
            e += expected[i * na + j];
        }
        m += fmt::format("{}[r² {:.3g}: {} / {:.1f} / {:+.1f}]", i % 4 == 0 ? "\n    " : " ",
                         double(i) / nr, o, e, e > 0 ? (o - e) / std::sqrt(e) : 0.0);
    }
    m += "\n";
    r.message = std::move(m);
    if (verbose())
        fmt::print(stderr,
                   "[stats] disk seed {}: p = {:.3g} (grid {:.3g}, rings {:.3g}, sectors {:.3g}), "
                   "∫pdf = {:.6f}\n",
                   cfg.seed, r.p_value, r.grid.p_value, r.radial_marginal.p_value,
                   r.angular_marginal.p_value, r.pdf_integral);
    return r;
}

} // namespace lumis::stats
