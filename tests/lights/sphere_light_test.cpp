// SphereLight (lights/sphere_light.h), sampled by area and by solid angle, seen from receivers
// at d/r = 1.5, 3, 20 and 200 in several directions:
//   - chi-square of sample_li's wi against pdf_li over the directions seen from the receiver, on
//     a grid aligned with the direction to the center and covering θ ≤ 1.05 θmax, so that even
//     the 0.29° cap at d/r = 200 spans 38 rings; draws that give no light (the far side, by
//     area) go to the lost cell;
//   - sample_li's pdf, radiance and distance agree with pdf_li, L and the first intersection;
//   - ∫ pdf_li dω = 1 by solid angle, and by area the visible fraction of the sphere's area,
//     (1 − r/d)/2 (the cap cos γ > r/d around the receiver's direction);
//   - receivers inside the sphere get nothing (emission is outward only);
//   - the irradiance estimate matches the closed form E = π L (r/d)² with both techniques, and
//     solid-angle sampling has the lower variance;
//   - le() emits only outward.
//
// Significance: kChi2Tests chi-square tests (the Chi2 cases), each at α = sidak_alpha(0.01,
// kChi2Tests), fixed seeds (tests/stats/chi2.h).
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lumis/geometry/sphere.h"
#include "lumis/lights/sphere_light.h"
#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/math/ray.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/warp.h"
#include "stats/chi2.h"
#include "stats/estimate.h"
#include "stats/sphere_chi2.h"

namespace lumis {
namespace {

const Sphere kSphere{{0.4f, -1.3f, 2.0f}, 0.7f};
const Spectrum kRadiance(2.0f, 1.5f, 0.5f);

struct Case {
    AreaSampling mode;
    double d_over_r;
    Vec3 offset; // unit direction from the center to the receiver
};

std::vector<Case> all_cases() {
    const double distances[] = {1.5, 3, 20, 200};
    const Vec3 offsets[] = {normalize(Vec3(0.3f, -0.8f, 0.5f)), normalize(Vec3(-0.6f, 0.2f, -0.77f)),
                            normalize(Vec3(0.1f, 0.95f, -0.3f)), normalize(Vec3(0.7f, 0.7f, 0.14f))};
    std::vector<Case> cases;
    for (AreaSampling m : {AreaSampling::area, AreaSampling::solid_angle})
        for (int i = 0; i < 4; ++i) cases.push_back({m, distances[i], offsets[(i + int(m)) % 4]});
    return cases;
}

const int kChi2Tests = int(all_cases().size()); // 8
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

class SphereLightCase : public ::testing::TestWithParam<int> {
  protected:
    const Case& c() const {
        static const std::vector<Case> cases = all_cases();
        return cases[GetParam()];
    }
    SphereLight light() const { return SphereLight(kSphere, kRadiance, c().mode); }
    Receiver receiver() const {
        const Vec3 p = kSphere.center + c().offset * float(c().d_over_r * kSphere.radius);
        return {p, -c().offset};
    }
    double sin_theta_max() const { return 1.0 / c().d_over_r; }
    // The grid: around the direction to the center, θ ≤ 1.05 θmax.
    stats::SphereGrid grid() const {
        stats::SphereGrid g;
        g.frame = Frame(normalize(kSphere.center - receiver().p));
        g.theta_max = 1.05 * std::asin(sin_theta_max());
        return g;
    }
    // ∫ pdf_li dω: 1 by solid angle; by area, the visible fraction of the area, (1 − r/d)/2.
    double expected_integral() const {
        return c().mode == AreaSampling::solid_angle ? 1.0 : 0.5 * (1.0 - sin_theta_max());
    }
};

std::string case_name(const ::testing::TestParamInfo<int>& info) {
    const Case c = all_cases()[info.param];
    return fmt::format("{}_d{}r", c.mode == AreaSampling::area ? "area" : "solid_angle",
                       int(c.d_over_r * 10) % 10 ? fmt::format("{}_5", int(c.d_over_r)) : fmt::format("{}", int(c.d_over_r)));
}

TEST_P(SphereLightCase, Chi2SampleMatchesPdf) {
    const SphereLight l = light();
    const Receiver ref = receiver();
    stats::SphereChi2Config cfg;
    static_cast<stats::SphereGrid&>(cfg) = grid();
    cfg.seed = 300 + GetParam();
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float) -> std::optional<Vec3> {
            const auto s = l.sample_li(ref, u);
            return s ? std::optional<Vec3>(s->wi) : std::nullopt;
        },
        [&](Vec3 wi) { return l.pdf_li(ref, wi); }, cfg);
    EXPECT_GT(r.p_value, kAlpha) << l.describe() << "\n" << r.message;
    EXPECT_EQ(r.outside, 0) << r.message;
    EXPECT_EQ(r.non_unit, 0) << r.message;
}

