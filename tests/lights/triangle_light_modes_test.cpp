// A triangle light sampled by area, by solid angle (Arvo) and by projected solid angle (Hart et
// al.): each mode's sample_li draws by its pdf_li (chi-square), every mode gives the polygon
// irradiance of Lambert's formula, and the variances fall as theory says for a receiver close
// under a large light: area > solid angle > projected. Outside Arvo's accepted solid angles the
// two spherical modes fall back to area sampling, in the pdf too.
//
// Significance: kChi2Tests chi-square tests, α = sidak_alpha(0.01, kChi2Tests); irradiance within
// 4 standard errors (fixed seeds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "light_chi2.h"
#include "lumis/geometry/triangle.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "sampling/spherical_polygons.h"
#include "stats/estimate.h"
#include "stats/lambert_polygon.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 2 + 7 + 3; // one receiver; the views below; grazing, in the area measure
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
const SampledWavelengths kRgb = SampledWavelengths::rgb();

// A big triangle just above the receiver at the origin, facing down toward it.
const Vec3 kA(-1.5f, -1.0f, 0.4f), kB(1.8f, -0.8f, 0.5f), kC(0.1f, 2.0f, 0.3f);

DiffuseAreaLight big_light(AreaSampling mode) {
    auto m = std::make_shared<TriangleMesh>();
    m->positions = {kA, kC, kB}; // wound so that the normal points down (−z)
    m->indices = {0, 1, 2};
    return DiffuseAreaLight(std::make_shared<Triangle>(m, 0), Rgb(2.0f), mode);
}

stats::MeanEstimate irradiance(const DiffuseAreaLight& light, const Receiver& ref, int n,
                               uint64_t seed) {
    Pcg32 rng(seed, 5);
    return stats::mean_and_stderr(n, [&](int64_t) {
        const auto ls = light.sample_li(ref, {rng.next_float(), rng.next_float()}, kRgb);
        if (!ls) return 0.0;
        return double(to_rgb(ls->li, kRgb).g) * std::max(0.0f, dot(ref.n, ls->wi)) / ls->pdf;
    });
}

TEST(TriangleLightModes, SolidAngleAndProjectedDrawByTheirPdf) {
    const Receiver ref{{0, 0, 0}, normalize(Vec3(0.4f, 0.1f, 1))};
    uint64_t seed = 90;
    for (AreaSampling mode : {AreaSampling::solid_angle, AreaSampling::projected}) {
        SCOPED_TRACE(std::string(area_sampling_name(mode)));
        const DiffuseAreaLight light = big_light(mode);
        const auto pdf = [&](Vec3 w) { return light.pdf_li(ref, w); };
        EXPECT_NEAR(stats::pdf_integral_sphere(pdf), 1.0, 2e-3);
        stats::SphereChi2Config cfg;
        cfg.seed = ++seed;
        cfg.theta_max = 1.45; // the light lies within 83° of +z
        const auto r = stats::chi2_sphere_test(
            [&](Vec2 u, float) -> std::optional<Vec3> {
                const auto ls = light.sample_li(ref, u, kRgb);
                if (!ls) return std::nullopt;
                EXPECT_NEAR(ls->pdf, light.pdf_li(ref, ls->wi), 1e-4f * ls->pdf);
                return ls->wi;
            },
            pdf, cfg);
        EXPECT_GT(r.p_value, kAlpha) << r.message;
    }
}

// The spherical modes from near, far and from inside the triangle's bounding box (the tilted
// triangle's box has volume: the receiver is 0.02 in front of it, under its middle); area
// sampling from far. Area sampling from near views, whose density d²/cos rises steeply toward
// the far edge, and every mode from a grazing view, where the outline crosses most cells of the
// grid at a shallow angle, are beyond the sphere grid's cell integration (triangle_light_test.cpp
// says more): the next test takes them in the triangle's own area measure. Receivers are on the
// emitting side:
// from behind, a one-sided light's samples are all refused, while pdf_li stays the density of
// the technique (where le is 0, which MIS never weighs).
TEST(TriangleLightModes, TheModesDrawByTheirPdfFromNearFarGrazingAndInsideTheBounds) {
    struct View {
        const char* name;
        Receiver ref;
        bool area_too;
    } views[] = {
        {"near", {{0.1f, 0.2f, 0.0f}, normalize(Vec3(0.2f, 0.1f, 1))}, false},
        {"far", {{3.0f, 2.0f, -14.0f}, normalize(Vec3(-0.2f, -0.1f, 1.0f))}, true},
        {"inside its bounds", {{0.0f, 0.5f, 0.35f}, {0, 0, 1}}, false},
    };
    uint64_t seed = 700;
    for (const View& v : views)
        for (AreaSampling mode :
             {AreaSampling::area, AreaSampling::solid_angle, AreaSampling::projected}) {
            if (mode == AreaSampling::area && !v.area_too) continue;
            SCOPED_TRACE(std::string(area_sampling_name(mode)) + ", " + v.name);
            const DiffuseAreaLight light = big_light(mode);
            const auto pdf = [&](Vec3 w) { return light.pdf_li(v.ref, w); };
            const auto cfg =
                test::cap_grid(v.ref, (kA + kB + kC) * (1.0f / 3), {kA, kB, kC}, ++seed);
            EXPECT_NEAR(stats::pdf_integral_sphere(pdf, cfg), 1.0, 2e-3);
            const auto r = test::light_chi2(light, v.ref, pdf, cfg);
            EXPECT_GT(r.p_value, kAlpha) << r.message;
        }
}

