// The statistical test kit: Pearson's chi-square goodness-of-fit test and the helpers every
// sampling test of lumis uses, and `lumis check-bsdf` too (so the command and the tests share one
// implementation). Header-only. In the library, under sampling/ (it draws with sampling/rng.h,
// and the tests of sampling and of every layer above use it):
//   lumis/sampling/stats/chi2.h         the chi-square distribution, Pearson's statistic with
//                                       pooling, Šidák
//   lumis/sampling/stats/sphere_chi2.h  chi2_sphere_test: a direction sampler against its pdf per
//                                       solid angle; integrate_sphere / pdf_integral_sphere
//   lumis/sampling/stats/quadrature.h, grid_chi2.h   the machinery underneath
// and, for the tests only, in tests/stats/:
//   stats/disk_chi2.h      chi2_disk_test: a point sampler on a disk against its pdf per area
//   stats/estimate.h       RunningStats (Welford), mean_and_stderr, within_z: unbiasedness tests
//
// ## What a sampling test proves
// A routine `sample(u) → ω` and its density `pdf(ω)` agree when the histogram of many samples
// matches the histogram the pdf predicts. We cut the domain into cells, count N samples per cell
// (O_i) and integrate N·pdf over each cell numerically (E_i). Under the hypothesis "the samples
// are distributed by pdf", X² = Σ (O_i − E_i)² / E_i follows a chi-square distribution with
// (cells − 1) degrees of freedom, provided every E_i is large enough: cells with E_i < 5 are
// pooled (pearson_chi2). The p-value is P(χ²_dof ≥ X²) = Q(dof/2, X²/2), the regularized upper
// incomplete gamma function (chi2_survival). A small p-value means the histogram is too far from
// the pdf to be chance: the sampler, the pdf, or both are wrong.
//
// ## Significance level and determinism
// - α = 0.01 per test file, Šidák-corrected: a file that runs k chi-square tests rejects one
//   when its p < sidak_alpha(0.01, k) = 1 − 0.99^(1/k). A correct implementation then fails the
//   file with probability 1 %, however many tests it holds. Each file states its k.
// - Seeds are fixed: every harness draws its u from lumis::Pcg32 seeded with the test's seed, so
//   CI is deterministic — a test that passes once passes always, and a failure reproduces bit for
//   bit. Do not "fix" a failure by changing the seed: at α = 1 % Šidák-corrected a failure is far
//   more likely a bug than bad luck. (Changing a seed is fine when a sampler's consumption of
//   random numbers changes; then every seed of the file is equally arbitrary.)
// - The tests can fail: tests/sampling/chi2_kit_test.cpp runs the harnesses against
//   deliberately wrong pdfs (a 5 % shape error, a wrong lobe, a localized defect, unaccounted
//   lost samples) and requires p < 1e-6, and checks that p-values of correct samplers are uniform.
//
// ## Testing a new sampling routine (microfacet BSDFs, triangle/rectangle/disk lights, envmaps)
//   #include "lumis/sampling/stats/sphere_chi2.h"
//   stats::SphereChi2Config cfg;            // 40 θ × 80 φ cells over the whole sphere, N = 1e6
//   cfg.seed = 17;                          // a fixed seed per test
//   const auto r = stats::chi2_sphere_test(
//       [&](Vec2 u, float u_extra) -> std::optional<Vec3> {  // nullopt = a lost sample
//           const auto s = bsdf.sample(wo, u_extra, u);
//           return s ? std::optional<Vec3>(s->wi) : std::nullopt; },
//       [&](Vec3 wi) { return bsdf.pdf(wo, wi); },          // per solid angle, whole sphere
//       cfg);
//   EXPECT_GT(r.p_value, kAlpha) << r.message;             // kAlpha = sidak_alpha(0.01, k)
//   EXPECT_EQ(r.non_unit, 0) << r.message;
// and separately that the pdf integrates to 1 (or to 1 − the lost fraction):
//   EXPECT_NEAR(stats::pdf_integral_sphere(pdf, cfg), 1.0, 1e-3);
// Then check that `sample` returns eval() and pdf() at the direction it drew, and that f·cos/pdf
// (or Li·cos/pdf) is unbiased against a closed form with stats::within_z.
//
// ## How the sphere harness works, and its knobs
// - Cells: θ × φ around the pole cfg.frame.n, θ ∈ [0, cfg.theta_max] binned in θ (default) or in
//   cos θ; directions beyond theta_max go to one "outside" cell, samples the routine rejects
//   (nullopt) to a "lost" cell whose expected count is N·(1 − ∫pdf). A pdf that integrates to
//   less than 1 must be matched by that many lost draws.
// - Three tests on one histogram: the θ×φ grid, its θ marginal (rings) and its φ marginal
//   (sectors), each with the outside and lost cells. Smooth shape errors drown in the noise of
//   3200 cells but stand out in 40 rings; localized errors need the grid. r.p_value is their
//   Šidák combination and counts as ONE test for the file's k.
// - Expected counts are integrated adaptively (quadrature.h) to 2 % of each cell's √E, robust to
//   steps (support boundaries, horizon cut-offs) and integrable singularities (a sphere light's
//   silhouette when sampled by area). r.message reports the integration error estimate and the
//   cells that stopped at the region budget (pdfs noisy at float resolution).
// - Resolve what you test. A lobe much narrower than a cell is tested only coarsely: align the
//   grid with the lobe (cfg.frame = Frame(axis)) and restrict it to the cap that holds all but
//   ~1e-6 of it (cfg.theta_max); for cones and sphere lights use θmax·1.05. The marginals then
//   resolve the lobe's shape (the warp tests catch a 5 % error in a Phong exponent of 1000).
// - Float rounding is real and the test sees it. With N = 1e6 the lost cell detects a pdf
//   normalization error of ~3e-5. Float directions quantize cos θ near the pole by 6e-8, and a
//   cosⁿ lobe computed from a float cos θ amplifies that, and the 6e-8 norm error of a float
//   unit vector, n-fold (1.2e-4 at n = 2000, 0.5 % at 80 000). Where such an error is inherent,
//   forgive it explicitly with cfg.normalization_slack (a fitted scale within ±slack, one
//   nuisance parameter) and say why; where it is a defect of the code (an avoidable
//   cancellation, say), fix the code rather than loosen the test — as lumis's power-cosine and
//   Phong pdfs do, taking 1 − cos θ without cancellation (sampling/warp.h), so that their tests
//   need no slack up to n = 100 000.
// - Keep N·(cells) balanced: with 3200 cells and N = 1e6 the average cell holds ~300 samples.
//   A harness call costs ~0.1–0.3 s in Release for N = 1e6.
// - LUMIS_STATS_VERBOSE=1 prints a one-line summary of every harness call, passing or not.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <span>
#include <vector>

