// Pixel filters (render/filter.h) by filter importance sampling: the drawn offsets follow
// |f| / ∫|f| (a chi-square test on a grid over [−r, r]², against |f| integrated here, not the
// filter's own pdf), the weights are f / pdf with E[weight] = ∫ f and E[weight · g] = ∫ f g,
// integral() is ∫ f, wrong samplers and wrong weights are rejected, bad names and radii throw.
//
// Gaussian and Mitchell are sampled from a table of 32 cells per pixel of radius; their test
// grids are aligned with it (each test cell is a whole number of table cells), since a table
// cell cut by a test cell's edge would put a piecewise-constant density against a smooth one.
//
// Significance: kChi2Tests chi-square tests in this file must accept, each at
// α = sidak_alpha(0.01, kChi2Tests); fixed seeds (see lumis/sampling/stats/chi2.h). The
// unbiasedness checks use the kit's z = 4 bound (stats/estimate.h). Tests that must reject ask for
// p < 1e-6.
#include <cfloat>
#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/render/filter.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/grid_chi2.h"
#include "lumis/sampling/stats/quadrature.h"
#include "stats/discrete_chi2.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

// box, triangle, anisotropic triangle, gaussian, anisotropic gaussian, mitchell, mitchell r = 3.
constexpr int kChi2Tests = 7;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
constexpr double kReject = 1e-6;
constexpr int kSamples = 1'000'000;

using stats::rng_for;

// ∫ g over [−r, r]² by the kit's adaptive cubature, on a grid of cells (so that the kinks of
// Mitchell's |f| and the tent's peak are met by many regions).
double integrate(const std::function<double(Vec2)>& g, Vec2 r, int cells = 16) {
    double total = 0;
    const double cw = 2.0 * r.x / cells, ch = 2.0 * r.y / cells;
    auto f = [&](double x, double y) { return g(Vec2(float(x), float(y))); };
    auto tol = [](double v) { return 1e-7 * std::abs(v) + 1e-11; };
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i)
            total += stats::integrate_adaptive(f, -r.x + i * cw, -r.x + (i + 1) * cw, -r.y + j * ch,
                                               -r.y + (j + 1) * ch, tol, 400)
                         .value;
    return total;
}

struct PositionTest {
    stats::GridChi2 chi2;
    int64_t outside = 0;
    std::string message;
};

// Bins kSamples offsets drawn by `filter` into nx × ny cells over [−r, r]² and tests them
// against the density ∝ `density` (integrated over each cell, normalised over the grid).
PositionTest chi2_positions(const Filter& filter, const std::function<double(Vec2)>& density,
                            int nx, int ny, uint64_t seed) {
    const Vec2 r = filter.radius();
    const double cw = 2.0 * r.x / nx, ch = 2.0 * r.y / ny;
    std::vector<double> observed(nx * ny, 0.0), expected(nx * ny, 0.0);
    PositionTest t;
    Pcg32 rng = rng_for(seed);
    for (int k = 0; k < kSamples; ++k) {
        const float u0 = rng.next_float(), u1 = rng.next_float();
        const Vec2 p = filter.sample(Vec2(u0, u1)).p;
        if (!(std::abs(p.x) <= r.x && std::abs(p.y) <= r.y)) {
            ++t.outside;
            continue;
        }
        const int i = std::min(int((double(p.x) + r.x) / cw), nx - 1);
        const int j = std::min(int((double(p.y) + r.y) / ch), ny - 1);
        observed[j * nx + i] += 1;
    }
    auto f = [&](double x, double y) { return density(Vec2(float(x), float(y))); };
    auto tol = [](double v) { return 1e-6 * std::abs(v) + 1e-12; };
    double total = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            expected[j * nx + i] =
                stats::integrate_adaptive(f, -r.x + i * cw, -r.x + (i + 1) * cw, -r.y + j * ch,
                                          -r.y + (j + 1) * ch, tol, 200)
                    .value;
            total += expected[j * nx + i];
        }
    for (double& e : expected) e *= kSamples / total;
    t.chi2 = stats::grid_chi2(observed, expected, ny, nx, {double(t.outside)}, {0.0}, 5.0);
    t.message = fmt::format("{}: {} × {} cells, p = {:.3g} (grid {:.3g}, rows {:.3g}, columns "
                            "{:.3g}), {} outside",
                            filter.describe(), nx, ny, t.chi2.p_value, t.chi2.grid.p_value,
                            t.chi2.rows.p_value, t.chi2.columns.p_value, t.outside);
    if (stats::verbose()) fmt::print(stderr, "[stats] {}\n", t.message);
    return t;
}

