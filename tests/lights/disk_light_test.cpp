// A disk light (DiffuseAreaLight on a Disk) sampled by area and by solid angle through its
// spherical ellipse (Guillén et al. 2017): each mode's sample_li draws by its pdf_li (chi-square)
// from a near, a far and a grazing receiver, an annulus too; every mode gives the irradiance of
// the closed form on the axis, E = π L r² / (r² + h²) (an annulus: the difference of two), and a
// brute-force quadrature off it; close under a large disk solid-angle sampling has the lower
// variance; projected sampling, which a disk has no exact technique for, is solid-angle
// sampling, and the light says so once. A pdf with a 5 % shape error fails the chi-square, a pdf
// 5 % off the irradiance.
//
// Significance: kChi2Tests chi-square tests, α = sidak_alpha(0.01, kChi2Tests); irradiance within
// 4 standard errors (fixed seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "light_chi2.h"
#include "lumis/geometry/disk.h"
#include "lumis/geometry/sphere.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/lights/sampling_fallback.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/quadrature.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 7; // 2 modes × 3 receivers, and the annulus
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
const SampledWavelengths kRgb = SampledWavelengths::rgb();
constexpr AreaSampling kModes[] = {AreaSampling::area, AreaSampling::solid_angle};

// A disk of radius 1 in the plane z = 1, facing down.
const Vec3 kCenter(0, 0, 1), kNormal(0, 0, -1);

std::shared_ptr<const Disk> disk(float inner = 0) {
    return std::make_shared<Disk>(kCenter, kNormal, Vec3(1, 0, 0), 1.0f, inner);
}
DiffuseAreaLight light(AreaSampling mode, float inner = 0) {
    return DiffuseAreaLight(disk(inner), Rgb(2.0f), mode);
}

struct View {
    const char* name;
    Receiver ref;
};
const View kViews[] = {
    {"near", {{0.2f, -0.1f, 0.7f}, {0, 0, 1}}},
    {"far", {{3.0f, 2.0f, -14.0f}, normalize(Vec3(-0.2f, -0.1f, 1.0f))}},
    {"grazing", {{2.2f, 0.3f, 0.7f}, normalize(Vec3(-0.3f, 0.0f, 1.0f))}},
};

stats::SphereChi2Config grid_for(const Receiver& ref, uint64_t seed) {
    std::vector<Vec3> rim;
    for (int i = 0; i < 720; ++i) {
        const float phi = 2 * kPi * float(i) / 720;
        rim.push_back(kCenter + Vec3(std::cos(phi), std::sin(phi), 0));
    }
    return test::cap_grid(ref, kCenter, rim, seed);
}

stats::SphereChi2Result chi2(const DiffuseAreaLight& l, const Receiver& ref,
                             const stats::DirectionPdf& pdf, uint64_t seed) {
    return test::light_chi2(l, ref, pdf, grid_for(ref, seed));
}

TEST(DiskLight, EveryModeDrawsByItsPdfFromNearFarAndGrazingReceivers) {
    uint64_t seed = 300;
    for (AreaSampling mode : kModes)
        for (const View& v : kViews) {
            SCOPED_TRACE(fmt::format("{}, {}", area_sampling_name(mode), v.name));
            const DiffuseAreaLight l = light(mode);
            const auto pdf = [&](Vec3 w) { return l.pdf_li(v.ref, w); };
            EXPECT_NEAR(stats::pdf_integral_sphere(pdf, grid_for(v.ref, 0)), 1.0, 2e-3);
            const auto r = chi2(l, v.ref, pdf, ++seed);
            EXPECT_GT(r.p_value, kAlpha) << r.message;
            EXPECT_LE(r.lost, 3) << r.message;
        }
}

TEST(DiskLight, AnAnnulusDrawsByItsPdfAndLosesTheDirectionsThroughItsHole) {
    const DiffuseAreaLight l = light(AreaSampling::solid_angle, 0.4f);
    const Receiver& ref = kViews[0].ref;
    const auto pdf = [&](Vec3 w) { return l.pdf_li(ref, w); };
    const double kept = stats::pdf_integral_sphere(pdf, grid_for(ref, 0));
    EXPECT_LT(kept, 0.95); // the hole's share of Ω is lost
    const auto r = chi2(l, ref, pdf, 350);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_NEAR(double(r.lost) / r.samples, 1 - kept, 2e-3);
}

