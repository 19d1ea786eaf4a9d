// Fresnel (bsdfs/fresnel.h) and the conductor BSDF (bsdfs/conductor.h):
//   (a) sample() draws wi with density pdf() — chi-square over the sphere, draws lost below the
//       horizon in the harness's lost cell — for every (distribution, VndfMethod) × wo (2°, 45°,
//       85°) × α (0.01, 0.1, 0.5, 1, anisotropic) (microfacet_cases.h);
//   (b) sample() returns exactly eval() and pdf() at its direction, eval_pdf() is both, the lobe
//       is reciprocal and two-sided (a viewer below sees the mirror image);
//   (c) eval() against the Torrance–Sparrow formula written out here independently (D, Λ in
//       terms of θ and φ, Fresnel by the real-valued formula of Born & Wolf);
//   (d) unbiasedness: f·cos/pdf estimates the directional albedo (∫ f cos dωi by quadrature) for
//       every case, and the VNDF methods agree with each other (4 standard errors);
//   (e) bounded has a lower variance than heitz for GGX reflection at α ≥ 0.5 and grazing wo
//       (the ratio is asserted);
//   (f) white furnace: with F = 1 the directional albedo is ≤ 1 at many wo and roughnesses, and
//       → 1 as α → 0;
//   (g) the smooth conductor is a delta mirror weighted by F(cos θo); `reflectance` R (pbrt-v4's
//       mapping) reflects exactly R at normal incidence;
//   (h) Fresnel against closed forms: conductor normal incidence ((η−1)² + k²)/((η+1)² + k²), the
//       full angular formula of Born & Wolf, k = 0 equals the dielectric; dielectric normal
//       incidence, Brewster's angle (p-polarized reflectance 0), total internal reflection,
//       cos < 0 meaning the other side.
//
// Significance: kChi2Tests chi-square tests (the Chi2 cases, (a)), each at
// α = sidak_alpha(0.01, kChi2Tests), fixed seeds (lumis/sampling/stats/chi2.h).
#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

#include "bsdfs/bsdf_chi2.h"
#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/fresnel.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "microfacet_cases.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

using namespace microfacet_cases;

const int kChi2Tests = int(all_cases().size()); // 6 methods × 3 wo × 5 α = 90
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

// Gold-like η and k (three channels, different).
const Spectrum kEta(0.18f, 0.42f, 1.37f), kK(3.42f, 2.35f, 1.77f);

Vec3 mirror(Vec3 wo) { return {-wo.x, -wo.y, wo.z}; }

// The grid of reflected directions: around the mirror direction; for narrow lobes a cap of 30 α
// (reflection doubles the angles of the normals; the GGX tail beyond is the outside cell).
stats::SphereGrid reflected_grid(Vec3 wo, Alpha a) {
    stats::SphereGrid g;
    g.theta_cells = 24;
    g.phi_cells = 48;
    const float am = std::max(a.x, a.y);
    if (am < 0.05f) {
        g.frame = Frame(mirror(wo));
        g.theta_max = 30.0 * am;
    }
    return g;
}

class ConductorCase : public ::testing::TestWithParam<int> {
  protected:
    const Case& c() const {
        static const std::vector<Case> cases = all_cases();
        return cases[GetParam()];
    }
    ConductorBsdf bsdf() const { return ConductorBsdf(c().distribution(), kEta, kK); }
    Vec3 wo() const { return direction_deg(c().theta_o_deg, c().phi_o_deg); }
};

// (a)
TEST_P(ConductorCase, Chi2SampleMatchesPdf) {
    const ConductorBsdf b = bsdf();
    const Vec3 wo = this->wo();
    stats::SphereChi2Config cfg;
    static_cast<stats::SphereGrid&>(cfg) = reflected_grid(wo, c().alpha);
    cfg.samples = 150'000;
    cfg.seed = 5000 + GetParam();
    test::expect_sample_follows_pdf(b, wo, cfg, kAlpha);
}

