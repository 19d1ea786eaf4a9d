// A rectangle light (DiffuseAreaLight on a Rectangle) sampled by area, by solid angle (Ureña,
// Fajardo & King 2013) and by projected solid angle (Hart et al. 2020): each mode's sample_li
// draws by its pdf_li (chi-square) seen from a near, a far and a grazing receiver; every mode
// gives the polygon irradiance of Lambert's formula; close under a large rectangle solid-angle
// and projected sampling have a lower variance than area sampling; outside the warp's accepted
// solid angles both spherical modes fall back to area sampling, in the pdf too. Each check is
// shown able to fail: a pdf with a 5 % shape error fails the chi-square, a pdf 5 % off the
// irradiance.
//
// Significance: kChi2Tests chi-square tests, α = sidak_alpha(0.01, kChi2Tests); irradiance within
// 4 standard errors (fixed seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "light_chi2.h"
#include "lumis/geometry/rectangle.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "stats/estimate.h"
#include "stats/lambert_polygon.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 9; // 3 modes × 3 receivers
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
const SampledWavelengths kRgb = SampledWavelengths::rgb();
constexpr AreaSampling kModes[] = {AreaSampling::area, AreaSampling::solid_angle,
                                   AreaSampling::projected};

// A 2 × 1.6 rectangle in the plane z = 1, facing down (ex × ey = −z).
const Vec3 kCorner(-1.0f, -0.8f, 1.0f), kEx(0, 1.6f, 0), kEy(2.0f, 0, 0);

DiffuseAreaLight light(AreaSampling mode) {
    return DiffuseAreaLight(std::make_shared<Rectangle>(kCorner, kEx, kEy), Rgb(2.0f), mode);
}

std::vector<Vec3> corners_from(Vec3 p) {
    return {kCorner - p, kCorner + kEx - p, kCorner + kEx + kEy - p, kCorner + kEy - p};
}

struct View {
    const char* name;
    Receiver ref;
};
const View kViews[] = {
    {"near", {{0.2f, -0.1f, 0.8f}, {0, 0, 1}}},                            // 0.2 under it
    {"far", {{3.0f, 2.0f, -14.0f}, normalize(Vec3(-0.2f, -0.1f, 1.0f))}},  // Ω ≈ 0.015 sr
    {"grazing", {{2.4f, 0.3f, 0.7f}, normalize(Vec3(-0.3f, 0.0f, 1.0f))}}, // beside, below
};

stats::SphereChi2Config grid_for(const Receiver& ref, uint64_t seed) {
    return test::cap_grid(ref, kCorner + (kEx + kEy) * 0.5f, corners_from(Vec3(0, 0, 0)), seed);
}

stats::SphereChi2Result chi2(const DiffuseAreaLight& l, const Receiver& ref,
                             const stats::DirectionPdf& pdf, uint64_t seed) {
    return test::light_chi2(l, ref, pdf, grid_for(ref, seed));
}

TEST(RectangleLight, EveryModeDrawsByItsPdfFromNearFarAndGrazingReceivers) {
    uint64_t seed = 800;
    for (AreaSampling mode : kModes)
        for (const View& v : kViews) {
            SCOPED_TRACE(fmt::format("{}, {}", area_sampling_name(mode), v.name));
            const DiffuseAreaLight l = light(mode);
            const auto pdf = [&](Vec3 w) { return l.pdf_li(v.ref, w); };
            EXPECT_NEAR(stats::pdf_integral_sphere(pdf, grid_for(v.ref, 0)), 1.0, 2e-3);
            const auto r = chi2(l, v.ref, pdf, ++seed);
            EXPECT_GT(r.p_value, kAlpha) << r.message;
            EXPECT_LE(r.lost, 3) << r.message; // directions refused on the very outline
        }
}

TEST(RectangleLight, APdfWithAFivePercentShapeErrorFailsTheChiSquare) {
    // 5 % more density on one half of the rectangle, 5 % less on the other.
    for (AreaSampling mode : kModes) {
        SCOPED_TRACE(std::string(area_sampling_name(mode)));
        const DiffuseAreaLight l = light(mode);
        const Receiver& ref = kViews[0].ref;
        const Vec3 centre = kCorner + (kEx + kEy) * 0.5f - ref.p;
        const auto wrong = [&](Vec3 w) {
            return l.pdf_li(ref, w) * (dot(w, kEy) > dot(normalize(centre), kEy) ? 1.05f : 0.95f);
        };
        EXPECT_LT(chi2(l, ref, wrong, 850).p_value, kAlpha);
    }
}

