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
// kChi2Tests), fixed seeds (lumis/sampling/stats/chi2.h).
//
// The far receivers (d/r = 20, 200) guard the narrow-cone precision of solid-angle sampling:
// there 1 − cos θmax = (r/d)²/2 is only 1.25e-3 and 1.25e-5, a few hundred float steps below 1,
// so a cone handled through cos θ (1 − sqrt(1 − sin²θmax), sin θ = sqrt(1 − cos²θ), a rim test
// cos ≥ cos θmax) fails these tests: the normalization drifts by 0.4 % and the directions take
// only ~210 distinct polar angles. The light works with sin²θ and 1 − cos θ instead.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lumis/geometry/sphere.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/math/ray.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

const Sphere kSphere{{0.4f, -1.3f, 2.0f}, 0.7f};
const Spectrum kRadiance(2.0f, 1.5f, 0.5f);

// A sphere light: a DiffuseAreaLight on a Sphere, called as these tests call it.
struct SphereLight {
    SphereLight(const Sphere& s, Spectrum L, AreaSampling m)
        : light(std::make_shared<Sphere>(s.center, s.radius), Rgb(L.r, L.g, L.b), m) {}
    std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u) const {
        return light.sample_li(ref, u, SampledWavelengths::rgb());
    }
    float pdf_li(const Receiver& ref, Vec3 wi) const { return light.pdf_li(ref, wi); }
    Spectrum le(Vec3 p, Vec3 n, Vec3 w) const {
        return light.le(p, n, {}, w, SampledWavelengths::rgb());
    }
    float power() const { return light.power(); }
    std::string describe() const { return light.describe(); }
    DiffuseAreaLight light;
};

struct Case {
    AreaSampling mode;
    double d_over_r;
    Vec3 offset; // unit direction from the center to the receiver
};

std::vector<Case> all_cases() {
    const double distances[] = {1.5, 3, 20, 200};
    const Vec3 offsets[] = {
        normalize(Vec3(0.3f, -0.8f, 0.5f)), normalize(Vec3(-0.6f, 0.2f, -0.77f)),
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
                       int(c.d_over_r * 10) % 10 ? fmt::format("{}_5", int(c.d_over_r))
                                                 : fmt::format("{}", int(c.d_over_r)));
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
    const double integral =
        stats::pdf_integral_sphere([&](Vec3 wi) { return l.pdf_li(ref, wi); }, grid());
    EXPECT_NEAR(integral, expected_integral(), 1e-3 * expected_integral()) << l.describe();
    // And the draws that give light are that fraction of all draws.
    Pcg32 rng(mix_bits(500 + GetParam()), 1);
    const int n = 100000;
    int kept = 0;
    for (int k = 0; k < n; ++k)
        kept += bool(l.sample_li(ref, {rng.next_float(), rng.next_float()}));
    const double f = double(kept) / n, se = std::sqrt(std::max(f * (1 - f), 1.0 / n) / n);
    EXPECT_TRUE(stats::within_z(f, se, expected_integral())) << "fraction of draws that give light";
}

// sample_li's pdf is pdf_li at the sampled direction, its radiance is L, its distance is that
// of the first intersection along wi, and that intersection faces the receiver.
//
// "Equal" up to the conditioning of the geometry, not a flat 1e-5: a float wi is only good to
// ε = 2⁻²⁴ rad, which moves the point it hits by D·ε (D = distance to the center), and float
// positions are good to |p|·ε. Near the silhouette the area pdf ∝ 1/cos θ_y and the hit distance
// depend on that point like 1/cos²θ_y and 1/cos θ_y, so (measured: within 3× of this bound)
//   |Δpdf|/pdf ≲ (D ε / r)/cos²θ_y + (|p| ε / r)/cos θ_y,   |Δt| ≲ (D + |p|) ε / cos θ_y.
// A few draws within the float fuzz of the rim get pdf_li = 0 (the ray grazes past): allowed
// only where the bound says the rim is unresolved.
TEST_P(SphereLightCase, SampleAgreesWithPdfLiAndGeometry) {
    const SphereLight l = light();
    const Receiver ref = receiver();
    const double eps = std::ldexp(1.0, -24), r = kSphere.radius;
    const double D = c().d_over_r * r, P = length(ref.p) + length(kSphere.center);
    const Vec3 axis = normalize(kSphere.center - ref.p);
    const float cos_max = float(std::sqrt(1.0 - sin_theta_max() * sin_theta_max()));
    Pcg32 rng(mix_bits(700 + GetParam()), 2);
    int checked = 0, rim = 0;
    for (int k = 0; k < 20000; ++k) {
        const auto s = l.sample_li(ref, {rng.next_float(), rng.next_float()});
        if (!s) continue;
        ++checked;
        ASSERT_FALSE(s->delta);
        ASSERT_EQ(s->li, kRadiance);
        ASSERT_NEAR(length(s->wi), 1.0f, 1e-6f);
        const auto t =
            kSphere.intersect_t(Ray{ref.p, s->wi, 0.0f, std::numeric_limits<float>::infinity()});
        const float p = l.pdf_li(ref, s->wi);
        if (!t || p == 0) {
            // Only at the rim, within float resolution of it.
            ++rim;
            ASSERT_LT(std::abs(dot(s->wi, axis) - cos_max), 1e-6f)
                << "sample " << k << " is not at the rim";
            continue;
        }
        const Vec3 y = ref.p + s->wi * *t;
        ASSERT_GT(-dot(kSphere.normal_at(y), s->wi), 0.0f) << "the sampled point faces away";
        // cos θ_y of the sampled point itself, from its pdf = dist² / (cos θ_y · area).
        const double cos_y = c().mode == AreaSampling::area
                                 ? double(distance(s->p, ref.p)) * distance(s->p, ref.p) /
                                       (double(s->pdf) * kSphere.area())
                                 : -dot(kSphere.normal_at(y), s->wi);
        const double cy = std::clamp(cos_y, 1e-6, 1.0);
        const double pdf_tol = 1e-5 + 8 * ((D * eps / r) / (cy * cy) + (P * eps / r) / cy);
        ASSERT_NEAR(s->pdf / p, 1.0, c().mode == AreaSampling::solid_angle ? 1e-6 : pdf_tol)
            << "sample " << k << ", cos θ_y = " << cos_y;
        const double t_tol = 1e-5 * *t + 8 * (D + P) * eps / cy;
        ASSERT_NEAR(distance(s->p, ref.p), *t, t_tol) << "sample " << k << ", cos θ_y = " << cos_y;
    }
    EXPECT_GT(checked, 0.9 * 20000 * expected_integral());
    EXPECT_LT(rim, 1e-2 * checked);
}