// Every mode from a grazing view (the triangle 16° above the receiver's horizon), the light's
// whole sample_li (warp, point on the triangle, direction back from it) binned in the
// triangle's area parametrization, where the outline is the square's diagonal.
TEST(TriangleLightModes, EveryModeDrawsByItsPdfFromAGrazingView) {
    const Receiver ref{{3.2f, 0.3f, -0.5f}, normalize(Vec3(-0.3f, 0.0f, 1.0f))};
    uint64_t seed = 720;
    for (AreaSampling mode :
         {AreaSampling::area, AreaSampling::solid_angle, AreaSampling::projected}) {
        SCOPED_TRACE(std::string(area_sampling_name(mode)));
        const DiffuseAreaLight light = big_light(mode);
        const auto r = test::triangle_area_chi2(
            [&](Vec2 u) -> std::optional<Vec3> {
                const auto ls = light.sample_li(ref, u, kRgb);
                return ls ? std::optional<Vec3>(ls->wi) : std::nullopt;
            },
            [&](Vec3 w) { return light.pdf_li(ref, w); }, kA - ref.p, kC - ref.p, kB - ref.p,
            ++seed);
        EXPECT_GT(r.p_value, kAlpha) << r.message;
        EXPECT_NEAR(r.density_integral, 1.0, 1e-3);
    }
}

TEST(TriangleLightModes, EveryModeGivesLambertsIrradianceAndTheVariancesFallInOrder) {
    // Tilted, with the whole light above its horizon (Lambert's formula does not clip).
    const Receiver ref{{0, 0, 0}, normalize(Vec3(0.1f, 0.05f, 1))};
    for (Vec3 v : {kA, kB, kC}) ASSERT_GT(dot(v, ref.n), 0);
    const double e = 2.0 * stats::polygon_projected_solid_angle({kA, kB, kC}, ref.n);
    const auto area = irradiance(big_light(AreaSampling::area), ref, 200000, 1);
    const auto solid = irradiance(big_light(AreaSampling::solid_angle), ref, 200000, 2);
    const auto projected = irradiance(big_light(AreaSampling::projected), ref, 200000, 3);
    EXPECT_TRUE(stats::within_z(area, e)) << "area";
    EXPECT_TRUE(stats::within_z(solid, e)) << "solid angle";
    EXPECT_TRUE(stats::within_z(projected, e)) << "projected";
    // Close under a big light the r⁻² cos term makes area sampling noisy.
    EXPECT_LT(solid.variance, 0.5 * area.variance);
    // The cosine that solid-angle sampling leaves is what projected sampling takes out, where
    // the bilinear fit of the corner cosines can follow it: a light off to the side, whose
    // cosine falls across it (not one around the normal, where the cosine peaks inside).
    const Receiver side{{2.5f, 0, 0}, {0, 0, 1}};
    for (Vec3 v : {kA, kB, kC}) ASSERT_GT(dot(v - side.p, side.n), 0);
    std::vector<Vec3> rel = {kA - side.p, kB - side.p, kC - side.p};
    const double e_side = 2.0 * stats::polygon_projected_solid_angle(rel, side.n);
    const auto solid_side = irradiance(big_light(AreaSampling::solid_angle), side, 200000, 4);
    const auto projected_side = irradiance(big_light(AreaSampling::projected), side, 200000, 5);
    EXPECT_TRUE(stats::within_z(solid_side, e_side)) << "solid angle, side";
    EXPECT_TRUE(stats::within_z(projected_side, e_side)) << "projected, side";
    EXPECT_LT(projected_side.variance, 0.5 * solid_side.variance)
        << solid_side.mean << " " << projected_side.mean << " " << e_side;
}

TEST(TriangleLightModes, TinySolidAnglesFallBackToAreaSamplingInThePdfToo) {
    // 1 mm² seen from 10 m: 1e-8 sr, far below Arvo's accepted range.
    auto m = std::make_shared<TriangleMesh>();
    m->positions = {{0, 0, 10}, {0, 0.001f, 10}, {0.001f, 0, 10}};
    m->indices = {0, 1, 2};
    const auto shape = std::make_shared<Triangle>(m, 0);
    const DiffuseAreaLight by_area(shape, Rgb(1), AreaSampling::area);
    const Receiver ref{{0.0003f, 0.0003f, 0}, {0, 0, 1}};
    for (AreaSampling mode : {AreaSampling::solid_angle, AreaSampling::projected}) {
        const DiffuseAreaLight light(shape, Rgb(1), mode);
        const auto ls = light.sample_li(ref, {0.3f, 0.6f}, kRgb);
        const auto la = by_area.sample_li(ref, {0.3f, 0.6f}, kRgb);
        ASSERT_TRUE(ls && la);
        EXPECT_EQ(ls->wi, la->wi);
        EXPECT_EQ(ls->pdf, la->pdf);
        EXPECT_EQ(light.pdf_li(ref, ls->wi), by_area.pdf_li(ref, ls->wi));
    }
}

} // namespace
} // namespace lumis
