// The Henyey–Greenstein phase function (bsdfs/henyey_greenstein.h):
//   (a) sample_henyey_greenstein draws w_new with density henyey_greenstein(w·w_new, g) —
//       chi-square over the whole sphere, the grid's pole along w (which is not an axis), for
//       g ∈ {0, 0.6, −0.8};
//   (b) the density integrates to 1 and its mean cosine is g (quadrature, exact up to 1e-4) —
//       catches a wrong normalization or the sign convention of g (forward scattering keeps
//       w_new near the propagation direction w).
// Significance: kChi2Tests = 3 chi-square tests at sidak_alpha(0.01, 3); fixed seeds.
#include <cmath>

#include <gtest/gtest.h>

#include "lumis/bsdfs/henyey_greenstein.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 3;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
const Vec3 kW = normalize(Vec3(0.3f, -0.5f, 0.8f));

class HenyeyGreenstein : public ::testing::TestWithParam<float> {};

// (a)
TEST_P(HenyeyGreenstein, Chi2SampleMatchesDensity) {
    const float g = GetParam();
    stats::SphereChi2Config cfg;
    cfg.frame = Frame(kW);
    cfg.samples = 400'000;
    cfg.seed = 300 + int(10 * g);
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float) -> std::optional<Vec3> { return sample_henyey_greenstein(kW, g, u); },
        [&](Vec3 w) { return henyey_greenstein(dot(kW, w), g); }, cfg);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_EQ(r.non_unit, 0) << r.message;
}

// (b)
TEST_P(HenyeyGreenstein, IntegratesToOneWithMeanCosineG) {
    const float g = GetParam();
    stats::SphereGrid grid;
    grid.frame = Frame(kW);
    const double norm =
        stats::pdf_integral_sphere([&](Vec3 w) { return henyey_greenstein(dot(kW, w), g); }, grid);
    const double mean_cos =
        stats::integrate_sphere(
            [&](Vec3 w) { return henyey_greenstein(dot(kW, w), g) * dot(kW, w); }, grid)
            .value;
    EXPECT_NEAR(norm, 1.0, 1e-4);
    EXPECT_NEAR(mean_cos, g, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Phase, HenyeyGreenstein, ::testing::Values(0.0f, 0.6f, -0.8f),
                         [](const auto& info) { return std::to_string(info.index); });

} // namespace
} // namespace lumis