INSTANTIATE_TEST_SUITE_P(SphereLight, SphereLightCase, ::testing::Range(0, kChi2Tests), case_name);

// ---------------------------------------------------------------------------------------------

// The light emits outward only: from inside every sampled point shows its back. (The density of
// the directions that reach the sphere from inside is still that of area sampling, so pdf_li is
// not 0 there; nothing is lit by them.)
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
                EXPECT_TRUE(l.le(kSphere.center + sample_uniform_sphere(u) * kSphere.radius,
                                 sample_uniform_sphere(u), -sample_uniform_sphere(u))
                                .is_black());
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
    stats::RunningStats est[2];
    for (AreaSampling m : {AreaSampling::area, AreaSampling::solid_angle}) {
        const SphereLight l(sphere, kRadiance, m);
        Pcg32 rng(mix_bits(900 + uint64_t(d_over_r)), uint64_t(m));
        for (int k = 0; k < 100000; ++k) {
            const auto s = l.sample_li(ref, {rng.next_float(), rng.next_float()});
            est[int(m)].add(s ? double(s->li.r) * std::max(0.0f, dot(ref.n, s->wi)) / s->pdf : 0.0);
        }
    }
    const stats::RunningStats& area = est[int(AreaSampling::area)];
    const stats::RunningStats& solid = est[int(AreaSampling::solid_angle)];
    EXPECT_LT(solid.variance(), area.variance());
    // Power: a 5 % error in the pdf would be more than 4 standard errors away.
    EXPECT_LT(4 * area.standard_error(), 0.05 * exact);
    EXPECT_LT(4 * solid.standard_error(), 0.05 * exact);
    // Unbiased: within 4 standard errors, plus a float floor of 2e-5·E (the solid-angle
    // estimate at d/r = 200 has almost no variance).
    EXPECT_TRUE(stats::within_z(area.mean(), area.standard_error(), exact, 4.0, 2e-5 * exact))
        << "by area";
    EXPECT_TRUE(stats::within_z(solid.mean(), solid.standard_error(), exact, 4.0, 2e-5 * exact))
        << "by solid angle";
}

INSTANTIATE_TEST_SUITE_P(SphereLight, SphereLightIrradiance,
                         ::testing::Values(1.5, 3.0, 20.0, 200.0));

TEST(SphereLight, EmitsOutwardOnly) {
    const SphereLight l(kSphere, kRadiance, AreaSampling::area);
    const Vec3 n = normalize(Vec3(0.2f, -0.5f, 0.84f));
    const Vec3 y = kSphere.center + n * kSphere.radius;
    EXPECT_EQ(l.le(y, n, n), kRadiance);
    EXPECT_EQ(l.le(y, n, normalize(n + Vec3(0.5f, 0, 0))), kRadiance);
    EXPECT_TRUE(l.le(y, n, -n).is_black());
    EXPECT_TRUE(l.le(y, n, normalize(-n + Vec3(0.5f, 0, 0))).is_black());
    // Grazing, cos = 0 exactly: nothing.
    EXPECT_TRUE(l.le(kSphere.center + Vec3(0, 0, 0.7f), {0, 0, 1}, {1, 0, 0}).is_black());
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