TEST_P(SphereLightCase, PdfIntegratesToTheVisibleFraction) {
    const SphereLight l = light();
    const Receiver ref = receiver();
    const double integral = stats::pdf_integral_sphere([&](Vec3 wi) { return l.pdf_li(ref, wi); }, grid());
    EXPECT_NEAR(integral, expected_integral(), 1e-3 * expected_integral()) << l.describe();
    // And the draws that give light are that fraction of all draws.
    Pcg32 rng(mix_bits(500 + GetParam()), 1);
    const int n = 200000;
    int kept = 0;
    for (int k = 0; k < n; ++k) kept += bool(l.sample_li(ref, {rng.next_float(), rng.next_float()}));
    const double f = double(kept) / n, se = std::sqrt(std::max(f * (1 - f), 1.0 / n) / n);
    EXPECT_TRUE(stats::within_z(f, se, expected_integral())) << "fraction of draws that give light";
}

// sample_li's pdf is pdf_li at the sampled direction, its radiance is L, its distance is that
// of the first intersection along wi, and that intersection faces the receiver.
TEST_P(SphereLightCase, SampleAgreesWithPdfLiAndGeometry) {
    const SphereLight l = light();
    const Receiver ref = receiver();
    Pcg32 rng(mix_bits(700 + GetParam()), 2);
    int checked = 0;
    for (int k = 0; k < 20000; ++k) {
        const auto s = l.sample_li(ref, {rng.next_float(), rng.next_float()});
        if (!s) continue;
        ++checked;
        ASSERT_FALSE(s->delta);
        ASSERT_EQ(s->li, kRadiance);
        ASSERT_NEAR(length(s->wi), 1.0f, 1e-6f);
        const float p = l.pdf_li(ref, s->wi);
        ASSERT_NEAR(s->pdf, p, 1e-5f * p) << "sample " << k;
        const auto t = kSphere.intersect(Ray{ref.p, s->wi, 0.0f, std::numeric_limits<float>::infinity()});
        ASSERT_TRUE(t) << "sample " << k;
        ASSERT_NEAR(s->distance, *t, 1e-5f * *t) << "sample " << k;
        const Vec3 y = ref.p + s->wi * *t;
        ASSERT_LT(dot(kSphere.normal_at(y), s->wi), 0.0f) << "the sampled point faces away";
    }
    EXPECT_GT(checked, 5000);
}

INSTANTIATE_TEST_SUITE_P(SphereLight, SphereLightCase, ::testing::Range(0, kChi2Tests), case_name);

// ---------------------------------------------------------------------------------------------

TEST(SphereLight, ReceiverInsideGetsNothing) {
    for (AreaSampling m : {AreaSampling::area, AreaSampling::solid_angle}) {
        const SphereLight l(kSphere, kRadiance, m);
        for (Vec3 p : {kSphere.center, kSphere.center + Vec3(0.3f, -0.2f, 0.1f),
                       kSphere.center + Vec3(0, 0, 0.69f)}) {
            const Receiver ref{p, {0, 0, 1}};
            Pcg32 rng(11, 12);
            for (int k = 0; k < 2000; ++k) {
                const Vec2 u(rng.next_float(), rng.next_float());
                EXPECT_FALSE(l.sample_li(ref, u)) << area_sampling_name(m);
                EXPECT_EQ(l.pdf_li(ref, sample_uniform_sphere(u)), 0.0f) << area_sampling_name(m);
            }
        }
    }
}