// (b) and (d, per case).
TEST_P(ConductorCase, SampleAgreesWithEvalAndPdfAndEstimatesTheAlbedo) {
    const ConductorBsdf b = bsdf();
    const Vec3 wo = this->wo();
    EXPECT_EQ(b.flags(), kBsdfReflection | kBsdfGlossy);
    Pcg32 rng(mix_bits(700 + GetParam()), 5);
    stats::RunningStats weight;
    for (int k = 0; k < 20000; ++k) {
        const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
        if (!s) {
            weight.add(0.0);
            continue;
        }
        ASSERT_EQ(s->flags, kBsdfReflection | kBsdfGlossy);
        ASSERT_GT(s->wi.z, 0.0f);
        ASSERT_GT(s->pdf, 0.0f);
        const Spectrum f = b.eval(wo, s->wi);
        const float p = b.pdf(wo, s->wi);
        const BsdfEval e = b.eval_pdf(wo, s->wi);
        ASSERT_NEAR(s->pdf, p, 1e-5f * p) << k;
        ASSERT_EQ(e.pdf, p);
        const Spectrum back = b.eval(s->wi, wo); // reciprocity
        for (int ch = 0; ch < 3; ++ch) {
            ASSERT_NEAR(s->f[ch], f[ch], 1e-5f * f[ch]) << k;
            ASSERT_EQ(e.f[ch], f[ch]);
            ASSERT_NEAR(back[ch], f[ch], 2e-5f * f[ch]) << k;
        }
        weight.add(double(s->f.g) * s->wi.z / s->pdf);
    }
    const auto albedo =
        stats::integrate_sphere([&](Vec3 wi) { return b.eval(wo, wi).g * std::max(0.0f, wi.z); },
                                reflected_grid(wo, c().alpha), 1e-3);
    EXPECT_TRUE(stats::within_z(weight.mean(), weight.standard_error(), albedo.value, 4.0,
                                2e-4 * albedo.value))
        << b.describe() << ": f·cos/pdf against ∫ f cos dω";
    EXPECT_LE(albedo.value, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Conductor, ConductorCase, ::testing::Range(0, kChi2Tests), case_name);

// ---------------------------------------------------------------------------------------------
// (c) An independent Torrance–Sparrow for isotropic distributions, in spherical coordinates.

// Born & Wolf's real-valued conductor reflectance (sec. 14.2), in double.
double fresnel_conductor_reference(double cos_i, double eta, double k) {
    const double c2 = cos_i * cos_i, s2 = 1 - c2;
    const double t = eta * eta - k * k - s2;
    const double a2b2 = std::sqrt(t * t + 4 * eta * eta * k * k);
    const double a = std::sqrt(0.5 * (a2b2 + t));
    const double rs = (a2b2 - 2 * a * cos_i + c2) / (a2b2 + 2 * a * cos_i + c2);
    const double rp = rs * (c2 * a2b2 - 2 * a * cos_i * s2 + s2 * s2) /
                      (c2 * a2b2 + 2 * a * cos_i * s2 + s2 * s2);
    return 0.5 * (rs + rp);
}

double ndf_reference(MicrofacetType type, double alpha, double cos_m) {
    const double c2 = cos_m * cos_m, tan2 = (1 - c2) / c2, a2 = alpha * alpha;
    if (type == MicrofacetType::ggx)
        return a2 / (stats::kPiD * c2 * c2 * (a2 + tan2) * (a2 + tan2));
    return std::exp(-tan2 / a2) / (stats::kPiD * a2 * c2 * c2);
}

double lambda_reference(MicrofacetType type, double alpha, double cos_t) {
    const double tan_t = std::sqrt(1 - cos_t * cos_t) / cos_t;
    if (type == MicrofacetType::ggx) return (-1 + std::sqrt(1 + alpha * alpha * tan_t * tan_t)) / 2;
    const double a = 1 / (alpha * tan_t);
    return (std::erf(a) - 1) / 2 + std::exp(-a * a) / (2 * a * std::sqrt(stats::kPiD));
}

TEST(Conductor, EvalIsTorranceSparrow) {
    Pcg32 rng(21, 21);
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann})
        for (float alpha : {0.05f, 0.2f, 0.6f, 1.0f}) {
            const ConductorBsdf b(MicrofacetDistribution(type, alpha, alpha), kEta, kK);
            for (int k = 0; k < 500; ++k) {
                const Vec3 wo = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
                const Vec3 wi = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
                if (wo.z < 0.02f || wi.z < 0.02f) continue;
                const Vec3 h = normalize(wo + wi);
                const double d = ndf_reference(type, alpha, h.z);
                const double g = 1 / (1 + lambda_reference(type, alpha, wo.z) +
                                      lambda_reference(type, alpha, wi.z));
                const Spectrum f = b.eval(wo, wi);
                for (int ch = 0; ch < 3; ++ch) {
                    const double fr = fresnel_conductor_reference(dot(wo, h), kEta[ch], kK[ch]);
                    const double ref = d * fr * g / (4 * wo.z * wi.z);
                    ASSERT_NEAR(f[ch], ref, 2e-4 * ref + 1e-30)
                        << microfacet_type_name(type) << " α " << alpha << " ch " << ch;
                }
                // Below the horizon, or across the surface: nothing.
                ASSERT_TRUE(b.eval(wo, Vec3(wi.x, wi.y, -wi.z)).is_black());
            }
        }
}

