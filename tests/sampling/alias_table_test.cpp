// AliasTable (sampling/alias_table.h): chi-square tests of the drawn indices against w_i / Σw
// and of u_remapped given the index, an exact check of the table's probabilities by sweeping u
// over a fine regular grid, weights of zero never drawn, degenerate and invalid weights.
//
// Significance: kChi2Tests chi-square tests in this file must accept, each at
// α = sidak_alpha(0.01, kChi2Tests); fixed seeds (see lumis/sampling/stats/chi2.h). The tests that
// must reject a deliberately wrong pmf ask for p < 1e-6.
#include <cfloat>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/sampling/alias_table.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "stats/discrete_chi2.h"

namespace lumis {
namespace {

using stats::chi2_nonzero;
using stats::probabilities;
using stats::report;
using stats::rng_for;

// Counts of the small table, (index × u_remapped) of the small table, counts of a random table.
constexpr int kChi2Tests = 3;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
constexpr double kReject = 1e-6;
constexpr int kSamples = 1'000'000;

// Zeros (at the start, inside, at the end), a tiny weight, a dominant one.
const std::vector<float> kWeights = {0, 1, 3, 0.25f, 10, 0, 2, 7, 0.01f, 5, 0};

std::vector<double> counts(const AliasTable& t, uint64_t seed, int n = kSamples) {
    std::vector<double> c(t.size(), 0.0);
    Pcg32 rng = rng_for(seed);
    for (int k = 0; k < n; ++k) c[t.sample(rng.next_float()).index] += 1;
    return c;
}

TEST(AliasTable, Chi2) {
    const AliasTable t(kWeights);
    const std::vector<double> p = probabilities(kWeights);
    const std::vector<double> observed = counts(t, 301);
    std::vector<double> expected;
    for (double pi : p) expected.push_back(kSamples * pi);
    const auto r = chi2_nonzero(observed, expected);
    report("AliasTable.Chi2", r.p_value);
    EXPECT_GT(r.p_value, kAlpha) << "X² = " << r.statistic << ", dof = " << r.dof;
    for (size_t i = 0; i < kWeights.size(); ++i)
        if (kWeights[i] == 0) {
            EXPECT_EQ(observed[i], 0) << i;
        }
}

// The test has power: the same counts reject a pmf 5 % off in one index (weight 3 of 28.26).
TEST(AliasTable, Chi2RejectsAWrongPmf) {
    const AliasTable t(kWeights);
    std::vector<double> p = probabilities(kWeights);
    p[2] *= 1.05;
    double sum = 0;
    for (double pi : p) sum += pi;
    std::vector<double> wrong;
    for (double pi : p) wrong.push_back(kSamples * pi / sum);
    EXPECT_LT(chi2_nonzero(counts(t, 302), wrong).p_value, kReject);
}

// u_remapped must be uniform in [0, 1) given the index: a (index × 16 bins) histogram.
TEST(AliasTable, RemappedUIsUniformGivenTheIndex) {
    const AliasTable t(kWeights);
    const auto r = stats::chi2_remapped_uniform([&](float u) { return t.sample(u); },
                                                probabilities(kWeights), 303, kSamples);
    EXPECT_EQ(r.outside_unit, 0);
    report("AliasTable.RemappedUIsUniformGivenTheIndex", r.chi2.p_value);
    EXPECT_GT(r.chi2.p_value, kAlpha) << "X² = " << r.chi2.statistic << ", dof = " << r.chi2.dof;
}

// 1000 weights over six orders of magnitude, a third of them zero.
TEST(AliasTable, Chi2RandomWeights) {
    Pcg32 values = rng_for(9);
    std::vector<float> w(1000);
    for (float& x : w)
        x = values.next_float() < 0.33f ? 0.0f : std::pow(10.0f, 6 * values.next_float() - 3);
    const AliasTable t(w);
    const std::vector<double> p = probabilities(w);
    const std::vector<double> observed = counts(t, 304, 2 * kSamples);
    std::vector<double> expected;
    for (double pi : p) expected.push_back(2.0 * kSamples * pi);
    // Sorted by expectation before pooling, so that the smallest weights pool with each other.
    std::vector<size_t> order(w.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p[a] < p[b]; });
    std::vector<double> o, e;
    for (size_t i : order) {
        if (p[i] == 0) {
            ASSERT_EQ(observed[i], 0) << i;
            continue;
        }
        o.push_back(observed[i]);
        e.push_back(expected[i]);
    }
    const auto r = stats::pearson_chi2(o, e);
    report("AliasTable.Chi2RandomWeights", r.p_value);
    EXPECT_GT(r.p_value, kAlpha) << "X² = " << r.statistic << ", dof = " << r.dof;
}

// Not statistical: u swept over a regular grid of M points hits index i about M p_i times,
// within the rounding of each bucket's threshold (one grid point per bucket that holds i).
TEST(AliasTable, RegularSweepReproducesThePmf) {
    for (const std::vector<float>& w :
         {kWeights, std::vector<float>{1, 1, 1, 1, 1}, std::vector<float>{1e-6f, 1, 0, 1e6f},
          std::vector<float>{5}}) {
        const AliasTable t(w);
        const int n = t.size();
        const int m = n * (1 << 20);
        std::vector<double> c(n, 0.0);
        for (int j = 0; j < m; ++j) c[t.sample(float((j + 0.5) / m)).index] += 1;
        const std::vector<double> p = probabilities(w);
        for (int i = 0; i < n; ++i)
            EXPECT_NEAR(c[i] / m, p[i], 4.0 * n / m) << "index " << i << " of " << n;
    }
}

TEST(AliasTable, PmfIsTheNormalisedWeight) {
    const AliasTable t(kWeights);
    const std::vector<double> p = probabilities(kWeights);
    double sum = 0;
    for (int i = 0; i < t.size(); ++i) {
        EXPECT_NEAR(t.pmf(i), p[i], 1e-7) << i;
        sum += t.pmf(i);
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
    EXPECT_EQ(t.pmf(-1), 0.0f);
    EXPECT_EQ(t.pmf(t.size()), 0.0f);
    EXPECT_EQ(t.size(), static_cast<int>(kWeights.size()));
    Pcg32 rng = rng_for(305);
    for (int k = 0; k < 10000; ++k) {
        const DiscreteSample s = t.sample(rng.next_float());
        ASSERT_EQ(s.pmf, t.pmf(s.index));
    }
}

void expect_sane(const AliasTable& t, const std::vector<float>& w, const char* what) {
    std::vector<float> us;
    for (int i = 0; i <= 4096; ++i) us.push_back(float(i) / 4096);
    us.insert(us.end(), {kOneMinusEpsilon, 0x1.fffffcp-1f, FLT_TRUE_MIN, 1e-30f,
                         // outside [0, 1): clamped
                         -0.5f, 1.0f, 3.0f, NAN, -INFINITY});
    for (float u : us) {
        const DiscreteSample s = t.sample(u);
        ASSERT_TRUE(s.index >= 0 && s.index < t.size()) << what << " u=" << u;
        ASSERT_NE(w[s.index], 0.0f) << what << ": weight zero drawn at u=" << u;
        ASSERT_TRUE(std::isfinite(s.pmf) && s.pmf > 0) << what << " u=" << u;
        ASSERT_TRUE(s.u_remapped >= 0 && s.u_remapped < 1) << what << " u=" << u;
    }
}

TEST(AliasTable, DegenerateWeights) {
    {
        const std::vector<float> w = {2.5f};
        const AliasTable t(w);
        expect_sane(t, w, "single");
        EXPECT_EQ(t.pmf(0), 1.0f);
        EXPECT_EQ(t.sample(0.3f).u_remapped, 0.3f); // a single bucket keeps u as it is
    }
    for (int only : {0, 417, 999}) {
        std::vector<float> w(1000, 0.0f);
        w[only] = 1e-3f;
        const AliasTable t(w);
        expect_sane(t, w, "one non-zero");
        EXPECT_EQ(t.sample(0.0f).index, only);
        EXPECT_EQ(t.sample(kOneMinusEpsilon).index, only);
        EXPECT_EQ(t.pmf(only), 1.0f);
    }
    {
        // Equal weights: every bucket is full, the index is the bucket.
        const std::vector<float> w(6, 0.7f);
        const AliasTable t(w);
        expect_sane(t, w, "equal");
        for (float u : {0.0f, 0.2f, 0.5f, 0.9f, kOneMinusEpsilon})
            EXPECT_EQ(t.sample(u).index, std::min(int(u * 6), 5)) << u;
    }
    {
        // The largest floats (their sum overflows float) next to tiny ones; the denormal's
        // probability is below float range, so it is dropped.
        const std::vector<float> w = {FLT_MAX, 1e-30f, FLT_MAX, FLT_TRUE_MIN, 0, 1};
        const AliasTable t(w);
        expect_sane(t, {FLT_MAX, 1e-30f, FLT_MAX, 0, 0, 1}, "extreme");
        EXPECT_FLOAT_EQ(t.pmf(0), 0.5f);
        EXPECT_EQ(t.pmf(3), 0.0f);
    }
    {
        // Zeros at both ends of a long table.
        std::vector<float> w(257, 0.0f);
        for (int i = 100; i < 140; ++i) w[i] = float(i % 7);
        expect_sane(AliasTable(w), w, "zero ends");
    }
}

TEST(AliasTable, RejectsBadWeights) {
    EXPECT_THROW(AliasTable(std::vector<float>{}), Error);
    EXPECT_THROW(AliasTable(std::vector<float>{0, 0, 0}), Error);
    EXPECT_THROW(AliasTable(std::vector<float>{1, -0.5f, 2}), Error);
    EXPECT_THROW(AliasTable(std::vector<float>{1, NAN}), Error);
    EXPECT_THROW(AliasTable(std::vector<float>{INFINITY, 1}), Error);
    try {
        AliasTable(std::vector<float>{1, 2, -3});
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("weight 2"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace lumis