namespace lumis::stats {

inline constexpr double kPiD = 3.14159265358979323846;

// Set LUMIS_STATS_VERBOSE=1 to have every harness print a one-line summary to stderr (passing
// tests included), e.g. to see how far from the threshold a sampler's p-values are.
inline bool verbose() {
    static const bool v = [] {
        const char* e = std::getenv("LUMIS_STATS_VERBOSE");
        return e != nullptr && e[0] != '\0' && e[0] != '0';
    }();
    return v;
}

// ---------------------------------------------------------------------------------------------
// The chi-square distribution.

namespace detail {

// Regularized lower incomplete gamma P(a, x) by its power series
//   P(a, x) = x^a e^{−x} / Γ(a+1) · Σ_{n≥0} x^n / ((a+1)(a+2)…(a+n)),
// which converges quickly for x < a + 1.
inline double gamma_p_series(double a, double x) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::abs(term) < std::abs(sum) * 1e-16) break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Regularized upper incomplete gamma Q(a, x) by its continued fraction
//   Γ(a, x) = e^{−x} x^a · 1/(x + 1 − a − 1·(1 − a)/(x + 3 − a − 2·(2 − a)/(x + 5 − a − …))),
// evaluated with the modified Lentz method; converges quickly for x ≥ a + 1.
inline double gamma_q_continued_fraction(double a, double x) {
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 100000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-16) break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

} // namespace detail

