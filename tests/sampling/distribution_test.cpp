// PiecewiseConstant1D and PiecewiseConstant2D (sampling/distribution.h): chi-square tests of
// the samples against |f| / ∫|f| computed here from the table (not from the class's own pdf),
// pdfs that integrate to 1, invert ∘ sample = identity, and the degenerate tables (all zero,
// zero rows, a single non-zero cell, u at 0 and at the largest float below 1).
//
// Significance: kChi2Tests chi-square tests in this file must accept, each at
// α = sidak_alpha(0.01, kChi2Tests); fixed seeds (see lumis/sampling/stats/chi2.h). The tests that
// must reject a deliberately wrong pdf ask for p < 1e-6.
#include <cfloat>
#include <cmath>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/sampling/distribution.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/grid_chi2.h"
#include "stats/discrete_chi2.h"

namespace lumis {
namespace {

using stats::chi2_nonzero;
using stats::probabilities;
using stats::report;
using stats::rng_for;

// 1D continuous, 1D discrete, 1D (cell, u_remapped) joint, 2D sub-cell grid, 2D random table,
// 2D discrete.
constexpr int kChi2Tests = 6;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
constexpr double kReject = 1e-6;
constexpr int kSamples = 1'000'000;

// u over [0, 1) including both ends (0 and the largest float below 1).
std::vector<float> u_grid(int n = 4097) {
    std::vector<float> us;
    for (int i = 0; i < n; ++i) us.push_back(i == n - 1 ? kOneMinusEpsilon : float(i) / (n - 1));
    return us;
}

// A 5 % error in cell `i`, renormalised: what a subtly wrong pdf predicts.
std::vector<double> with_error(std::vector<double> expected, size_t i, double factor = 1.05) {
    double before = 0, after = 0;
    for (double e : expected) before += e;
    expected[i] *= factor;
    for (double e : expected) after += e;
    for (double& e : expected) e *= before / after;
    return expected;
}

// ---------------------------------------------------------------------------------------------
// 1D

// Zero cells inside and at both ends, a negative value (its absolute value is used).
const std::vector<float> kF1 = {0, 1, 3, 0.5f, 0, 0, 7, 2, -4, 0};
constexpr float kMin1 = -1, kMax1 = 3;

// The histogram of 1D samples over `sub` bins per cell, and its expectation N p_i / sub.
struct Histogram1D {
    std::vector<double> observed, expected;
    int64_t in_zero_cells = 0, outside = 0;
};

Histogram1D histogram_1d(const PiecewiseConstant1D& d, const std::vector<float>& f, float min,
                         float max, int sub, uint64_t seed) {
    const int n = static_cast<int>(f.size()), bins = n * sub;
    const std::vector<double> p = probabilities(f);
    Histogram1D h;
    h.observed.assign(bins, 0.0);
    for (int b = 0; b < bins; ++b) h.expected.push_back(double(kSamples) * p[b / sub] / sub);
    Pcg32 rng = rng_for(seed);
    for (int k = 0; k < kSamples; ++k) {
        const float x = d.sample(rng.next_float()).x;
        if (!(x >= min && x < max)) {
            ++h.outside;
            continue;
        }
        const int b = std::min(int((double(x) - min) / (double(max) - min) * bins), bins - 1);
        h.observed[b] += 1;
        if (f[b / sub] == 0) ++h.in_zero_cells;
    }
    return h;
}

TEST(PiecewiseConstant1D, ContinuousChi2) {
    const PiecewiseConstant1D d(kF1, kMin1, kMax1);
    // 4 bins per cell: the test sees the density within each cell, not only the cell's mass.
    const Histogram1D h = histogram_1d(d, kF1, kMin1, kMax1, 4, 101);
    const auto r = chi2_nonzero(h.observed, h.expected);
    report("PiecewiseConstant1D.ContinuousChi2", r.p_value);
    EXPECT_GT(r.p_value, kAlpha) << "X² = " << r.statistic << ", dof = " << r.dof;
    EXPECT_EQ(h.in_zero_cells, 0);
    EXPECT_EQ(h.outside, 0);
}

TEST(PiecewiseConstant1D, ContinuousChi2RejectsAWrongPdf) {
    const PiecewiseConstant1D d(kF1, kMin1, kMax1);
    const Histogram1D h = histogram_1d(d, kF1, kMin1, kMax1, 4, 102);
    // 5 % more density in the left half of cell 2 (bins 8, 9) than the sampler draws.
    std::vector<double> wrong = with_error(h.expected, 8);
    wrong = with_error(wrong, 9);
    EXPECT_LT(chi2_nonzero(h.observed, wrong).p_value, kReject);
    // A density that is uniform within cells but tilted (a sampler that ignores the cdf's
    // linearity would draw this) is also caught: 5 % moved from the first to the last bin of
    // the heaviest cell.
    std::vector<double> tilted = h.expected;
    tilted[24] *= 0.95;
    tilted[27] += h.expected[24] * 0.05;
    EXPECT_LT(chi2_nonzero(h.observed, tilted).p_value, kReject);
}

TEST(PiecewiseConstant1D, SampleAgreesWithPdf) {
    const PiecewiseConstant1D d(kF1, kMin1, kMax1);
    const double width = double(kMax1 - kMin1) / kF1.size();
    double sum = 0;
    for (float v : kF1) sum += std::abs(v);
    EXPECT_NEAR(d.integral(), sum * width, 1e-6);
    for (float u : u_grid()) {
        const DistributionSample1D s = d.sample(u);
        ASSERT_TRUE(s.x >= kMin1 && s.x < kMax1) << u;
        ASSERT_EQ(s.offset, d.cell_of(s.x)) << u;
        ASSERT_NE(kF1[s.offset], 0.0f) << "u = " << u << " landed in an empty cell";
        ASSERT_EQ(s.pdf, d.pdf(s.x)) << u;
        ASSERT_NEAR(s.pdf, std::abs(kF1[s.offset]) / (sum * width), 1e-6) << u;
    }
    EXPECT_EQ(d.pdf(kMin1 - 0.01f), 0.0f);
    EXPECT_EQ(d.pdf(kMax1 + 0.01f), 0.0f);
    EXPECT_EQ(d.pdf(NAN), 0.0f);
}

TEST(PiecewiseConstant1D, PdfIntegratesToOneAndPmfSumsToOne) {
    const PiecewiseConstant1D d(kF1, kMin1, kMax1);
    // Midpoint rule on 1000 steps per cell: exact for a piecewise-constant pdf.
    const int steps = 1000 * static_cast<int>(kF1.size());
    const double h = double(kMax1 - kMin1) / steps;
    double integral = 0;
    for (int i = 0; i < steps; ++i) integral += d.pdf(float(kMin1 + (i + 0.5) * h)) * h;
    EXPECT_NEAR(integral, 1.0, 1e-6);
    double pmf_sum = 0;
    const std::vector<double> p = probabilities(kF1);
    for (int i = 0; i < d.size(); ++i) {
        pmf_sum += d.discrete_pmf(i);
        EXPECT_NEAR(d.discrete_pmf(i), p[i], 1e-7) << i;
    }
    EXPECT_NEAR(pmf_sum, 1.0, 1e-6);
    EXPECT_EQ(d.discrete_pmf(-1), 0.0f);
    EXPECT_EQ(d.discrete_pmf(d.size()), 0.0f);
}

TEST(PiecewiseConstant1D, DiscreteChi2) {
    const PiecewiseConstant1D d(kF1, kMin1, kMax1);
    const std::vector<double> p = probabilities(kF1);
    std::vector<double> observed(kF1.size(), 0.0), expected;
    for (double pi : p) expected.push_back(kSamples * pi);
    Pcg32 rng = rng_for(103);
    for (int k = 0; k < kSamples; ++k) {
        const DiscreteSample s = d.sample_discrete(rng.next_float());
        observed[s.index] += 1;
        ASSERT_EQ(s.pmf, d.discrete_pmf(s.index));
    }
    const auto r = chi2_nonzero(observed, expected);
    report("PiecewiseConstant1D.DiscreteChi2", r.p_value);
    EXPECT_GT(r.p_value, kAlpha) << "X² = " << r.statistic << ", dof = " << r.dof;
    for (size_t i = 0; i < kF1.size(); ++i)
        if (kF1[i] == 0) {
            EXPECT_EQ(observed[i], 0) << i;
        }
    // The same counts reject a pmf 5 % off in one cell.
    EXPECT_LT(chi2_nonzero(observed, with_error(expected, 2)).p_value, kReject);
}

// u_remapped must be uniform in [0, 1) given the chosen cell: a (cell × 16 bins) histogram.
TEST(PiecewiseConstant1D, RemappedUIsUniformGivenTheCell) {
    const PiecewiseConstant1D d(kF1, kMin1, kMax1);
    const auto r = stats::chi2_remapped_uniform([&](float u) { return d.sample_discrete(u); },
                                                probabilities(kF1), 104, kSamples);
    EXPECT_EQ(r.outside_unit, 0);
    report("PiecewiseConstant1D.RemappedUIsUniformGivenTheCell", r.chi2.p_value);
    EXPECT_GT(r.chi2.p_value, kAlpha) << "X² = " << r.chi2.statistic << ", dof = " << r.chi2.dof;
}

TEST(PiecewiseConstant1D, InvertIsTheInverseOfSample) {
    const PiecewiseConstant1D d(kF1, kMin1, kMax1);
    for (float u : u_grid()) {
        const float x = d.sample(u).x;
        const std::optional<float> back = d.invert(x);
        ASSERT_TRUE(back.has_value()) << u;
        ASSERT_NEAR(*back, u, 2e-6) << "x = " << x;
        ASSERT_LT(*back, 1.0f);
    }
    // And sample ∘ invert on points of non-empty cells.
    for (int i = 0; i <= 4000; ++i) {
        const float x = kMin1 + (kMax1 - kMin1) * float(i) / 4000.0f;
        if (d.pdf(x) == 0) {
            EXPECT_FALSE(d.invert(x).has_value()) << x;
            continue;
        }
        const std::optional<float> u = d.invert(x);
        ASSERT_TRUE(u.has_value()) << x;
        if (x < kMax1) {
            ASSERT_NEAR(d.sample(*u).x, x, 4e-6) << x;
        }
    }
    EXPECT_FALSE(d.invert(kMin1 - 0.5f).has_value());
    EXPECT_FALSE(d.invert(kMax1 + 0.5f).has_value());
    EXPECT_FALSE(d.invert(NAN).has_value());
}

void expect_sane_1d(const PiecewiseConstant1D& d, const std::vector<float>& f, const char* what) {
    std::vector<float> us = u_grid(1025);
    us.insert(us.end(), {0.0f, 1e-30f, FLT_TRUE_MIN, 0x1.fffffcp-1f, kOneMinusEpsilon,
                         // outside [0, 1): clamped
                         -0.5f, 1.0f, 2.0f, NAN, INFINITY});
    const bool all_zero = std::all_of(f.begin(), f.end(), [](float v) { return v == 0; });
    for (float u : us) {
        const DistributionSample1D s = d.sample(u);
        ASSERT_TRUE(std::isfinite(s.x) && s.x >= d.min() && s.x < d.max()) << what << " u=" << u;
        ASSERT_TRUE(std::isfinite(s.pdf) && s.pdf > 0) << what << " u=" << u;
        ASSERT_TRUE(all_zero || f[s.offset] != 0) << what << ": empty cell at u=" << u;
        ASSERT_EQ(s.offset, d.cell_of(s.x)) << what << " u=" << u;
        const DiscreteSample ds = d.sample_discrete(u);
        ASSERT_TRUE(all_zero || f[ds.index] != 0) << what << ": empty cell at u=" << u;
        ASSERT_TRUE(std::isfinite(ds.pmf) && ds.pmf > 0) << what << " u=" << u;
        ASSERT_TRUE(ds.u_remapped >= 0 && ds.u_remapped < 1) << what << " u=" << u;
    }
}

TEST(PiecewiseConstant1D, AllZeroIsUniform) {
    const std::vector<float> f(7, 0.0f);
    const PiecewiseConstant1D d(f, 2, 5);
    EXPECT_EQ(d.integral(), 0.0f);
    EXPECT_FLOAT_EQ(d.pdf(3.3f), 1.0f / 3.0f);
    EXPECT_FLOAT_EQ(d.discrete_pmf(4), 1.0f / 7.0f);
    EXPECT_NEAR(d.sample(0.5f).x, 3.5f, 1e-6f);
    EXPECT_NEAR(*d.invert(4.25f), 0.75f, 1e-6f);
    expect_sane_1d(d, f, "all zero");
}

TEST(PiecewiseConstant1D, SingleNonZeroCell) {
    for (int cell : {0, 537, 999}) {
        std::vector<float> f(1000, 0.0f);
        f[cell] = 2.5f;
        const PiecewiseConstant1D d(f);
        expect_sane_1d(d, f, "single cell");
        for (float u : {0.0f, 0.5f, kOneMinusEpsilon}) {
            const DistributionSample1D s = d.sample(u);
            EXPECT_EQ(s.offset, cell);
            EXPECT_FLOAT_EQ(s.pdf, 1000.0f);
            EXPECT_EQ(d.sample_discrete(u).pmf, 1.0f);
        }
    }
    const std::vector<float> one = {3.0f};
    const PiecewiseConstant1D d(one, -1, 1);
    expect_sane_1d(d, one, "one cell");
    EXPECT_FLOAT_EQ(d.pdf(0.3f), 0.5f);
    EXPECT_NEAR(d.sample(0.25f).x, -0.5f, 1e-6f);
}

TEST(PiecewiseConstant1D, ExtremeValues) {
    // Twelve orders of magnitude either side, denormals, the largest float: no NaN, no ∞, no
    // sample in an empty cell. The denormal's probability (~1e-83) is below float range, so it
    // is dropped: its pdf would round to 0.
    const std::vector<float> f = {FLT_TRUE_MIN, 0, 1e-30f, FLT_MAX, 0, FLT_MAX, 1e30f, 0};
    const PiecewiseConstant1D d(f, -1e3f, 1e3f);
    expect_sane_1d(d, std::vector<float>{0, 0, 1e-30f, FLT_MAX, 0, FLT_MAX, 1e30f, 0}, "extreme");
    EXPECT_TRUE(std::isfinite(d.pdf(-999.0f)));
    EXPECT_EQ(d.pdf(-999.0f), 0.0f);
    const std::vector<float> tiny = {FLT_TRUE_MIN, 0, FLT_TRUE_MIN};
    expect_sane_1d(PiecewiseConstant1D(tiny), tiny, "denormals");
}

TEST(PiecewiseConstant1D, RejectsBadInput) {
    const std::vector<float> ok = {1, 2};
    EXPECT_THROW(PiecewiseConstant1D(std::vector<float>{}), Error);
    EXPECT_THROW(PiecewiseConstant1D(std::vector<float>{1, NAN}), Error);
    EXPECT_THROW(PiecewiseConstant1D(std::vector<float>{INFINITY, 1}), Error);
    EXPECT_THROW(PiecewiseConstant1D(ok, 1, 1), Error);
    EXPECT_THROW(PiecewiseConstant1D(ok, 2, 1), Error);
    EXPECT_THROW(PiecewiseConstant1D(ok, 0, INFINITY), Error);
    EXPECT_THROW(PiecewiseConstant1D(ok, -FLT_MAX, FLT_MAX), Error); // width overflows
}

// ---------------------------------------------------------------------------------------------
// 2D

// 12 × 8 cells: two zero rows (2 and 7, the last), zero cells, a negative value.
std::vector<float> table_2d(int nu, int nv) {
    std::vector<float> f(nu * nv);
    for (int v = 0; v < nv; ++v)
        for (int u = 0; u < nu; ++u) {
            float x = 1.0f + float((u * 7 + v * 5) % 11);
            if ((u + 2 * v) % 5 == 0) x = 0;
            if (v == 2 || v == nv - 1) x = 0;
            f[v * nu + u] = x;
        }
    f[3 * nu + 4] = -6.0f;
    f[5 * nu + 10] = 40.0f; // a heavy cell
    return f;
}

constexpr int kNu = 12, kNv = 8;
const Vec2 kMin2(-2.0f, 0.5f), kMax2(1.0f, 2.5f);

// A histogram of 2D samples with `sub` × `sub` bins per table cell.
struct Histogram2D {
    std::vector<double> observed, expected;
    int cols = 0, rows = 0;
    int64_t in_zero_cells = 0, outside = 0;
};

Histogram2D histogram_2d(const PiecewiseConstant2D& d, const std::vector<float>& f, int nu, int nv,
                         Vec2 min, Vec2 max, int sub, uint64_t seed) {
    Histogram2D h;
    h.cols = nu * sub;
    h.rows = nv * sub;
    const std::vector<double> p = probabilities(f);
    h.observed.assign(h.cols * h.rows, 0.0);
    h.expected.assign(h.cols * h.rows, 0.0);
    for (int r = 0; r < h.rows; ++r)
        for (int c = 0; c < h.cols; ++c)
            h.expected[r * h.cols + c] = kSamples * p[(r / sub) * nu + c / sub] / (sub * sub);
    Pcg32 rng = rng_for(seed);
    for (int k = 0; k < kSamples; ++k) {
        const float u0 = rng.next_float(), u1 = rng.next_float();
        const Vec2 q = d.sample(Vec2(u0, u1)).p;
        if (!(q.x >= min.x && q.x < max.x && q.y >= min.y && q.y < max.y)) {
            ++h.outside;
            continue;
        }
        const int c =
            std::min(int((double(q.x) - min.x) / (double(max.x) - min.x) * h.cols), h.cols - 1);
        const int r =
            std::min(int((double(q.y) - min.y) / (double(max.y) - min.y) * h.rows), h.rows - 1);
        h.observed[r * h.cols + c] += 1;
        if (f[(r / sub) * nu + c / sub] == 0) ++h.in_zero_cells;
    }
    return h;
}

TEST(PiecewiseConstant2D, Chi2WithinCells) {
    const std::vector<float> f = table_2d(kNu, kNv);
    const PiecewiseConstant2D d(f, kNu, kNv, kMin2, kMax2);
    // 2 × 2 bins per cell (24 × 16): grid, row marginal and column marginal (stats/grid_chi2.h).
    const Histogram2D h = histogram_2d(d, f, kNu, kNv, kMin2, kMax2, 2, 201);
    const stats::GridChi2 g =
        stats::grid_chi2(h.observed, h.expected, h.rows, h.cols, {double(h.outside)}, {0.0}, 5.0);
    report("PiecewiseConstant2D.Chi2WithinCells", g.p_value);
    EXPECT_GT(g.p_value, kAlpha) << "grid p " << g.grid.p_value << ", rows " << g.rows.p_value
                                 << ", columns " << g.columns.p_value;
    EXPECT_EQ(h.in_zero_cells, 0);
    EXPECT_EQ(h.outside, 0);
}

TEST(PiecewiseConstant2D, Chi2RejectsAWrongPdf) {
    const std::vector<float> f = table_2d(kNu, kNv);
    const PiecewiseConstant2D d(f, kNu, kNv, kMin2, kMax2);
    const Histogram2D h = histogram_2d(d, f, kNu, kNv, kMin2, kMax2, 1, 202);
    // 5 % off in the heavy cell (10, 5).
    const std::vector<double> wrong = with_error(h.expected, 5 * kNu + 10);
    const stats::GridChi2 g =
        stats::grid_chi2(h.observed, wrong, h.rows, h.cols, {double(h.outside)}, {0.0}, 5.0);
    EXPECT_LT(g.p_value, kReject);
}

// A larger table of random values, 30 % of them zero, over 64 × 32 cells.
TEST(PiecewiseConstant2D, Chi2RandomTable) {
    constexpr int nu = 64, nv = 32;
    Pcg32 values = rng_for(7);
    std::vector<float> f(nu * nv);
    for (float& x : f) x = values.next_float() < 0.3f ? 0.0f : std::exp(4 * values.next_float());
    const PiecewiseConstant2D d(f, nu, nv);
    const Histogram2D h = histogram_2d(d, f, nu, nv, Vec2(0, 0), Vec2(1, 1), 1, 203);
    const stats::GridChi2 g =
        stats::grid_chi2(h.observed, h.expected, h.rows, h.cols, {double(h.outside)}, {0.0}, 5.0);
    report("PiecewiseConstant2D.Chi2RandomTable", g.p_value);
    EXPECT_GT(g.p_value, kAlpha) << "grid p " << g.grid.p_value << ", rows " << g.rows.p_value
                                 << ", columns " << g.columns.p_value;
    EXPECT_EQ(h.in_zero_cells, 0);
}

// The discrete 2D sample picks cells in proportion to |f|, with the pmf it reports, never a
// zero cell, and hands back a u uniform within the cell's slice.
TEST(PiecewiseConstant2D, DiscreteChi2) {
    constexpr int nu = 16, nv = 8;
    Pcg32 values = rng_for(8);
    std::vector<float> f(nu * nv);
    for (float& x : f) x = values.next_float() < 0.3f ? 0.0f : std::exp(3 * values.next_float());
    const PiecewiseConstant2D d(f, nu, nv, Vec2(-1, 2), Vec2(3, 4));
    const std::vector<double> p = probabilities(f);
    std::vector<double> observed(f.size(), 0.0), expected;
    for (double pi : p) expected.push_back(kSamples * pi);
    double pmf_sum = 0;
    for (int iv = 0; iv < nv; ++iv)
        for (int iu = 0; iu < nu; ++iu) {
            EXPECT_NEAR(d.discrete_pmf(iu, iv), p[iv * nu + iu], 1e-6) << iu << " " << iv;
            pmf_sum += d.discrete_pmf(iu, iv);
        }
    EXPECT_NEAR(pmf_sum, 1.0, 1e-5);
    EXPECT_EQ(d.discrete_pmf(nu, 0), 0.0f);
    EXPECT_EQ(d.discrete_pmf(0, -1), 0.0f);
    Pcg32 rng = rng_for(204);
    for (int k = 0; k < kSamples; ++k) {
        const DiscreteSample2D s = d.sample_discrete({rng.next_float(), rng.next_float()});
        observed[s.iv * nu + s.iu] += 1;
        ASSERT_EQ(s.pmf, d.discrete_pmf(s.iu, s.iv));
        ASSERT_TRUE(s.u_remapped.x >= 0 && s.u_remapped.x < 1 && s.u_remapped.y >= 0 &&
                    s.u_remapped.y < 1);
    }
    const auto r = chi2_nonzero(observed, expected);
    report("PiecewiseConstant2D.DiscreteChi2", r.p_value);
    EXPECT_GT(r.p_value, kAlpha) << "X² = " << r.statistic << ", dof = " << r.dof;
    for (size_t i = 0; i < f.size(); ++i)
        if (f[i] == 0) {
            EXPECT_EQ(observed[i], 0) << i;
        }
    size_t big = 0; // the largest cell: a pmf 5 % off there is rejected by the same counts
    for (size_t i = 0; i < f.size(); ++i) big = f[i] > f[big] ? i : big;
    EXPECT_LT(chi2_nonzero(observed, with_error(expected, big)).p_value, kReject);
}

TEST(PiecewiseConstant2D, PdfMatchesTableAndIntegratesToOne) {
    const std::vector<float> f = table_2d(kNu, kNv);
    const PiecewiseConstant2D d(f, kNu, kNv, kMin2, kMax2);
    const double cw = double(kMax2.x - kMin2.x) / kNu, ch = double(kMax2.y - kMin2.y) / kNv;
    double sum = 0;
    for (float v : f) sum += std::abs(v);
    EXPECT_NEAR(d.integral(), sum * cw * ch, 1e-4);
    // Midpoint rule on 4 × 4 points per cell.
    double integral = 0;
    for (int v = 0; v < kNv * 4; ++v)
        for (int u = 0; u < kNu * 4; ++u) {
            const Vec2 p(float(kMin2.x + (u + 0.5) * cw / 4), float(kMin2.y + (v + 0.5) * ch / 4));
            const float pdf = d.pdf(p);
            EXPECT_NEAR(pdf, std::abs(f[(v / 4) * kNu + u / 4]) / (sum * cw * ch), 1e-6);
            integral += pdf * cw * ch / 16;
        }
    EXPECT_NEAR(integral, 1.0, 1e-5);
    EXPECT_EQ(d.pdf(Vec2(kMin2.x - 0.1f, 1.0f)), 0.0f);
    EXPECT_EQ(d.pdf(Vec2(0.0f, kMax2.y + 0.1f)), 0.0f);
    // sample returns pdf(p).
    for (float a : u_grid(129))
        for (float b : u_grid(129)) {
            const DistributionSample2D s = d.sample(Vec2(a, b));
            ASSERT_EQ(s.pdf, d.pdf(s.p)) << a << " " << b;
            ASSERT_GT(s.pdf, 0.0f) << a << " " << b;
        }
}

TEST(PiecewiseConstant2D, InvertIsTheInverseOfSample) {
    const std::vector<float> f = table_2d(kNu, kNv);
    const PiecewiseConstant2D d(f, kNu, kNv, kMin2, kMax2);
    for (float a : u_grid(257))
        for (float b : u_grid(257)) {
            const Vec2 p = d.sample(Vec2(a, b)).p;
            const std::optional<Vec2> u = d.invert(p);
            ASSERT_TRUE(u.has_value()) << a << " " << b;
            ASSERT_NEAR(u->x, a, 4e-6) << a << " " << b;
            ASSERT_NEAR(u->y, b, 4e-6) << a << " " << b;
        }
    // A point in a zero row or a zero cell came from no u.
    EXPECT_FALSE(d.invert(Vec2(0.0f, kMin2.y + 2.5f * (kMax2.y - kMin2.y) / kNv)).has_value());
    EXPECT_FALSE(d.invert(Vec2(kMin2.x + 0.5f * (kMax2.x - kMin2.x) / kNu, kMin2.y + 0.01f))
                     .has_value()); // cell (0, 0) is zero
    EXPECT_FALSE(d.invert(Vec2(kMax2.x + 1.0f, 1.0f)).has_value());
}

void expect_sane_2d(const PiecewiseConstant2D& d, const std::vector<float>& f, int nu, int nv,
                    Vec2 min, Vec2 max, const char* what) {
    std::vector<float> us = u_grid(65);
    us.insert(us.end(), {1e-30f, 0x1.fffffcp-1f, -1.0f, 1.0f, NAN});
    const bool all_zero = std::all_of(f.begin(), f.end(), [](float v) { return v == 0; });
    for (float a : us)
        for (float b : us) {
            const DistributionSample2D s = d.sample(Vec2(a, b));
            ASSERT_TRUE(std::isfinite(s.pdf) && s.pdf > 0) << what << " u=" << a << "," << b;
            ASSERT_TRUE(s.p.x >= min.x && s.p.x < max.x && s.p.y >= min.y && s.p.y < max.y)
                << what << " u=" << a << "," << b;
            const int c = std::min(int((s.p.x - min.x) / (max.x - min.x) * nu), nu - 1);
            const int r = std::min(int((s.p.y - min.y) / (max.y - min.y) * nv), nv - 1);
            ASSERT_TRUE(all_zero || f[r * nu + c] != 0)
                << what << ": empty cell at u=" << a << "," << b;
        }
}

TEST(PiecewiseConstant2D, DegenerateTables) {
    {
        const std::vector<float> f(6 * 5, 0.0f);
        const PiecewiseConstant2D d(f, 6, 5, Vec2(0, 0), Vec2(2, 4));
        EXPECT_EQ(d.integral(), 0.0f);
        EXPECT_FLOAT_EQ(d.pdf(Vec2(1.3f, 0.2f)), 1.0f / 8.0f);
        expect_sane_2d(d, f, 6, 5, Vec2(0, 0), Vec2(2, 4), "all zero");
    }
    // A single non-zero cell, inside and at the two corners the extreme u reach.
    for (int cell : {5 + 11 * 16, 0, 16 * 16 - 1}) {
        std::vector<float> f(16 * 16, 0.0f);
        f[cell] = 0.125f;
        const PiecewiseConstant2D d(f, 16, 16);
        expect_sane_2d(d, f, 16, 16, Vec2(0, 0), Vec2(1, 1), "single cell");
        EXPECT_FLOAT_EQ(d.sample(Vec2(0.3f, 0.6f)).pdf, 256.0f);
    }
    // Only the first and last rows, each with one cell at the far end.
    {
        std::vector<float> f(9 * 7, 0.0f);
        f[0] = 1;
        f[9 * 7 - 1] = 1e-20f;
        const PiecewiseConstant2D d(f, 9, 7);
        expect_sane_2d(d, f, 9, 7, Vec2(0, 0), Vec2(1, 1), "corners");
    }
    // One row, one column.
    {
        const std::vector<float> row = {0, 2, 0, 1};
        expect_sane_2d(PiecewiseConstant2D(row, 4, 1), row, 4, 1, Vec2(0, 0), Vec2(1, 1), "row");
        expect_sane_2d(PiecewiseConstant2D(row, 1, 4), row, 1, 4, Vec2(0, 0), Vec2(1, 1), "col");
    }
    // Extreme values: the largest floats (row sums overflow float) and denormals.
    {
        const std::vector<float> f = {FLT_MAX, FLT_MAX, 0, FLT_TRUE_MIN, 0, 1e-30f};
        const PiecewiseConstant2D d(f, 3, 2);
        expect_sane_2d(d, {FLT_MAX, FLT_MAX, 0, 0, 0, 1e-30f}, 3, 2, Vec2(0, 0), Vec2(1, 1),
                       "extreme");
    }
}

TEST(PiecewiseConstant2D, RejectsBadInput) {
    const std::vector<float> f(12, 1.0f);
    EXPECT_THROW(PiecewiseConstant2D(f, 5, 2), Error);
    EXPECT_THROW(PiecewiseConstant2D(f, 0, 12), Error);
    EXPECT_THROW(PiecewiseConstant2D(f, 4, 3, Vec2(0, 1), Vec2(1, 1)), Error);
    std::vector<float> bad = f;
    bad[7] = NAN;
    EXPECT_THROW(PiecewiseConstant2D(bad, 4, 3), Error);
}

} // namespace
} // namespace lumis