// (b) Two-sided: a viewer below sees the mirror image of what a viewer above sees.
TEST(Conductor, TwoSided) {
    const ConductorBsdf b(MicrofacetDistribution(MicrofacetType::ggx, 0.3f, 0.5f), kEta, kK);
    const auto flip = [](Vec3 v) { return Vec3(v.x, v.y, -v.z); };
    Pcg32 rng(4, 4);
    for (int k = 0; k < 500; ++k) {
        const Vec3 wo = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
        const Vec2 u(rng.next_float(), rng.next_float());
        const auto up = b.sample(wo, 0.5f, u), down = b.sample(flip(wo), 0.5f, u);
        ASSERT_EQ(bool(up), bool(down));
        if (!up) continue;
        ASSERT_EQ(down->wi, flip(up->wi));
        ASSERT_EQ(down->pdf, up->pdf);
        ASSERT_EQ(down->f, up->f);
        ASSERT_EQ(b.pdf(flip(wo), down->wi), b.pdf(wo, up->wi));
        ASSERT_EQ(b.pdf(wo, down->wi), 0.0f);
        ASSERT_TRUE(b.eval(wo, down->wi).is_black());
    }
}

// ---------------------------------------------------------------------------------------------
// (d) Every VNDF method estimates the same albedo, and (e) bounded's variance.

stats::MeanEstimate albedo_estimate(const ConductorBsdf& b, Vec3 wo, int n, uint64_t seed) {
    Pcg32 rng(mix_bits(seed), seed);
    return stats::mean_and_stderr(n, [&](int64_t) {
        const Vec2 u(rng.next_float(), rng.next_float());
        const auto s = b.sample(wo, 0.5f, u);
        return s ? double(s->f.r) * s->wi.z / s->pdf : 0.0;
    });
}

TEST(Conductor, VndfMethodsAreUnbiasedAgainstEachOther) {
    int seed = 0;
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann})
        for (const Alpha a : kAlphas)
            for (float t : {2.0f, 45.0f, 70.0f, 85.0f}) {
                const Vec3 wo = direction_deg(t, 40);
                std::vector<stats::MeanEstimate> e;
                std::vector<VndfMethod> methods;
                for (const Method& m : kMethods) {
                    if (m.type != type) continue;
                    const ConductorBsdf b(MicrofacetDistribution(type, a.x, a.y, m.method), kEta,
                                          kK);
                    e.push_back(albedo_estimate(b, wo, 30000, 9000 + seed++));
                    methods.push_back(m.method);
                }
                for (size_t i = 1; i < e.size(); ++i) {
                    const double se = std::hypot(e[0].standard_error, e[i].standard_error);
                    EXPECT_TRUE(stats::within_z(e[i].mean, se, e[0].mean, 4.0, 1e-5))
                        << microfacet_type_name(type) << " " << vndf_method_name(methods[i])
                        << " against " << vndf_method_name(methods[0]) << ", α " << a.x << ","
                        << a.y << ", θo " << t;
                }
            }
}

TEST(Conductor, BoundedHasLowerVarianceThanHeitzAtGrazingAngles) {
    int seed = 0;
    for (float alpha : {0.5f, 0.75f, 1.0f})
        for (float t : {75.0f, 85.0f, 89.0f}) {
            const Vec3 wo = direction_deg(t, 10);
            auto variance = [&](VndfMethod m) {
                const ConductorBsdf b(MicrofacetDistribution(MicrofacetType::ggx, alpha, alpha, m),
                                      kEta, kK);
                return albedo_estimate(b, wo, 40000, 12000 + seed++).variance;
            };
            const double heitz = variance(VndfMethod::heitz);
            const double bounded = variance(VndfMethod::bounded);
            // Measured 0.27–0.50 at these settings.
            EXPECT_LT(bounded, 0.7 * heitz)
                << "α " << alpha << ", θo " << t << ": variance ratio " << bounded / heitz;
        }
}