// The irradiance at a point facing the light, center straight above at distance d:
// E = L ∫cone cos θ dω = π L sin²θmax = π L (r/d)².
class SphereLightIrradiance : public ::testing::TestWithParam<double> {};

TEST_P(SphereLightIrradiance, BothTechniquesMatchTheClosedForm) {
    const double d_over_r = GetParam();
    const float r = 0.5f;
    const Sphere sphere{{0, 0, float(d_over_r * r)}, r};
    const Receiver ref{{0, 0, 0}, {0, 0, 1}};
    const double exact = stats::kPiD * kRadiance.r / (d_over_r * d_over_r);
    double variance[2];
    for (AreaSampling m : {AreaSampling::area, AreaSampling::solid_angle}) {
        const SphereLight l(sphere, kRadiance, m);
        Pcg32 rng(mix_bits(900 + uint64_t(d_over_r)), uint64_t(m));
        stats::RunningStats e;
        for (int k = 0; k < 100000; ++k) {
            const auto s = l.sample_li(ref, {rng.next_float(), rng.next_float()});
            e.add(s ? double(s->li.r) * std::max(0.0f, dot(ref.n, s->wi)) / s->pdf : 0.0);
        }
        // A float floor of 2e-5·E: the solid-angle estimate at d/r = 200 has almost no variance.
        EXPECT_TRUE(stats::within_z(e.mean(), e.standard_error(), exact, 4.0, 2e-5 * exact))
            << area_sampling_name(m) << ", d/r = " << d_over_r;
        // Power: a 5 % error in the pdf would be more than 4 standard errors away.
        EXPECT_LT(4 * e.standard_error(), 0.05 * exact) << area_sampling_name(m);
        variance[int(m)] = e.variance();
    }
    EXPECT_LT(variance[int(AreaSampling::solid_angle)], variance[int(AreaSampling::area)]);
}

INSTANTIATE_TEST_SUITE_P(SphereLight, SphereLightIrradiance, ::testing::Values(1.5, 3.0, 20.0, 200.0));

TEST(SphereLight, EmitsOutwardOnly) {
    const SphereLight l(kSphere, kRadiance, AreaSampling::area);
    const Vec3 n = normalize(Vec3(0.2f, -0.5f, 0.84f));
    const Vec3 y = kSphere.center + n * kSphere.radius;
    EXPECT_EQ(l.le(y, n, n), kRadiance);
    EXPECT_EQ(l.le(y, n, normalize(n + Vec3(0.5f, 0, 0))), kRadiance);
    EXPECT_TRUE(l.le(y, n, -n).is_black());
    EXPECT_TRUE(l.le(y, n, normalize(-n + Vec3(0.5f, 0, 0))).is_black());
    const Frame f(n);
    EXPECT_TRUE(l.le(y, n, f.s).is_black()); // grazing: cos = 0
}

TEST(SphereLight, PowerAndParameters) {
    const SphereLight l(kSphere, kRadiance, AreaSampling::solid_angle);
    // Each point emits π L per unit area: Φ = π · 4π r² · L.
    EXPECT_NEAR(l.power(), kPi * 4 * kPi * 0.49f * kRadiance.average(), 1e-4f);
    EXPECT_THROW(SphereLight(Sphere{{0, 0, 0}, 0.0f}, kRadiance, AreaSampling::area), Error);
    EXPECT_THROW(SphereLight(Sphere{{0, 0, 0}, -1.0f}, kRadiance, AreaSampling::area), Error);
    EXPECT_FALSE(l.describe().empty());
    EXPECT_EQ(area_sampling_from_name("area"), AreaSampling::area);
    EXPECT_EQ(area_sampling_from_name("solid-angle"), AreaSampling::solid_angle);
    EXPECT_EQ(area_sampling_from_name("solid_angle"), AreaSampling::solid_angle);
    try {
        area_sampling_from_name("solidangle");
        ADD_FAILURE() << "no exception";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("area"), std::string::npos) << what;
        EXPECT_NE(what.find("solid-angle"), std::string::npos) << what;
    }
}

} // namespace
} // namespace lumis
