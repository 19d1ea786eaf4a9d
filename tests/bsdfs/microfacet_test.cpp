// Microfacet distributions (bsdfs/microfacet.h):
//   (a) ∫ D(m) cos θm dm = 1, GGX and Beckmann, isotropic and anisotropic, α from 0.01 to 1;
//   (b) the weak white furnace (Heitz 2014, eq. of Λ's definition):
//       ∫ G1(wo) max(0, wo·m) D(m) dm / cos θo = 1 at many wo — this is what Λ must satisfy, so
//       it catches any error of Λ, and of G1 built on it;
//   (c) sample_wm draws m with density pdf_wm (chi-square over the sphere of normals) for every
//       (distribution, VndfMethod) × wo (2°, 45°, 85°) × α (0.01, 0.1, 0.5, 1, anisotropic), and
//       ∫ pdf_wm dm = 1 for each (bounded's too: it draws m from a smaller cap, renormalized);
//   (d) the two forms of G: symmetric, height-correlated ≥ separable, equal where one Λ is 0;
//   (e) bounded covers the whole hemisphere of reflections (its pdf is positive at every wi above
//       the horizon, so it is unbiased) and loses fewer draws below it than heitz;
//   (f) caps/bounded with Beckmann throw lumis::Error naming both; invalid α throws;
//       roughness_to_alpha is pbrt-v4's √roughness.
//
// Significance: kChi2Tests chi-square tests (the Chi2 cases, (c)), each at
// α = sidak_alpha(0.01, kChi2Tests), fixed seeds (lumis/sampling/stats/chi2.h).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "lumis/bsdfs/microfacet.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "microfacet_cases.h"

namespace lumis {
namespace {

using namespace microfacet_cases;

const int kChi2Tests = int(all_cases().size()); // 6 methods × 3 wo × 5 α = 90
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

// The grid of normals: around +z; for narrow distributions a cap of 15 α holding the core (the
// GGX tail beyond it, ~0.5 %, is the harness's outside cell), else the upper hemisphere.
stats::SphereGrid normal_grid(float alpha_max) {
    stats::SphereGrid g;
    g.theta_cells = 30;
    g.phi_cells = 60;
    g.theta_max = alpha_max < 0.05f ? std::atan(15.0 * alpha_max) : stats::kPiD / 2;
    return g;
}

// (a) Normalization of the projected NDF.
TEST(Microfacet, ProjectedNdfIntegratesToOne) {
    const Alpha alphas[] = {{0.01f, 0.01f}, {0.03f, 0.03f}, {0.1f, 0.1f},  {0.3f, 0.3f},
                            {0.6f, 0.6f},   {1.0f, 1.0f},   {0.05f, 0.3f}, {0.8f, 0.2f}};
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann})
        for (const Alpha a : alphas) {
            const MicrofacetDistribution d(type, a.x, a.y, VndfMethod::full);
            const auto e = stats::integrate_sphere([&](Vec3 m) { return d.d(m) * m.z; },
                                                   normal_grid(std::max(a.x, a.y)), 1e-5);
            EXPECT_NEAR(e.value, 1.0, 1e-3)
                << microfacet_type_name(type) << " α = " << a.x << ", " << a.y;
        }
}

// (b) The weak white furnace: the visible normals of every wo integrate to 1.
TEST(Microfacet, WeakWhiteFurnace) {
    const Alpha alphas[] = {{0.01f, 0.01f}, {0.1f, 0.1f}, {0.5f, 0.5f}, {1.0f, 1.0f}, {0.1f, 0.7f}};
    const double thetas[] = {0, 45, 80, 89};
    int k = 0;
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann})
        for (const Alpha a : alphas)
            for (double t : thetas) {
                const MicrofacetDistribution d(type, a.x, a.y, VndfMethod::full);
                const Vec3 wo = direction_deg(t, 17 + 41 * k++);
                const auto e = stats::integrate_sphere(
                    [&](Vec3 m) { return d.g1(wo) * std::max(0.0f, dot(wo, m)) * d.d(m) / wo.z; },
                    normal_grid(std::max(a.x, a.y)), 1e-4);
                EXPECT_NEAR(e.value, 1.0, 1e-3) << microfacet_type_name(type) << " α = " << a.x
                                                << ", " << a.y << ", θo = " << t;
            }
}

class MicrofacetCase : public ::testing::TestWithParam<int> {
  protected:
    const Case& c() const {
        static const std::vector<Case> cases = all_cases();
        return cases[GetParam()];
    }
};

// (c) sample_wm against pdf_wm, and ∫ pdf_wm = 1.
TEST_P(MicrofacetCase, Chi2SampleWmMatchesPdfWm) {
    const MicrofacetDistribution d = c().distribution();
    const Vec3 wo = direction_deg(c().theta_o_deg, c().phi_o_deg);
    stats::SphereChi2Config cfg;
    static_cast<stats::SphereGrid&>(cfg) = normal_grid(std::max(c().alpha.x, c().alpha.y));
    cfg.samples = 200'000;
    cfg.seed = 3000 + GetParam();
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float) -> std::optional<Vec3> { return d.sample_wm(wo, u); },
        [&](Vec3 m) { return d.pdf_wm(wo, m); }, cfg);
    EXPECT_GT(r.p_value, kAlpha) << c().name() << "\n" << r.message;
    EXPECT_EQ(r.non_unit, 0) << r.message;
    EXPECT_EQ(r.invalid, 0) << r.message;
    EXPECT_NEAR(r.pdf_integral, 1.0, 2e-3) << r.message;
}