// (f) White furnace: a conductor with F = 1 to 1e-5 (η = 1, k = 1e4) reflects at most what
// arrives, at every wo and roughness (single scattering loses energy, never gains it).
TEST(Conductor, WhiteFurnaceAlbedoAtMostOne) {
    const Spectrum eta(1.0f), k(1e4f);
    for (float c : {1.0f, 0.5f, 0.1f, 0.01f})
        EXPECT_GT(fresnel_conductor(c, 1.0f, 1e4f), 1.0f - 1e-5f);
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann})
        for (float alpha : {0.01f, 0.05f, 0.2f, 0.5f, 0.8f, 1.0f})
            for (float t : {0.0f, 20.0f, 40.0f, 60.0f, 75.0f, 85.0f, 89.0f}) {
                const ConductorBsdf b(MicrofacetDistribution(type, alpha, alpha), eta, k);
                const Vec3 wo = direction_deg(t, 0);
                const auto a = stats::integrate_sphere(
                    [&](Vec3 wi) { return b.eval(wo, wi).r * std::max(0.0f, wi.z); },
                    reflected_grid(wo, {alpha, alpha}));
                EXPECT_LE(a.value, 1.0 + 1e-3)
                    << microfacet_type_name(type) << " α " << alpha << " θo " << t;
                EXPECT_GT(a.value, 0.3) << microfacet_type_name(type) << " α " << alpha;
                // Nearly smooth and not grazing: nearly nothing is shadowed.
                if (alpha == 0.01f && t <= 60) {
                    EXPECT_NEAR(a.value, 1.0, 2e-3);
                }
            }
}

// ---------------------------------------------------------------------------------------------
// (g) Smooth conductors.

TEST(Conductor, SmoothIsAMirrorWeightedByFresnel) {
    const ConductorBsdf b(MicrofacetDistribution(MicrofacetType::ggx, 5e-4f, 5e-4f), kEta, kK);
    EXPECT_EQ(b.flags(), kBsdfReflection | kBsdfSpecular);
    for (float t : {0.0f, 30.0f, 60.0f, 85.0f, 95.0f, 150.0f}) {
        const Vec3 wo = direction_deg(t, 77);
        const auto s = b.sample(wo, 0.3f, {0.2f, 0.9f});
        ASSERT_TRUE(s);
        EXPECT_TRUE(s->specular());
        EXPECT_EQ(s->flags, kBsdfReflection | kBsdfSpecular);
        EXPECT_EQ(s->wi, mirror(wo));
        for (int ch = 0; ch < 3; ++ch) {
            const double fr = fresnel_conductor_reference(std::abs(wo.z), kEta[ch], kK[ch]);
            EXPECT_NEAR(s->f[ch] * std::abs(s->wi.z) / s->pdf, fr, 1e-5) << "θo " << t;
        }
        // A delta: eval and pdf are zero everywhere, the mirror direction included.
        EXPECT_TRUE(b.eval(wo, s->wi).is_black());
        EXPECT_EQ(b.pdf(wo, s->wi), 0.0f);
    }
}

TEST(Conductor, ReflectanceParameterIsTheNormalIncidenceReflectance) {
    const Spectrum r(0.9f, 0.5f, 0.05f);
    const ConductorBsdf b =
        ConductorBsdf::from_reflectance(MicrofacetDistribution(MicrofacetType::ggx, 0, 0), r);
    const auto s = b.sample(Vec3(0, 0, 1), 0.5f, {0.5f, 0.5f});
    ASSERT_TRUE(s);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(s->f[ch] * s->wi.z / s->pdf, r[ch], 1e-5f);
    // and, as a metal, brighter toward grazing incidence
    EXPECT_GT(b.fresnel(0.05f).b, 0.3f);
    EXPECT_NEAR(b.fresnel(1.0f).g, 0.5f, 1e-5f);
    // Reflectance 0 (η = 1, k = 0) must not make NaN.
    const ConductorBsdf black = ConductorBsdf::from_reflectance(
        MicrofacetDistribution(MicrofacetType::ggx, 0.3f, 0.3f), Spectrum(0.0f));
    EXPECT_TRUE(black.fresnel(0.0f).is_finite());
    EXPECT_TRUE(black.fresnel(0.5f).is_finite());
}