stats::MeanEstimate irradiance(const DiffuseAreaLight& l, const Receiver& ref, int n, uint64_t seed,
                               float pdf_scale = 1) {
    Pcg32 rng(seed, 5);
    return stats::mean_and_stderr(n, [&](int64_t) {
        const auto ls = l.sample_li(ref, {rng.next_float(), rng.next_float()}, kRgb);
        if (!ls) return 0.0;
        return double(to_rgb(ls->li, kRgb).g) * std::max(0.0f, dot(ref.n, ls->wi)) /
               (ls->pdf * pdf_scale);
    });
}

TEST(RectangleLight, EveryModeGivesLambertsIrradiance) {
    uint64_t seed = 10;
    for (const View& v : kViews) {
        // Lambert's formula does not clip at the horizon: every corner must be above it.
        for (Vec3 c : corners_from(v.ref.p)) ASSERT_GT(dot(c, v.ref.n), 0) << v.name;
        const double e = 2.0 * stats::polygon_projected_solid_angle(corners_from(v.ref.p), v.ref.n);
        for (AreaSampling mode : kModes) {
            SCOPED_TRACE(fmt::format("{}, {}", area_sampling_name(mode), v.name));
            const auto est = irradiance(light(mode), v.ref, 200000, ++seed);
            EXPECT_TRUE(stats::within_z(est, e));
            // Power: a pdf 5 % off would be many standard errors away, and is.
            EXPECT_LT(4 * est.standard_error, 0.05 * e);
            EXPECT_FALSE(stats::within_z(irradiance(light(mode), v.ref, 200000, seed, 1.05f), e));
        }
    }
}

TEST(RectangleLight, CloseUnderALargeRectangleTheSphericalModesHaveLessVariance) {
    const Receiver& ref = kViews[0].ref;
    const auto area = irradiance(light(AreaSampling::area), ref, 200000, 1);
    const auto solid = irradiance(light(AreaSampling::solid_angle), ref, 200000, 2);
    const auto projected = irradiance(light(AreaSampling::projected), ref, 200000, 3);
    EXPECT_LT(solid.variance, 0.5 * area.variance);
    EXPECT_LT(projected.variance, 0.5 * area.variance);
    // Beside the rectangle, where the cosine falls across it, the bilinear fit of the corner
    // cosines takes out what solid-angle sampling leaves.
    const Receiver side{{2.6f, 0, 0}, {0, 0, 1}};
    const auto solid_side = irradiance(light(AreaSampling::solid_angle), side, 200000, 4);
    const auto projected_side = irradiance(light(AreaSampling::projected), side, 200000, 5);
    EXPECT_LT(projected_side.variance, 0.5 * solid_side.variance);
}

TEST(RectangleLight, TinySolidAnglesFallBackToAreaSamplingInThePdfToo) {
    // 1 mm² seen from 10 m: 1e-8 sr, far below the warp's accepted range.
    const auto shape =
        std::make_shared<Rectangle>(Vec3(0, 0, 10), Vec3(0, 0.001f, 0), Vec3(0.001f, 0, 0));
    const DiffuseAreaLight by_area(shape, Rgb(1), AreaSampling::area);
    const Receiver ref{{0.0003f, 0.0003f, 0}, {0, 0, 1}};
    for (AreaSampling mode : {AreaSampling::solid_angle, AreaSampling::projected}) {
        const DiffuseAreaLight l(shape, Rgb(1), mode);
        const auto ls = l.sample_li(ref, {0.3f, 0.6f}, kRgb);
        const auto la = by_area.sample_li(ref, {0.3f, 0.6f}, kRgb);
        ASSERT_TRUE(ls && la);
        EXPECT_EQ(ls->wi, la->wi);
        EXPECT_EQ(ls->pdf, la->pdf);
        EXPECT_EQ(l.pdf_li(ref, ls->wi), by_area.pdf_li(ref, ls->wi));
    }
}

TEST(RectangleLight, ThePointOfASampleLiesOnTheRectangleWithinItsErrorBound) {
    const Receiver& ref = kViews[2].ref;
    for (AreaSampling mode : kModes) {
        const DiffuseAreaLight l = light(mode);
        Pcg32 rng(3, 3);
        for (int i = 0; i < 1000; ++i) {
            const auto ls = l.sample_li(ref, {rng.next_float(), rng.next_float()}, kRgb);
            ASSERT_TRUE(ls);
            EXPECT_LE(std::abs(ls->p.z - 1.0f), ls->p_error.z);
            EXPECT_EQ(ls->n, Vec3(0, 0, -1));
            EXPECT_LT(length(normalize(ls->p - ref.p) - ls->wi), 1e-5f);
        }
    }
}

} // namespace
} // namespace lumis