INSTANTIATE_TEST_SUITE_P(Microfacet, MicrofacetCase, ::testing::Range(0, kChi2Tests), case_name);

// (d) The two masking–shadowing forms.
TEST(Microfacet, HeightCorrelatedAndSeparableMasking) {
    Pcg32 rng(7, 7);
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann}) {
        const MicrofacetDistribution d(type, 0.4f, 0.7f, VndfMethod::full);
        const Vec3 n(0, 0, 1);
        EXPECT_EQ(d.lambda(n), 0.0f);
        EXPECT_EQ(d.g1(n), 1.0f);
        for (int k = 0; k < 1000; ++k) {
            const Vec3 a = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
            const Vec3 b = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
            const float hc = d.g_height_correlated(a, b), sep = d.g_separable(a, b);
            // 1/(1 + Λa + Λb) ≥ 1/((1 + Λa)(1 + Λb)): correlated heights shadow less.
            ASSERT_GE(hc * (1 + 1e-6f), sep);
            ASSERT_GT(hc, 0.0f);
            ASSERT_FLOAT_EQ(hc, d.g_height_correlated(b, a));
            ASSERT_FLOAT_EQ(sep, d.g1(a) * d.g1(b));
            ASSERT_FLOAT_EQ(hc, 1.0f / (1.0f + d.lambda(a) + d.lambda(b)));
            // Λ(−w) = Λ(w): masking does not depend on the side.
            ASSERT_EQ(d.lambda(a), d.lambda(Vec3(a.x, a.y, -a.z)));
            // At the normal no shadowing: both forms are G1 of the other direction.
            ASSERT_FLOAT_EQ(d.g_height_correlated(n, b), d.g1(b));
            ASSERT_FLOAT_EQ(d.g_separable(n, b), d.g1(b));
        }
    }
}

// GGX's Λ in closed form at a known point: α tanθ = 1 gives Λ = (√2 − 1)/2.
TEST(Microfacet, GgxLambdaClosedForm) {
    const MicrofacetDistribution d(MicrofacetType::ggx, 0.5f, 0.5f, VndfMethod::heitz);
    const double theta = std::atan(2.0); // tanθ = 2
    const Vec3 w(float(std::sin(theta)), 0, float(std::cos(theta)));
    EXPECT_NEAR(d.lambda(w), (std::sqrt(2.0) - 1) / 2, 1e-6);
}

// Anisotropy: αx applies along x. Swapping αx and αy is a quarter turn of the surface.
TEST(Microfacet, AnisotropyAxes) {
    Pcg32 rng(3, 3);
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann}) {
        const MicrofacetDistribution a(type, 0.2f, 0.6f), b(type, 0.6f, 0.2f);
        for (int k = 0; k < 200; ++k) {
            const Vec3 m = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
            const Vec3 turned(-m.y, m.x, m.z);
            ASSERT_NEAR(a.d(m), b.d(turned), 1e-5f * a.d(m));
            ASSERT_NEAR(a.lambda(m), b.lambda(turned), 1e-5f * a.lambda(m) + 1e-7f);
        }
        // The slopes along x are the narrower ones: D falls off faster tilting toward x.
        const Vec3 tilt_x = direction_deg(10, 0), tilt_y = direction_deg(10, 90);
        EXPECT_LT(a.d(tilt_x), a.d(tilt_y)) << microfacet_type_name(type);
    }
}

// (e) bounded: its pdf of the reflected direction is positive over the whole upper hemisphere
// (the cap it cuts holds only reflections below the horizon), and it loses fewer draws there.
TEST(Microfacet, BoundedCoversTheHemisphereAndLosesLess) {
    Pcg32 rng(11, 11);
    for (const Alpha a : {Alpha{0.05f, 0.05f}, Alpha{0.3f, 0.3f}, Alpha{0.7f, 0.7f},
                          Alpha{1.0f, 1.0f}, Alpha{0.2f, 0.8f}})
        for (double t : {0.0, 30.0, 60.0, 85.0, 89.0}) {
            const MicrofacetDistribution bounded(MicrofacetType::ggx, a.x, a.y,
                                                 VndfMethod::bounded);
            const MicrofacetDistribution heitz(MicrofacetType::ggx, a.x, a.y, VndfMethod::heitz);
            const Vec3 wo = direction_deg(t, 33);
            for (int k = 0; k < 2000; ++k) {
                const Vec3 wi = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
                if (wi.z < 1e-3f) continue;
                ASSERT_GT(bounded.pdf_reflected(wo, wi), 0.0f)
                    << "α " << a.x << "," << a.y << " θo " << t << " wi.z " << wi.z;
            }
            int lost_b = 0, lost_h = 0;
            const int n = 20000;
            for (int k = 0; k < n; ++k) {
                const Vec2 u(rng.next_float(), rng.next_float());
                lost_b += reflect(wo, bounded.sample_wm(wo, u)).z <= 0;
                lost_h += reflect(wo, heitz.sample_wm(wo, u)).z <= 0;
            }
            // At small α the cap is nearly caps' own (k → 1): equal up to noise. Where the paper
            // shows the gain (rough, grazing) it must be large.
            EXPECT_LE(lost_b, lost_h + 4 * std::sqrt(lost_h) + 1) << "α " << a.x << " θo " << t;
            if (t >= 60 && a.x >= 0.3f && a.x < 1) {
                EXPECT_LT(lost_b, 0.8 * lost_h) << "α " << a.x << " θo " << t;
            }
        }
}