// Regularized upper incomplete gamma function Q(a, x) = Γ(a, x) / Γ(a), a > 0, x ≥ 0.
inline double gamma_q(double a, double x) {
    if (!(a > 0)) return std::numeric_limits<double>::quiet_NaN();
    if (std::isnan(x)) return x;
    if (x <= 0) return 1.0;
    if (std::isinf(x)) return 0.0;
    if (x < a + 1.0) return 1.0 - detail::gamma_p_series(a, x);
    return detail::gamma_q_continued_fraction(a, x);
}

// P(χ²_dof ≥ x): the p-value of a chi-square statistic x with `dof` degrees of freedom.
// dof ≤ 0 (a single cell, nothing to test) gives 1.
inline double chi2_survival(double x, int dof) {
    if (dof <= 0) return 1.0;
    return gamma_q(0.5 * dof, 0.5 * x);
}

// Šidák correction: the per-test level that keeps the family-wise error rate of n independent
// tests at α, 1 − (1 − α)^(1/n) (computed without cancellation for small α).
inline double sidak_alpha(double alpha, int n_tests) {
    if (n_tests <= 1) return alpha;
    return -std::expm1(std::log1p(-alpha) / n_tests);
}

// The p-value of the smallest of n p-values, Šidák-combined: 1 − (1 − p_min)^n.
inline double sidak_combine(double p_min, int n_tests) {
    if (n_tests <= 1) return p_min;
    return -std::expm1(n_tests * std::log1p(-std::min(p_min, 1.0)));
}

// ---------------------------------------------------------------------------------------------
// Pearson's test.

struct Chi2Result {
    double statistic = 0; // X² over the pooled cells
    int dof = 0;          // pooled cells − 1
    double p_value = 1;   // P(χ²_dof ≥ statistic)
    int cells = 0;        // cells after pooling
    int pooled_from = 0;  // how many input cells went into pooled (merged) cells
};

// Pearson's X² of observed against expected counts, pooling small cells: walking the cells in
// the order given, every cell with expected ≥ min_expected stands alone; the others are merged,
// in order, into a running pool that is closed as one cell as soon as its expected count reaches
// min_expected. A final pool still below min_expected is merged into the last closed pool (or,
// if there is none, into the standing cell with the smallest expectation). The order matters:
// the sphere harness sorts its cells by expected count first, so that low-density cells pool
// with each other (and a sample in a cell where the pdf is zero still weighs heavily).
inline Chi2Result pearson_chi2(std::span<const double> observed, std::span<const double> expected,
                               double min_expected = 5.0) {
    struct Cell {
        double o = 0, e = 0;
        int members = 0;
    };
    std::vector<Cell> cells;
    const size_t n = std::min(observed.size(), expected.size());
    cells.reserve(n);
    Cell pool;
    int last_pool = -1; // index in `cells` of the last closed pool
    for (size_t i = 0; i < n; ++i) {
        if (expected[i] >= min_expected) {
            cells.push_back({observed[i], expected[i], 1});
            continue;
        }
        pool.o += observed[i];
        pool.e += expected[i];
        ++pool.members;
        if (pool.e >= min_expected) {
            last_pool = static_cast<int>(cells.size());
            cells.push_back(pool);
            pool = {};
        }
    }
    if (pool.members > 0) {
        if (last_pool >= 0) {
            cells[last_pool].o += pool.o;
            cells[last_pool].e += pool.e;
            cells[last_pool].members += pool.members;
        } else if (!cells.empty()) {
            auto smallest = std::min_element(
                cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.e < b.e; });
            smallest->o += pool.o;
            smallest->e += pool.e;
            smallest->members += pool.members;
        } else {
            cells.push_back(pool);
        }
    }

    Chi2Result r;
    for (const Cell& c : cells) {
        if (c.members > 1) r.pooled_from += c.members;
        if (c.e > 0) {
            r.statistic += (c.o - c.e) * (c.o - c.e) / c.e;
        } else if (c.o > 0) {
            r.statistic = std::numeric_limits<double>::infinity(); // observed the impossible
        }
    }
    r.cells = static_cast<int>(cells.size());
    r.dof = r.cells - 1;
    r.p_value = chi2_survival(r.statistic, r.dof);
    return r;
}

inline Chi2Result pearson_chi2(const std::vector<double>& observed,
                               const std::vector<double>& expected, double min_expected = 5.0) {
    return pearson_chi2(std::span<const double>(observed), std::span<const double>(expected),
                        min_expected);
}

} // namespace lumis::stats