TEST(Conductor, InvalidParametersThrow) {
    const MicrofacetDistribution d(MicrofacetType::ggx, 0.3f, 0.3f);
    EXPECT_THROW(ConductorBsdf(d, Spectrum(0.0f), kK), Error);
    EXPECT_THROW(ConductorBsdf(d, kEta, Spectrum(-1.0f)), Error);
    EXPECT_THROW(ConductorBsdf(d, Spectrum(NAN), kK), Error);
    EXPECT_NO_THROW(ConductorBsdf(d, kEta, Spectrum(0.0f)));
}

// ---------------------------------------------------------------------------------------------
// (h) Fresnel.

TEST(Fresnel, ConductorMatchesClosedForms) {
    for (float eta : {0.2f, 1.0f, 1.5f, 3.0f})
        for (float k : {0.0f, 0.5f, 2.0f, 5.0f}) {
            if (eta == 1.0f && k == 0.0f) continue; // no interface
            const double f0 =
                ((eta - 1.0) * (eta - 1.0) + k * k) / ((eta + 1.0) * (eta + 1.0) + k * k);
            EXPECT_NEAR(fresnel_conductor(1.0f, eta, k), f0, 1e-6) << eta << " " << k;
            for (double c = 0.02; c < 1; c += 0.07)
                EXPECT_NEAR(fresnel_conductor(float(c), eta, k),
                            fresnel_conductor_reference(c, eta, k), 2e-5)
                    << "η " << eta << " k " << k << " cos " << c;
            EXPECT_NEAR(fresnel_conductor(0.0f, eta, k), 1.0f, 1e-6);
        }
    // k = 0 and η > 1: the dielectric.
    for (double c = 0.05; c <= 1; c += 0.05)
        EXPECT_NEAR(fresnel_conductor(float(c), 1.5f, 0.0f), fresnel_dielectric(float(c), 1.5f),
                    1e-6);
    // Per channel.
    const Spectrum f = fresnel_conductor(0.6f, kEta, kK);
    for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(f[ch], fresnel_conductor(0.6f, kEta[ch], kK[ch]));
}

TEST(Fresnel, DielectricClosedForms) {
    for (float eta : {1.33f, 1.5f, 2.4f}) {
        const double f0 = (eta - 1.0) * (eta - 1.0) / ((eta + 1.0) * (eta + 1.0));
        EXPECT_NEAR(fresnel_dielectric(1.0f, eta), f0, 1e-6);
        EXPECT_NEAR(fresnel_dielectric(-1.0f, eta), f0, 1e-6); // the same from inside
        // Brewster's angle tan θB = η: the p-polarized wave is not reflected at all.
        const double tb = std::atan(double(eta));
        const FresnelPolarized b = fresnel_dielectric_polarized(float(std::cos(tb)), eta);
        EXPECT_NEAR(b.p, 0.0f, 1e-6f) << eta;
        EXPECT_GT(b.s, 0.05f);
        EXPECT_GT(fresnel_dielectric_polarized(float(std::cos(tb + 0.1)), eta).p, 1e-3f);
        // From inside beyond the critical angle sin θc = 1/η: total internal reflection.
        const double tc = std::asin(1.0 / eta);
        EXPECT_EQ(fresnel_dielectric(-float(std::cos(tc + 0.02)), eta), 1.0f);
        EXPECT_EQ(fresnel_dielectric(float(std::cos(tc + 0.02)), 1.0f / eta), 1.0f);
        EXPECT_LT(fresnel_dielectric(-float(std::cos(tc - 0.02)), eta), 1.0f);
        // cos < 0 is the other side: F(−c, η) = F(c, 1/η).
        for (double c = 0.1; c < 1; c += 0.1)
            EXPECT_FLOAT_EQ(fresnel_dielectric(-float(c), eta),
                            fresnel_dielectric(float(c), 1 / eta));
        // At 60° from outside, against the formulas in terms of θt (Snell).
        const double ti = stats::kPiD / 3, tt = std::asin(std::sin(ti) / eta);
        const double rs = std::sin(ti - tt) / std::sin(ti + tt),
                     rp = std::tan(ti - tt) / std::tan(ti + tt);
        EXPECT_NEAR(fresnel_dielectric(0.5f, eta), 0.5 * (rs * rs + rp * rp), 1e-6);
    }
}

} // namespace
} // namespace lumis