// At exact normal incidence (a degenerate basis for Heitz 2018's disk, φo undefined) every
// method still draws unit upper-hemisphere normals where its pdf is positive.
TEST(Microfacet, NormalIncidenceIsHandled) {
    Pcg32 rng(9, 9);
    for (const Method& mm : kMethods)
        for (const Alpha a : kAlphas) {
            const MicrofacetDistribution d(mm.type, a.x, a.y, mm.method);
            const Vec3 wo(0, 0, 1);
            for (int k = 0; k < 500; ++k) {
                const Vec3 m = d.sample_wm(wo, {rng.next_float(), rng.next_float()});
                ASSERT_NEAR(length(m), 1.0f, 1e-5f) << vndf_method_name(mm.method);
                ASSERT_GT(m.z, 0.0f);
                ASSERT_GT(d.pdf_wm(wo, m), 0.0f);
            }
        }
}

// pdf_reflected is pdf_wm times the reflection Jacobian 1/(4 |wo·m|).
TEST(Microfacet, ReflectedPdfIsTheNormalPdfTimesTheJacobian) {
    Pcg32 rng(5, 5);
    for (const Method& mm : kMethods) {
        const MicrofacetDistribution d(mm.type, 0.3f, 0.45f, mm.method);
        const Vec3 wo = direction_deg(50, 20);
        for (int k = 0; k < 500; ++k) {
            const Vec3 wi = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
            const Vec3 m = normalize(wo + wi);
            const float expected = d.pdf_wm(wo, m) / (4 * dot(wo, m));
            ASSERT_NEAR(d.pdf_reflected(wo, wi), expected, 1e-4f * expected);
        }
        EXPECT_EQ(d.pdf_reflected(wo, Vec3(0.6f, 0, -0.8f)), 0.0f);
    }
}

// (f) Errors and the roughness mapping.
TEST(Microfacet, GgxOnlyMethodsRejectBeckmann) {
    for (VndfMethod m : {VndfMethod::caps, VndfMethod::bounded}) {
        try {
            MicrofacetDistribution(MicrofacetType::beckmann, 0.3f, 0.3f, m);
            ADD_FAILURE() << "no error for beckmann with " << vndf_method_name(m);
        } catch (const Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("beckmann"), std::string::npos) << what;
            EXPECT_NE(what.find(vndf_method_name(m)), std::string::npos) << what;
        }
        EXPECT_THROW(MicrofacetDistribution::check_method(MicrofacetType::beckmann, m), Error);
        EXPECT_NO_THROW(MicrofacetDistribution(MicrofacetType::ggx, 0.3f, 0.3f, m));
    }
    EXPECT_NO_THROW(MicrofacetDistribution(MicrofacetType::beckmann, 0.3f, 0.3f, VndfMethod::full));
    EXPECT_NO_THROW(
        MicrofacetDistribution(MicrofacetType::beckmann, 0.3f, 0.3f, VndfMethod::heitz));
    EXPECT_THROW(MicrofacetDistribution(MicrofacetType::ggx, -0.1f, 0.3f), Error);
    EXPECT_THROW(MicrofacetDistribution(MicrofacetType::ggx, 0.3f, NAN), Error);
    EXPECT_THROW(MicrofacetDistribution(MicrofacetType::ggx, INFINITY, 0.3f), Error);
}

TEST(Microfacet, RoughnessToAlphaIsPbrtV4s) {
    EXPECT_FLOAT_EQ(roughness_to_alpha(0.25f), 0.5f);
    EXPECT_FLOAT_EQ(roughness_to_alpha(0.01f), 0.1f);
    EXPECT_FLOAT_EQ(roughness_to_alpha(1.0f), 1.0f);
    EXPECT_EQ(roughness_to_alpha(0.0f), 0.0f);
    EXPECT_TRUE(MicrofacetDistribution(MicrofacetType::ggx, 5e-4f, 9e-4f).effectively_smooth());
    EXPECT_FALSE(MicrofacetDistribution(MicrofacetType::ggx, 5e-4f, 1e-3f).effectively_smooth());
}

} // namespace
} // namespace lumis