// ---------------------------------------------------------------------------------------------
// The offsets follow |f|.

struct Case {
    const char* name;
    std::function<std::unique_ptr<Filter>()> make;
    int nx, ny;
    uint64_t seed;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> cases() {
    return {
        {"box", [] { return make_filter("box"); }, 16, 16, 401},
        {"triangle", [] { return make_filter("triangle"); }, 20, 20, 402},
        {"triangle_1x06", [] { return std::make_unique<TriangleFilter>(Vec2(1.0f, 0.6f)); }, 20, 12,
         403},
        // Table 48 × 48.
        {"gaussian", [] { return make_filter("gaussian"); }, 24, 24, 404},
        // Table 80 × 32.
        {"gaussian_25x1_sigma08",
         [] { return std::make_unique<GaussianFilter>(Vec2(2.5f, 1.0f), 0.8f); }, 40, 16, 405},
        // Table 64 × 64.
        {"mitchell", [] { return make_filter("mitchell"); }, 32, 32, 406},
        // Table 96 × 96.
        {"mitchell_r3", [] { return make_filter("mitchell", 3); }, 32, 32, 407},
    };
}

class FilterCase : public ::testing::TestWithParam<Case> {};

TEST_P(FilterCase, OffsetsFollowAbsF) {
    const Case& c = GetParam();
    const std::unique_ptr<Filter> filter = c.make();
    const PositionTest t = chi2_positions(
        *filter, [&](Vec2 p) { return std::abs(filter->eval(p)); }, c.nx, c.ny, c.seed);
    EXPECT_GT(t.chi2.p_value, kAlpha) << t.message;
    EXPECT_EQ(t.outside, 0) << t.message;
}

// weight = f(p) / pdf(p) at the returned p, pdf > 0 there, p inside the radius, for random u
// and the corners and edges of the square.
TEST_P(FilterCase, WeightIsFOverPdf) {
    const std::unique_ptr<Filter> filter = GetParam().make();
    const Vec2 r = filter->radius();
    std::vector<Vec2> us;
    const float edges[] = {0.0f, FLT_TRUE_MIN, 0.5f, 0x1.fffffcp-1f, kOneMinusEpsilon};
    for (float a : edges)
        for (float b : edges) us.emplace_back(a, b);
    Pcg32 rng = rng_for(410);
    for (int k = 0; k < 20000; ++k) {
        const float u0 = rng.next_float(), u1 = rng.next_float();
        us.emplace_back(u0, u1);
    }
    for (Vec2 u : us) {
        const FilterSample s = filter->sample(u);
        ASSERT_TRUE(std::abs(s.p.x) <= r.x && std::abs(s.p.y) <= r.y)
            << filter->describe() << " u = " << u.x << ", " << u.y;
        const float pdf = filter->pdf(s.p);
        ASSERT_TRUE(std::isfinite(s.weight)) << filter->describe();
        if (pdf == 0) {
            // The tent's density vanishes at its edge, which u = 0 reaches exactly; the weight
            // there is the limit of f / pdf, 1.
            ASSERT_EQ(filter->eval(s.p), 0.0f) << filter->describe();
            ASSERT_TRUE(std::abs(s.p.x) == r.x || std::abs(s.p.y) == r.y) << filter->describe();
            ASSERT_EQ(s.weight, 1.0f) << filter->describe();
            continue;
        }
        ASSERT_TRUE(std::isfinite(pdf) && pdf > 0) << filter->describe() << " u = " << u.x;
        ASSERT_NEAR(s.weight, filter->eval(s.p) / pdf, 1e-5f * std::abs(s.weight) + 1e-7f)
            << filter->describe() << " u = " << u.x << ", " << u.y;
    }
}

// E[weight] = ∫ f = integral(), and E[weight · g(p)] = ∫ f g for a smooth g: what the film's
// weighted mean relies on. Box and triangle weights are exactly 1.
TEST_P(FilterCase, WeightedMeansAreUnbiased) {
    const std::unique_ptr<Filter> filter = GetParam().make();
    const auto g = [](Vec2 p) { return std::cos(1.3 * p.x + 0.4) * (1.0 + 0.5 * p.y) + 0.2; };
    const double fg = integrate([&](Vec2 p) { return filter->eval(p) * g(p); }, filter->radius());
    stats::RunningStats w, wg;
    Pcg32 rng = rng_for(420);
    const bool exact = dynamic_cast<BoxFilter*>(filter.get()) != nullptr ||
                       dynamic_cast<TriangleFilter*>(filter.get()) != nullptr;
    for (int k = 0; k < kSamples; ++k) {
        const float u0 = rng.next_float(), u1 = rng.next_float();
        const FilterSample s = filter->sample(Vec2(u0, u1));
        if (exact) {
            ASSERT_EQ(s.weight, 1.0f);
        }
        w.add(s.weight);
        wg.add(s.weight * g(s.p));
    }
    EXPECT_TRUE(stats::within_z(w.mean(), w.standard_error(), filter->integral(), 4.0, 1e-6))
        << filter->describe() << ": mean weight";
    EXPECT_TRUE(stats::within_z(wg.mean(), wg.standard_error(), fg, 4.0, 1e-6))
        << filter->describe() << ": mean of weight · g";
}

// integral() against the numerical ∫ f, and ∫ pdf = 1 (midpoint rule on a grid of 800²; the
// table's steps cost it ~1e-4).
TEST_P(FilterCase, IntegralsMatchQuadrature) {
    const std::unique_ptr<Filter> filter = GetParam().make();
    const Vec2 r = filter->radius();
    const double f = integrate([&](Vec2 p) { return filter->eval(p); }, r);
    EXPECT_NEAR(filter->integral(), f, 1e-5 * std::abs(f)) << filter->describe();
    constexpr int m = 800;
    double pdf = 0;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i)
            pdf += filter->pdf(
                Vec2(float(-r.x + (i + 0.5) * 2 * r.x / m), float(-r.y + (j + 0.5) * 2 * r.y / m)));
    EXPECT_NEAR(pdf * 4 * r.x * r.y / (double(m) * m), 1.0, 2e-3) << filter->describe();
}