TEST(DiskLight, APdfWithAFivePercentShapeErrorFailsTheChiSquare) {
    for (AreaSampling mode : kModes) {
        const DiffuseAreaLight l = light(mode);
        const Receiver& ref = kViews[0].ref;
        const Vec3 axis = normalize(kCenter - ref.p);
        const auto wrong = [&](Vec3 w) {
            return l.pdf_li(ref, w) * (w.x > axis.x ? 1.05f : 0.95f);
        };
        EXPECT_LT(chi2(l, ref, wrong, 360).p_value, kAlpha) << area_sampling_name(mode);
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

// E = ∫ L cos θ_r cos θ_l / d² dA over the annulus, by adaptive quadrature in (ρ, φ).
double irradiance_by_quadrature(const Receiver& ref, float inner) {
    const auto f = [&](double rho, double phi) {
        const Vec3 x = kCenter + Vec3(float(rho * std::cos(phi)), float(rho * std::sin(phi)), 0);
        const Vec3 d = x - ref.p;
        const double d2 = length_squared(d), len = std::sqrt(d2);
        const double cos_r = std::max(0.0, double(dot(ref.n, d)) / len);
        const double cos_l = std::max(0.0, -double(dot(kNormal, d)) / len);
        return 2.0 * cos_r * cos_l / d2 * rho;
    };
    return stats::integrate_adaptive(
               f, inner, 1, 0, 2 * stats::kPiD, [](double v) { return 1e-9 * std::abs(v); }, 100000)
        .value;
}

TEST(DiskLight, EveryModeGivesTheAxisClosedFormAndTheQuadratureOffIt) {
    uint64_t seed = 20;
    for (float inner : {0.0f, 0.4f})
        for (float h : {0.2f, 1.5f}) {
            // On the axis, facing the disk: E = π L (r²/(r² + h²) − ri²/(ri² + h²)).
            const Receiver ref{kCenter - Vec3(0, 0, h), {0, 0, 1}};
            const double e =
                stats::kPiD * 2.0 *
                (1 / (1 + double(h) * h) - double(inner) * inner / (inner * inner + h * h));
            EXPECT_NEAR(irradiance_by_quadrature(ref, inner), e, 1e-6 * e);
            for (AreaSampling mode : kModes) {
                SCOPED_TRACE(fmt::format("{}, h {}, inner {}", area_sampling_name(mode), h, inner));
                const auto est = irradiance(light(mode, inner), ref, 200000, ++seed);
                EXPECT_TRUE(stats::within_z(est, e));
                EXPECT_LT(4 * est.standard_error, 0.05 * e); // power to see 5 %
                EXPECT_FALSE(
                    stats::within_z(irradiance(light(mode, inner), ref, 200000, seed, 1.05f), e));
            }
        }
    for (const View& v : kViews) {
        const double e = irradiance_by_quadrature(v.ref, 0);
        for (AreaSampling mode : kModes) {
            SCOPED_TRACE(fmt::format("{}, {}", area_sampling_name(mode), v.name));
            EXPECT_TRUE(stats::within_z(irradiance(light(mode), v.ref, 200000, ++seed), e));
        }
    }
}

TEST(DiskLight, CloseUnderALargeDiskSolidAngleSamplingHasLessVariance) {
    const Receiver& ref = kViews[0].ref;
    const auto area = irradiance(light(AreaSampling::area), ref, 200000, 1);
    const auto solid = irradiance(light(AreaSampling::solid_angle), ref, 200000, 2);
    EXPECT_LT(solid.variance, 0.5 * area.variance);
}

TEST(DiskLight, ProjectedIsSolidAngleSamplingAndTheLightSaysSoOnce) {
    const Receiver& ref = kViews[0].ref;
    const DiffuseAreaLight solid = light(AreaSampling::solid_angle);
    testing::internal::CaptureStderr();
    const DiffuseAreaLight projected = light(AreaSampling::projected);
    const DiffuseAreaLight again = light(AreaSampling::projected);
    const DiffuseAreaLight sphere(std::make_shared<Sphere>(Vec3(0, 0, 3), 0.5f), Rgb(1),
                                  AreaSampling::projected);
    const std::string err = testing::internal::GetCapturedStderr();
    // Earlier tests of this process may have said it already: never twice.
    for (const char* kind : {"disk", "sphere"}) {
        const std::string line =
            sampling_fallback_message(kind, AreaSampling::projected, AreaSampling::solid_angle);
        EXPECT_EQ(err.find(line), err.rfind(line)) << err;
        // Once said, it is not said again.
        EXPECT_FALSE(
            warn_sampling_fallback(kind, AreaSampling::projected, AreaSampling::solid_angle));
    }
    Pcg32 rng(4, 4);
    for (int i = 0; i < 100; ++i) {
        const Vec2 u(rng.next_float(), rng.next_float());
        const auto a = projected.sample_li(ref, u, kRgb), b = solid.sample_li(ref, u, kRgb);
        ASSERT_TRUE(a && b);
        EXPECT_EQ(a->wi, b->wi);
        EXPECT_EQ(a->pdf, b->pdf);
        EXPECT_EQ(projected.pdf_li(ref, a->wi), solid.pdf_li(ref, a->wi));
    }
}

TEST(SamplingFallback, AWarningIsPrintedTheFirstTimeOnly) {
    testing::internal::CaptureStderr();
    EXPECT_TRUE(warn_sampling_fallback("test-shape", AreaSampling::projected, AreaSampling::area));
    EXPECT_FALSE(warn_sampling_fallback("test-shape", AreaSampling::projected, AreaSampling::area));
    EXPECT_TRUE(
        warn_sampling_fallback("test-shape", AreaSampling::solid_angle, AreaSampling::area));
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(err,
              "warning: test-shape lights have no projected sampling; they sample by area\n"
              "warning: test-shape lights have no solid-angle sampling; they sample by area\n");
}

} // namespace
} // namespace lumis
