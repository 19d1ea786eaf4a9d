// Chi-square harness for direction samplers: does sample() draw directions with density pdf()?
// See chi2.h for the method, the significance level and a usage example.
//
// The sphere of directions is cut into θ × φ cells around the polar axis `frame.n` (θ from the
// axis, φ measured from frame.s toward frame.t), θ ∈ [0, theta_max], binned uniformly in θ or in
// cos θ; directions with θ > theta_max fall into one "outside" cell, and samples the routine
// rejects into one "lost" cell. Expected counts are N·∫cell pdf dω, integrated adaptively
// (quadrature.h) to a small fraction of each cell's standard deviation √E.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lumis/math/frame.h"
#include "lumis/math/vec.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/grid_chi2.h"
#include "lumis/sampling/stats/quadrature.h"

namespace lumis::stats {

// How the θ range [0, theta_max] is cut: equal steps of θ, or of cos θ (equal solid angle).
enum class ThetaBins { theta, cos_theta };

struct SphereGrid {
    int theta_cells = 40;
    int phi_cells = 80;
    ThetaBins theta_bins = ThetaBins::theta;
    double theta_max = kPiD; // < π: the grid covers the cap θ ≤ theta_max, the rest is "outside"
    Frame frame{};           // the grid's pole is frame.n; φ = 0 along frame.s
};

struct SphereChi2Config : SphereGrid {
    int64_t samples = 1'000'000;
    uint64_t seed = 1;
    // Allowed integration error of a cell's expected count, in units of its √E (and of 0.1
    // counts for empty cells). 0.02 inflates X² by well under 0.1 % of its dof.
    double tolerance_sigma = 0.02;
    // Region budget per cell. Cells that reach it are those whose pdf is noisy at float
    // resolution (the silhouette of a sphere light sampled by area, cosⁿ lobes with n in the
    // thousands): more regions only chase the rounding. They are counted in capped_cells.
    int max_regions_per_cell = 250;
    double min_expected = 5.0;
    int report_cells = 10; // cells listed in the failure message
    // Relative error of the pdf's normalization to forgive (default: none). The lost cell makes
    // the test sensitive to ∫pdf at the level of 1/√N: with N = 1e6 a pdf that integrates to
    // 1 − 3e-5 while nothing is lost fails. That is right for logic errors but not for float
    // rounding, which a cosⁿ lobe computed from a float cos θ amplifies n-fold: a float unit
    // vector is off by up to 6e-8, so such a pdf with n = 2000 is off by up to 1.2e-4 (lumis's
    // Phong avoids it, bsdfs/phong.h). With a slack s, the expected counts
    // are scaled by the c ∈ [1 − s, 1 + s] closest to (observed kept fraction)/∫pdf — one
    // fitted parameter, negligible against the dof. Check ∫pdf separately (pdf_integral_sphere).
    double normalization_slack = 0.0;
};

using DirectionSampler = std::function<std::optional<Vec3>(Vec2 u, float u_extra)>;
using DirectionPdf = std::function<float(Vec3 w)>;

struct SphereChi2Result {
    // The decision: the Šidák combination of the three tests below (one test for the caller).
    double p_value = 1;
    // The full θ×φ grid (+ outside + lost), the θ marginal (rings + outside + lost) and the φ
    // marginal (sectors + outside + lost).
    Chi2Result grid, theta_marginal, phi_marginal;
    double statistic = 0;           // grid.statistic
    int dof = 0;                    // grid.dof
    double pdf_integral = 0;        // ∫ pdf dω over the whole sphere (grid + outside)
    double normalization_scale = 1; // the c applied within cfg.normalization_slack
    double integration_error = 0;   // estimated error of all expected counts, in counts
    bool pdf_finite = true;         // false if pdf returned NaN/∞ at an integration node
    int capped_cells = 0;           // cells whose integration stopped at max_regions_per_cell
    int64_t samples = 0;
    int64_t lost = 0;     // sampler returned nullopt (or a NaN direction: see `invalid`)
    int64_t invalid = 0;  // directions with a NaN/∞ component, or zero length (counted as lost)
    int64_t non_unit = 0; // directions whose length differs from 1 by more than 1e-4
    int64_t outside = 0;  // samples with θ > theta_max
    double expected_lost = 0, expected_outside = 0;
    std::string message; // a summary and the worst cells, for `<< r.message`
    // The histogram itself, θ-major (cell i·phi_cells + j), for pictures of it (lumis
    // check-bsdf): the observed counts and the expected ones (after the normalization scale).
    std::vector<double> observed, expected;
};

namespace detail {

// Direction at (θ, φ) in the grid's frame, as a world-space float vector.
inline Vec3 grid_direction(const Frame& f, double theta, double phi) {
    const double st = std::sin(theta), ct = std::cos(theta);
    const double x = st * std::cos(phi), y = st * std::sin(phi), z = ct;
    return {static_cast<float>(f.s.x * x + f.t.x * y + f.n.x * z),
            static_cast<float>(f.s.y * x + f.t.y * y + f.n.y * z),
            static_cast<float>(f.s.z * x + f.t.z * y + f.n.z * z)};
}

// The grid's coordinate s ∈ [0, 1] along θ, and its inverse with the Jacobian dω / (ds dφ).
struct ThetaMap {
    ThetaBins bins;
    double theta_max;
    double one_minus_cos_max; // 1 − cos θmax, without cancellation
    ThetaMap(ThetaBins b, double tmax)
        : bins(b), theta_max(tmax),
          one_minus_cos_max(2.0 * std::sin(0.5 * tmax) * std::sin(0.5 * tmax)) {}
    double s_of_theta(double theta) const {
        if (bins == ThetaBins::theta) return theta / theta_max;
        const double h = std::sin(0.5 * theta);
        return 2.0 * h * h / one_minus_cos_max;
    }
    // θ(s) and the Jacobian.
    double theta_of_s(double s, double& jacobian) const {
        if (bins == ThetaBins::theta) {
            const double theta = s * theta_max;
            jacobian = theta_max * std::sin(theta);
            return theta;
        }
        jacobian = one_minus_cos_max;
        const double h = std::sqrt(std::clamp(0.5 * s * one_minus_cos_max, 0.0, 1.0));
        return 2.0 * std::asin(h);
    }
};

inline double dot_d(Vec3 a, Vec3 b) {
    return double(a.x) * b.x + double(a.y) * b.y + double(a.z) * b.z;
}

inline double deg(double rad) { return rad * 180.0 / kPiD; }

} // namespace detail

// ∫ f(ω) dω over the whole sphere, on the grid's cells (refined adaptively) plus the region
// θ > theta_max. Each cell is refined to rel_tolerance·|its value| + abs_tolerance/cells. A pdf
// evaluated in float carries a relative noise of ~1e-7 (cosⁿ lobes taken from a float cos θ:
// n·6e-8, since cos θ itself is rounded), which no quadrature can get below; asking for less
// only burns the region budget.
// Likewise a support boundary near the pole is quantized by the float spacing of z (6e-8): a
// cone with 1 − cos θmax = 1e-3 integrates to 1 ± 3e-5 whatever the quadrature does.
inline IntegralEstimate integrate_sphere(const DirectionPdf& f, const SphereGrid& grid = {},
                                         double rel_tolerance = 1e-4, double abs_tolerance = 1e-9,
                                         int max_regions_per_cell = 250) {
    const detail::ThetaMap map(grid.theta_bins, grid.theta_max);
    const int cells = grid.theta_cells * grid.phi_cells;
    const bool has_outside = grid.theta_max < kPiD;
    const int out_theta = 16, out_phi = 32;
    const double per_cell = abs_tolerance / (cells + (has_outside ? out_theta * out_phi : 0));
    auto tol = [per_cell, rel_tolerance](double v) {
        return rel_tolerance * std::abs(v) + per_cell;
    };
    IntegralEstimate total;
    auto add = [&](const IntegralEstimate& e) {
        total.value += e.value;
        total.error += e.error;
        total.regions += e.regions;
        total.converged = total.converged && e.converged;
        total.finite = total.finite && e.finite;
    };
    auto integrand = [&](double s, double phi) {
        double jac;
        const double theta = map.theta_of_s(s, jac);
        return double(f(detail::grid_direction(grid.frame, theta, phi))) * jac;
    };
    const double dphi = 2.0 * kPiD / grid.phi_cells;
    for (int i = 0; i < grid.theta_cells; ++i)
        for (int j = 0; j < grid.phi_cells; ++j)
            add(integrate_adaptive(integrand, double(i) / grid.theta_cells,
                                   double(i + 1) / grid.theta_cells, j * dphi, (j + 1) * dphi, tol,
                                   max_regions_per_cell));
    if (has_outside) {
        auto outside = [&](double theta, double phi) {
            return double(f(detail::grid_direction(grid.frame, theta, phi))) * std::sin(theta);
        };
        const double dth = (kPiD - grid.theta_max) / out_theta, dph = 2.0 * kPiD / out_phi;
        for (int i = 0; i < out_theta; ++i)
            for (int j = 0; j < out_phi; ++j)
                add(integrate_adaptive(outside, grid.theta_max + i * dth,
                                       grid.theta_max + (i + 1) * dth, j * dph, (j + 1) * dph, tol,
                                       max_regions_per_cell));
    }
    return total;
}

// ∫ pdf dω over the whole sphere: 1 for a normalized pdf, 1 − P(lost) for one that loses draws.
inline double pdf_integral_sphere(const DirectionPdf& pdf, const SphereGrid& grid = {}) {
    return integrate_sphere(pdf, grid).value;
}

// Draws cfg.samples directions with `sample` (u, u_extra from Pcg32(mix_bits(seed), seed), in
// the order u.x, u.y, u_extra) and tests them against `pdf` (see the top of this file).
inline SphereChi2Result chi2_sphere_test(const DirectionSampler& sample, const DirectionPdf& pdf,
                                         const SphereChi2Config& cfg = {}) {
    const int nt = cfg.theta_cells, np = cfg.phi_cells, cells = nt * np;
    const bool has_outside = cfg.theta_max < kPiD;
    const detail::ThetaMap map(cfg.theta_bins, cfg.theta_max);
    const double n_samples = static_cast<double>(cfg.samples);
    const double two_pi = 2.0 * kPiD, dphi = two_pi / np;
    SphereChi2Result r;
    r.samples = cfg.samples;

    // 1. Histogram of the samples.
    std::vector<double> observed(cells, 0.0);
    Pcg32 rng(mix_bits(cfg.seed), cfg.seed);
    for (int64_t k = 0; k < cfg.samples; ++k) {
        const float u0 = rng.next_float();
        const float u1 = rng.next_float();
        const float ue = rng.next_float();
        const std::optional<Vec3> w = sample(Vec2(u0, u1), ue);
        if (!w) {
            ++r.lost;
            continue;
        }
        const double x = detail::dot_d(*w, cfg.frame.s), y = detail::dot_d(*w, cfg.frame.t),
                     z = detail::dot_d(*w, cfg.frame.n);
        const double len2 = double(w->x) * w->x + double(w->y) * w->y + double(w->z) * w->z;
        if (!std::isfinite(len2) || len2 == 0) {
            ++r.invalid;
            ++r.lost;
            continue;
        }
        if (std::abs(std::sqrt(len2) - 1.0) > 1e-4) ++r.non_unit;
        // atan2 in float: its relative precision (1e-7 of θ) is ample for binning, even for
        // cones of a few milliradians, and it halves the cost of the loop.
        const double theta =
            std::atan2(static_cast<float>(std::sqrt(x * x + y * y)), static_cast<float>(z));
        if (has_outside && theta > cfg.theta_max) {
            ++r.outside;
            continue;
        }
        double phi = std::atan2(static_cast<float>(y), static_cast<float>(x));
        if (phi < 0) phi += two_pi;
        const int i = std::clamp(static_cast<int>(map.s_of_theta(theta) * nt), 0, nt - 1);
        const int j = std::clamp(static_cast<int>(phi / dphi), 0, np - 1);
        observed[i * np + j] += 1.0;
    }

    // 2. Expected counts.
    std::vector<double> expected(cells, 0.0);
    auto integrand = [&](double s, double phi) {
        double jac;
        const double theta = map.theta_of_s(s, jac);
        return double(pdf(detail::grid_direction(cfg.frame, theta, phi))) * jac;
    };
    const double tau = cfg.tolerance_sigma;
    auto cell_tol = [tau, n_samples](double p) {
        return tau * std::max(std::sqrt(std::max(p, 0.0) * n_samples), 0.1) / n_samples;
    };
    double integral = 0, error = 0;
    for (int i = 0; i < nt; ++i)
        for (int j = 0; j < np; ++j) {
            const IntegralEstimate e =
                integrate_adaptive(integrand, double(i) / nt, double(i + 1) / nt, j * dphi,
                                   (j + 1) * dphi, cell_tol, cfg.max_regions_per_cell);
            expected[i * np + j] = n_samples * e.value;
            integral += e.value;
            error += e.error;
            r.pdf_finite = r.pdf_finite && e.finite;
            r.capped_cells += !e.converged;
        }
    double outside_integral = 0;
    if (has_outside) {
        const int ot = 16, op = 32;
        const double dth = (kPiD - cfg.theta_max) / ot, dph = two_pi / op;
        auto outside = [&](double theta, double phi) {
            return double(pdf(detail::grid_direction(cfg.frame, theta, phi))) * std::sin(theta);
        };
        auto out_tol = [&](double p) { return cell_tol(p) / std::sqrt(double(ot * op)); };
        for (int i = 0; i < ot; ++i)
            for (int j = 0; j < op; ++j) {
                const IntegralEstimate e = integrate_adaptive(
                    outside, cfg.theta_max + i * dth, cfg.theta_max + (i + 1) * dth, j * dph,
                    (j + 1) * dph, out_tol, cfg.max_regions_per_cell);
                outside_integral += e.value;
                error += e.error;
                r.pdf_finite = r.pdf_finite && e.finite;
            }
    }
    r.pdf_integral = integral + outside_integral;
    r.integration_error = error * n_samples;
    if (cfg.normalization_slack > 0 && r.pdf_integral > 0) {
        const double kept = 1.0 - double(r.lost) / n_samples;
        r.normalization_scale = std::clamp(kept / r.pdf_integral, 1.0 - cfg.normalization_slack,
                                           1.0 + cfg.normalization_slack);
        for (double& e : expected) e *= r.normalization_scale;
    }
    const double scale = r.normalization_scale;
    r.expected_outside = n_samples * scale * outside_integral;
    r.expected_lost = n_samples * std::max(0.0, 1.0 - scale * r.pdf_integral);

    // 3. The three Pearson tests (grid, θ rings, φ sectors), each with the outside and lost cells.
    std::vector<double> extra_o, extra_e;
    if (has_outside) {
        extra_o.push_back(double(r.outside));
        extra_e.push_back(r.expected_outside);
    }
    extra_o.push_back(double(r.lost));
    extra_e.push_back(r.expected_lost);
    const GridChi2 g = grid_chi2(observed, expected, nt, np, extra_o, extra_e, cfg.min_expected);
    r.grid = g.grid;
    r.theta_marginal = g.rows;
    r.phi_marginal = g.columns;
    r.statistic = r.grid.statistic;
    r.dof = r.grid.dof;
    r.p_value = g.p_value;
    if (!r.pdf_finite) r.p_value = 0; // a pdf that is NaN or infinite somewhere is a failure
    std::vector<double> ring_o(nt, 0.0), ring_e(nt, 0.0);
    for (int i = 0; i < nt; ++i)
        for (int j = 0; j < np; ++j) {
            ring_o[i] += observed[i * np + j];
            ring_e[i] += expected[i * np + j];
        }

    // 4. The report.
    auto theta_edge = [&](int i) {
        double jac;
        return detail::deg(map.theta_of_s(double(i) / nt, jac));
    };
    std::string m = fmt::format(
        "chi-square sphere test: N = {}, seed {}, {} θ × {} φ cells, θ ≤ {:.4g}° binned in {}, "
        "pole ({:.4f}, {:.4f}, {:.4f})\n",
        cfg.samples, cfg.seed, nt, np, detail::deg(cfg.theta_max),
        cfg.theta_bins == ThetaBins::theta ? "θ" : "cos θ", cfg.frame.n.x, cfg.frame.n.y,
        cfg.frame.n.z);
    auto line = [](const char* name, const Chi2Result& t) {
        return fmt::format("  {:<10} X² = {:.1f}, dof = {}, p = {:.3g} ({} input cells pooled)\n",
                           name, t.statistic, t.dof, t.p_value, t.pooled_from);
    };
    m += line("grid:", r.grid) + line("θ rings:", r.theta_marginal) +
         line("φ sectors:", r.phi_marginal);
    m += fmt::format("  combined p = {:.3g}; ∫pdf dω = {:.6f} (integration error ≲ {:.2g} counts, "
                     "{} cells at the region cap{}{})\n",
                     r.p_value, r.pdf_integral, r.integration_error, r.capped_cells,
                     scale != 1.0 ? fmt::format("; pdf scaled by {:.6f} within the slack", scale)
                                  : "",
                     r.pdf_finite ? "" : "; PDF RETURNED NaN/∞");
    m += fmt::format(
        "  lost: observed {}, expected {:.1f}; outside θmax: observed {}, expected {:.1f}; "
        "invalid {}, non-unit {}\n",
        r.lost, r.expected_lost, r.outside, r.expected_outside, r.invalid, r.non_unit);
    // Worst cells by |z| among the cells that stand alone, and samples where the pdf is ~zero.
    std::vector<int> idx;
    for (int k = 0; k < cells; ++k)
        if (expected[k] >= cfg.min_expected) idx.push_back(k);
    auto z = [&](int k) { return (observed[k] - expected[k]) / std::sqrt(expected[k]); };
    std::sort(idx.begin(), idx.end(),
              [&](int a, int b) { return std::abs(z(a)) > std::abs(z(b)); });
    m += "  worst cells, z = (O − E)/√E:\n";
    for (int k = 0; k < std::min<int>(cfg.report_cells, int(idx.size())); ++k) {
        const int cell = idx[k], i = cell / np, j = cell % np;
        m += fmt::format(
            "    θ [{:.4g}°, {:.4g}°] φ [{:.4g}°, {:.4g}°]: O = {}, E = {:.1f}, z = {:+.2f}\n",
            theta_edge(i), theta_edge(i + 1), detail::deg(j * dphi), detail::deg((j + 1) * dphi),
            observed[cell], expected[cell], z(cell));
    }
    int impossible = 0;
    double impossible_count = 0;
    for (int k = 0; k < cells; ++k)
        if (expected[k] < 0.5 && observed[k] >= 5) {
            ++impossible;
            impossible_count += observed[k];
        }
    if (impossible > 0)
        m += fmt::format("  {} cells where the pdf predicts < 0.5 samples hold {} samples\n",
                         impossible, impossible_count);
    m += "  θ rings (O, E, z):";
    for (int i = 0; i < nt; ++i) {
        const double zr = ring_e[i] > 0 ? (ring_o[i] - ring_e[i]) / std::sqrt(ring_e[i]) : 0.0;
        m += fmt::format("{}[{:.3g}°: {} / {:.1f} / {:+.1f}]", i % 4 == 0 ? "\n    " : " ",
                         theta_edge(i), ring_o[i], ring_e[i], zr);
    }
    m += "\n";
    r.message = std::move(m);
    r.observed = std::move(observed);
    r.expected = std::move(expected);
    if (verbose())
        fmt::print(stderr,
                   "[stats] sphere seed {}: p = {:.3g} (grid {:.3g}, θ {:.3g}, φ {:.3g}), ∫pdf = "
                   "{:.6f}, lost {}/{:.1f}\n",
                   cfg.seed, r.p_value, r.grid.p_value, r.theta_marginal.p_value,
                   r.phi_marginal.p_value, r.pdf_integral, r.lost, r.expected_lost);
    return r;
}

} // namespace lumis::stats