INSTANTIATE_TEST_SUITE_P(Filter, FilterCase, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------------------------------------
// The tests can fail.

TEST(Filter, Chi2RejectsWrongSamplers) {
    // A Gaussian's σ 5 % too wide.
    const GaussianFilter gaussian;
    const GaussianFilter wide(Vec2(1.5f, 1.5f), 0.525f);
    EXPECT_LT(chi2_positions(
                  wide, [&](Vec2 p) { return std::abs(gaussian.eval(p)); }, 24, 24, 430)
                  .chi2.p_value,
              kReject);
    // A tent 5 % too narrow.
    const TriangleFilter tent;
    const TriangleFilter narrow(Vec2(0.95f, 0.95f));
    const auto t = chi2_positions(
        narrow, [&](Vec2 p) { return tent.eval(p); }, 20, 20, 431);
    EXPECT_LT(t.chi2.p_value, kReject) << t.message;
    // A Mitchell filter with B = C = 0.3 instead of 1/3 (its lobes 10 % shallower).
    const MitchellFilter mitchell;
    const MitchellFilter other(Vec2(2, 2), 0.3f, 0.3f);
    const auto m = chi2_positions(
        other, [&](Vec2 p) { return std::abs(mitchell.eval(p)); }, 32, 32, 432);
    EXPECT_LT(m.chi2.p_value, kReject) << m.message;
}

// A film that dropped the sign of Mitchell's weights (|f| / pdf) would converge to ∫|f|, not
// ∫ f: the z-test sees it.
TEST(Filter, MeanWeightTestRejectsDroppedSigns) {
    const MitchellFilter mitchell;
    stats::RunningStats w;
    Pcg32 rng = rng_for(440);
    int negative = 0;
    for (int k = 0; k < kSamples; ++k) {
        const float u0 = rng.next_float(), u1 = rng.next_float();
        const float weight = mitchell.sample(Vec2(u0, u1)).weight;
        negative += weight < 0;
        w.add(std::abs(weight));
    }
    EXPECT_GT(negative, kSamples / 100); // the lobes are sampled
    EXPECT_FALSE(stats::within_z(w.mean(), w.standard_error(), mitchell.integral()));
}

// ---------------------------------------------------------------------------------------------
// Names, defaults and bad input.

TEST(Filter, NamesAndDefaults) {
    const float defaults[] = {0.5f, 1.0f, 1.5f, 2.0f};
    for (size_t i = 0; i < kFilterNames.size(); ++i) {
        const std::string_view name = kFilterNames[i];
        EXPECT_EQ(filter_name(filter_type_from_name(name)), name);
        for (float r : {0.0f, -1.0f}) {
            const std::unique_ptr<Filter> f = make_filter(name, r);
            EXPECT_EQ(f->radius().x, defaults[i]) << name;
            EXPECT_EQ(f->radius().y, defaults[i]) << name;
            EXPECT_EQ(f->describe().rfind(std::string(name), 0), 0u) << f->describe();
        }
        const std::unique_ptr<Filter> f = make_filter(name, 2.5f);
        EXPECT_EQ(f->radius().x, 2.5f) << name;
    }
    EXPECT_EQ(make_filter("box")->eval(Vec2(0.2f, -0.4f)), 1.0f);
    EXPECT_EQ(make_filter("box")->eval(Vec2(0.6f, 0)), 0.0f);
    EXPECT_EQ(make_filter("triangle")->eval(Vec2(0, 0)), 1.0f);
    // The Gaussian's integral in closed form: (erf(1.5 / (0.5 √2)) − 3 g(1.5))².
    const double g15 = std::exp(-4.5) / (0.5 * std::sqrt(2 * stats::kPiD));
    EXPECT_NEAR(make_filter("gaussian")->integral(),
                std::pow(std::erf(3 / std::sqrt(2.0)) - 3 * g15, 2), 1e-6);
    // Mitchell: k(0) = (6 − 2B) / 6 = 8/9 for B = 1/3; 0 at and beyond the radius.
    EXPECT_NEAR(make_filter("mitchell")->eval(Vec2(0, 0)), 64.0 / 81.0, 1e-6);
    EXPECT_EQ(make_filter("mitchell")->eval(Vec2(2.0f, 0)), 0.0f);
    EXPECT_LT(make_filter("mitchell")->eval(Vec2(1.5f, 0)), 0.0f); // the negative lobe
    // The largest radius builds its table.
    EXPECT_EQ(make_filter("mitchell", kMaxFilterRadius)->radius().x, kMaxFilterRadius);
}

void expect_error_containing(const std::function<void()>& f, const std::string& text) {
    try {
        f();
        ADD_FAILURE() << "no lumis::Error thrown (expected one mentioning '" << text << "')";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

TEST(Filter, BadNamesAndRadiiThrow) {
    expect_error_containing([] { make_filter("gausian"); },
                            "expected box, triangle, gaussian or mitchell");
    expect_error_containing([] { make_filter("", 1); }, "unknown pixel filter");
    expect_error_containing([] { make_filter("box", 17); }, "17");
    expect_error_containing([] { make_filter("mitchell", 1e30f); }, "1e+30");
    expect_error_containing([] { make_filter("gaussian", NAN); }, "nan");
    expect_error_containing([] { make_filter("triangle", INFINITY); }, "inf");
    expect_error_containing([] { BoxFilter(Vec2(0.5f, 0.0f)); }, "radius 0");
    expect_error_containing([] { TriangleFilter(Vec2(-1.0f, 1.0f)); }, "radius -1");
    expect_error_containing([] { GaussianFilter(Vec2(1, 1), 0.0f); }, "sigma 0");
    expect_error_containing([] { MitchellFilter(Vec2(2, 2), NAN); }, "B = nan");
}

} // namespace
} // namespace lumis
