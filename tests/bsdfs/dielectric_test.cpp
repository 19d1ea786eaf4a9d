// The dielectric BSDF (bsdfs/dielectric.h), smooth and rough, from both sides:
//   (a) the rough sample() draws wi with density pdf() over the WHOLE sphere, reflection and
//       transmission together — chi-square, viewer outside (wo.z > 0) and inside (wo.z < 0),
//       θo ∈ {2°, 45°, 85°}, α ∈ {0.01, 0.1, 0.5, 1} (GGX, heitz), Beckmann / caps / full
//       (normals facing away) at every θo, α = 0.05, and an anisotropic α = (0.1, 0.4);
//   (b) sample() returns exactly eval() and pdf() at its direction, eval_pdf() is both, the flags
//       and η' say which side wi is on, and f·|cos θi|/pdf estimates ∫ f |cos θi| dωi (quadrature
//       over the sphere): catches f, pdf or sampling faults the chi-square is blind to;
//   (c) eval() against Walter et al. 2007 written out independently, in double (reference D, Λ,
//       Fresnel from Snell's angles, the half vectors computed from angles);
//   (d) white furnace, 1/η'² divided out: the rough weight never exceeds 1, its mean is ≤ 1 and
//       within 0.5 % of 1 at α = 0.01 (θo ≤ 60°) — a dropped cosine or Jacobian breaks it;
//   (e) the η² rule of radiance: transmission obeys f(wo, wi)/η_o² = f(wi, wo)/η_i² (Veach 1997,
//       sec. 5.2; η_o, η_i the indices on wo's and wi's sides), and not f(wo, wi) = f(wi, wo);
//       reflection is reciprocal;
//   (f) smooth: a delta pair chosen with probability F and 1 − F (binomial test), each sample's
//       weight exactly 1 (reflection) or 1/η'² (refraction), i.e. R + T = 1; the refracted
//       direction obeys Snell's law (η' sin θt = sin θo, opposite azimuth); from inside beyond
//       the critical angle only reflection, with weight 1 (also rough: no sample crosses);
//   (g) refract() itself: Snell, unit length, coplanar, nullopt on total internal reflection.
//
// Significance: kChi2Tests chi-square tests ((a), one per case), each at
// α = sidak_alpha(0.01, kChi2Tests) = sidak_alpha(0.01, 46); fixed seeds
// (lumis/sampling/stats/chi2.h). The z-tests use 4 standard errors (not part of the Šidák budget,
// as in conductor_test.cpp).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "bsdfs/bsdf_chi2.h"
#include "lumis/bsdfs/dielectric.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "microfacet_cases.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

using microfacet_cases::direction_deg;

constexpr float kEta = 1.5f;

struct Case {
    MicrofacetType type;
    VndfMethod method;
    float alpha;
    float theta_o_deg;
    float side;        // +1: the viewer outside, −1: inside the glass
    float alpha_y = 0; // 0: isotropic (alpha_y = alpha)
    MicrofacetDistribution distribution() const {
        return MicrofacetDistribution(type, alpha, alpha_y > 0 ? alpha_y : alpha, method);
    }
    Vec3 wo(float phi_deg = 30.0f) const {
        const Vec3 w = direction_deg(theta_o_deg, phi_deg);
        return {w.x, w.y, side * w.z};
    }
};

// GGX (heitz) at every roughness from 0.01 to 1 and every θo; each other sampling method and
// Beckmann at every θo; an anisotropic case; all from both sides.
std::vector<Case> chi2_cases() {
    std::vector<Case> cases;
    for (float side : {1.0f, -1.0f}) {
        for (float t : {2.0f, 45.0f, 85.0f}) {
            for (float a : {0.01f, 0.1f, 0.5f, 1.0f})
                cases.push_back({MicrofacetType::ggx, VndfMethod::heitz, a, t, side});
            cases.push_back({MicrofacetType::beckmann, VndfMethod::heitz, 0.3f, t, side});
            cases.push_back({MicrofacetType::ggx, VndfMethod::caps, 0.3f, t, side});
            cases.push_back({MicrofacetType::ggx, VndfMethod::full, 0.3f, t, side});
        }
        cases.push_back({MicrofacetType::ggx, VndfMethod::heitz, 0.05f, 30.0f, side});
        cases.push_back({MicrofacetType::ggx, VndfMethod::heitz, 0.1f, 45.0f, side, 0.4f});
    }
    return cases;
}

const int kChi2Tests = int(chi2_cases().size()); // 46
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

std::string case_name(const ::testing::TestParamInfo<int>& info) {
    const Case c = chi2_cases()[info.param];
    std::string s =
        fmt::format("{}_{}_a{}{}_t{}_{}", microfacet_type_name(c.type), vndf_method_name(c.method),
                    c.alpha, c.alpha_y > 0 ? fmt::format("x{}", c.alpha_y) : "", c.theta_o_deg,
                    c.side > 0 ? "outside" : "inside");
    for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return s;
}

class DielectricCase : public ::testing::TestWithParam<int> {
  protected:
    Case c() const { return chi2_cases()[GetParam()]; }
    DielectricBsdf bsdf() const { return DielectricBsdf(kEta, c().distribution()); }
};

// Whole sphere, 2° rings: the transmitted lobe at α = 0.1 and normal incidence is a few degrees.
stats::SphereGrid whole_sphere() {
    stats::SphereGrid g;
    g.theta_cells = 90;
    g.phi_cells = 48;
    return g;
}

// (a)
TEST_P(DielectricCase, Chi2SampleMatchesPdfOverTheWholeSphere) {
    const DielectricBsdf b = bsdf();
    const Vec3 wo = c().wo();
    stats::SphereChi2Config cfg;
    static_cast<stats::SphereGrid&>(cfg) = whole_sphere();
    cfg.samples = 200'000;
    cfg.seed = 8100 + GetParam();
    test::expect_sample_follows_pdf(b, wo, cfg, kAlpha);
}

// (b)
TEST_P(DielectricCase, SampleAgreesWithEvalAndPdfAndEstimatesTheIntegral) {
    const DielectricBsdf b = bsdf();
    const Vec3 wo = c().wo();
    const float etap = b.relative_eta(wo);
    Pcg32 rng(mix_bits(900 + GetParam()), 9);
    stats::RunningStats weight;
    int transmitted = 0;
    for (int k = 0; k < 20000; ++k) {
        const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
        if (!s) {
            weight.add(0.0);
            continue;
        }
        const bool through = s->wi.z * wo.z < 0;
        transmitted += through;
        ASSERT_EQ(s->flags,
                  through ? kBsdfTransmission | kBsdfGlossy : kBsdfReflection | kBsdfGlossy);
        ASSERT_EQ(s->eta, through ? etap : 1.0f);
        const BsdfEval e = b.eval_pdf(wo, s->wi);
        ASSERT_GT(s->pdf, 0.0f);
        ASSERT_NEAR(s->pdf, b.pdf(wo, s->wi), 1e-5f * s->pdf) << k;
        ASSERT_NEAR(s->f.g, b.eval(wo, s->wi).g, 1e-5f * s->f.g) << k;
        ASSERT_EQ(e.pdf, b.pdf(wo, s->wi));
        ASSERT_EQ(e.f, b.eval(wo, s->wi));
        weight.add(double(s->f.g) * std::abs(s->wi.z) / s->pdf);
    }
    // Beyond the critical angle inside the glass only the rough tail of the NDF lets light out;
    // the light Beckmann tail may not in 20 000 samples.
    const bool beyond_critical = wo.z < 0 && std::sin(c().theta_o_deg * kPi / 180) * kEta > 1;
    if (!beyond_critical) {
        EXPECT_GT(transmitted, 0) << "no sample went through";
    }
    const auto integral = stats::integrate_sphere(
        [&](Vec3 wi) { return b.eval(wo, wi).g * std::abs(wi.z); }, whole_sphere(), 1e-3);
    EXPECT_TRUE(stats::within_z(weight.mean(), weight.standard_error(), integral.value, 4.0,
                                2e-3 * integral.value))
        << b.describe() << ": f·|cos|/pdf against ∫ f |cos| dω";
}

INSTANTIATE_TEST_SUITE_P(Dielectric, DielectricCase, ::testing::Range(0, kChi2Tests), case_name);

// ---------------------------------------------------------------------------------------------
// (c) Walter et al. 2007 in double, from angles.

double ndf_reference(MicrofacetType type, double alpha, double cos_m) {
    const double c2 = cos_m * cos_m, tan2 = (1 - c2) / c2, a2 = alpha * alpha;
    if (type == MicrofacetType::ggx)
        return a2 / (stats::kPiD * c2 * c2 * (a2 + tan2) * (a2 + tan2));
    return std::exp(-tan2 / a2) / (stats::kPiD * a2 * c2 * c2);
}

double lambda_reference(MicrofacetType type, double alpha, double cos_t) {
    cos_t = std::abs(cos_t);
    const double tan_t = std::sqrt(1 - cos_t * cos_t) / cos_t;
    if (type == MicrofacetType::ggx) return (-1 + std::sqrt(1 + alpha * alpha * tan_t * tan_t)) / 2;
    const double a = 1 / (alpha * tan_t);
    return (std::erf(a) - 1) / 2 + std::exp(-a * a) / (2 * a * std::sqrt(stats::kPiD));
}

// Fresnel for light meeting a facet at angle θ from the side of relative index n = n_t/n_i.
double fresnel_reference(double cos_t, double n) {
    const double ti = std::acos(cos_t), st = std::sin(ti) / n;
    if (st >= 1) return 1;
    const double tt = std::asin(st);
    if (ti < 1e-6) return (n - 1) * (n - 1) / ((n + 1) * (n + 1));
    const double rs = std::sin(ti - tt) / std::sin(ti + tt),
                 rp = std::tan(ti - tt) / std::tan(ti + tt);
    return 0.5 * (rs * rs + rp * rp);
}

struct D3 {
    double x, y, z;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator*(double s, D3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 unit(D3 a) { return (1 / std::sqrt(dot(a, a))) * a; }

double walter_reference(MicrofacetType type, double alpha, double eta, Vec3 wo_f, Vec3 wi_f) {
    const D3 wo{wo_f.x, wo_f.y, wo_f.z}, wi{wi_f.x, wi_f.y, wi_f.z};
    const bool reflection = wo.z * wi.z > 0;
    // Indices of wo's medium and of the other one (outside: 1, inside: η).
    const double n_o = wo.z > 0 ? 1 : eta, n_other = wo.z > 0 ? eta : 1;
    const double n_i = reflection ? n_o : n_other;
    D3 m = reflection ? unit(wo + wi) : unit(n_o * wo + n_i * wi); // Walter eq. 13, 16
    if (m.z < 0) m = -1.0 * m;
    const double om = dot(wo, m), im = dot(wi, m);
    if (om * wo.z <= 0 || im * wi.z <= 0) return 0;
    const double d = ndf_reference(type, alpha, m.z);
    const double g =
        1 / (1 + lambda_reference(type, alpha, wo.z) + lambda_reference(type, alpha, wi.z));
    const double f = fresnel_reference(std::abs(om), n_other / n_o);
    if (reflection) return f * d * g / (4 * std::abs(wo.z * wi.z));
    // Walter eq. 21, whose η_o² (o the direction toward the viewer) is radiance's factor.
    const double den = n_i * im + n_o * om;
    return std::abs(im * om / (wi.z * wo.z)) * n_o * n_o * (1 - f) * g * d / (den * den);
}

TEST(Dielectric, EvalIsWalter2007) {
    Pcg32 rng(31, 31);
    int through = 0, reflected = 0;
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann})
        for (float alpha : {0.1f, 0.3f, 0.8f}) {
            const DielectricBsdf b(kEta, MicrofacetDistribution(type, alpha, alpha));
            for (int k = 0; k < 2000; ++k) {
                const Vec3 wo = sample_uniform_sphere({rng.next_float(), rng.next_float()});
                const Vec3 wi = sample_uniform_sphere({rng.next_float(), rng.next_float()});
                if (std::abs(wo.z) < 0.05f || std::abs(wi.z) < 0.05f) continue;
                const double ref = walter_reference(type, alpha, kEta, wo, wi);
                const float f = b.eval(wo, wi).g;
                ASSERT_NEAR(f, ref, 1e-3 * ref + 1e-6)
                    << microfacet_type_name(type) << " α " << alpha << " wo.z " << wo.z << " wi.z "
                    << wi.z;
                if (ref > 1e-3) (wo.z * wi.z < 0 ? through : reflected) += 1;
            }
        }
    EXPECT_GT(through, 500);
    EXPECT_GT(reflected, 500);
}

// ---------------------------------------------------------------------------------------------
// (d) White furnace with the radiance factor divided out: E[f |cos|/pdf · η'²(if refracted)].

stats::MeanEstimate furnace(const DielectricBsdf& b, Vec3 wo, int n, uint64_t seed, float& max) {
    Pcg32 rng(mix_bits(seed), seed);
    max = 0;
    return stats::mean_and_stderr(n, [&](int64_t) {
        const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
        if (!s) return 0.0;
        const double w = double(s->f.g) * std::abs(s->wi.z) / s->pdf *
                         (is_transmission(s->flags) ? s->eta * s->eta : 1.0f);
        max = std::max(max, float(w));
        return w;
    });
}

TEST(Dielectric, RoughWhiteFurnaceAtMostOneAndNearOneWhenSmooth) {
    int seed = 0;
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann})
        for (float side : {1.0f, -1.0f})
            for (float alpha : {0.01f, 0.1f, 0.5f, 1.0f})
                for (float t : {0.0f, 30.0f, 60.0f, 80.0f, 85.0f}) {
                    const DielectricBsdf b(kEta, MicrofacetDistribution(type, alpha, alpha));
                    const Vec3 w = direction_deg(t, 50);
                    const Vec3 wo(w.x, w.y, side * w.z);
                    float max = 0;
                    const auto e = furnace(b, wo, 20000, 300 + seed++, max);
                    const std::string what = fmt::format(
                        "{} α {} θo {} side {}", microfacet_type_name(type), alpha, t, side);
                    // Visible-normal sampling makes each weight G(wo, wi)/G1(wo) ≤ 1.
                    EXPECT_LE(max, 1.0f + 1e-4f) << what;
                    EXPECT_LE(e.mean, 1.0 + 4 * e.standard_error + 1e-5) << what;
                    EXPECT_GT(e.mean, 0.3) << what;
                    if (alpha == 0.01f && t <= 60) {
                        EXPECT_NEAR(e.mean, 1.0, 5e-3) << what;
                    }
                }
}

// Every visible-normal method estimates the same integral (equal means within 4 standard errors
// of their difference): a method whose pdf disagreed with its draws would shift its mean.
TEST(Dielectric, VndfMethodsAreUnbiasedAgainstEachOther) {
    struct Method {
        MicrofacetType type;
        VndfMethod method;
    };
    const Method methods[] = {{MicrofacetType::ggx, VndfMethod::heitz},
                              {MicrofacetType::ggx, VndfMethod::full},
                              {MicrofacetType::ggx, VndfMethod::caps},
                              {MicrofacetType::beckmann, VndfMethod::heitz},
                              {MicrofacetType::beckmann, VndfMethod::full}};
    int seed = 0;
    for (MicrofacetType type : {MicrofacetType::ggx, MicrofacetType::beckmann})
        for (float side : {1.0f, -1.0f})
            for (float alpha : {0.1f, 0.5f, 1.0f})
                for (float t : {2.0f, 45.0f, 85.0f}) {
                    const Vec3 w = direction_deg(t, 20);
                    const Vec3 wo(w.x, w.y, side * w.z);
                    std::vector<stats::MeanEstimate> e;
                    for (const Method& m : methods) {
                        if (m.type != type) continue;
                        float max = 0;
                        const DielectricBsdf b(
                            kEta, MicrofacetDistribution(type, alpha, alpha, m.method));
                        e.push_back(furnace(b, wo, 30000, 7000 + seed++, max));
                    }
                    for (size_t i = 1; i < e.size(); ++i) {
                        const double se = std::hypot(e[0].standard_error, e[i].standard_error);
                        EXPECT_TRUE(stats::within_z(e[i].mean, se, e[0].mean, 4.0, 1e-5))
                            << microfacet_type_name(type) << " method " << i << " α " << alpha
                            << " θo " << t << " side " << side << ": " << e[i].mean << " vs "
                            << e[0].mean;
                    }
                }
}

// ---------------------------------------------------------------------------------------------
// (e) Reciprocity.

TEST(Dielectric, TransmissionObeysTheEtaSquaredRuleAndReflectionIsReciprocal) {
    const DielectricBsdf b(kEta, MicrofacetDistribution(MicrofacetType::ggx, 0.4f, 0.4f));
    Pcg32 rng(5, 5);
    int checked_t = 0, checked_r = 0;
    for (int k = 0; k < 20000; ++k) {
        const Vec3 wo = sample_uniform_sphere({rng.next_float(), rng.next_float()});
        const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
        if (!s || std::abs(wo.z) < 0.05f || std::abs(s->wi.z) < 0.05f) continue;
        const float fwd = b.eval(wo, s->wi).g, back = b.eval(s->wi, wo).g;
        if (is_transmission(s->flags)) {
            const float n_o = wo.z > 0 ? 1.0f : kEta, n_i = s->wi.z > 0 ? 1.0f : kEta;
            ASSERT_NEAR(fwd / (n_o * n_o), back / (n_i * n_i), 1e-3f * fwd / (n_o * n_o)) << k;
            // and therefore not symmetric: radiance is compressed entering the glass
            ASSERT_GT(std::abs(fwd - back), 0.1f * fwd);
            ++checked_t;
        } else {
            ASSERT_NEAR(fwd, back, 1e-4f * fwd) << k;
            ++checked_r;
        }
    }
    EXPECT_GT(checked_t, 3000);
    EXPECT_GT(checked_r, 500);
}

// ---------------------------------------------------------------------------------------------
// (f) Smooth dielectric.

TEST(Dielectric, SmoothIsAFresnelWeightedDeltaPairObeyingSnell) {
    const DielectricBsdf b(kEta, MicrofacetDistribution(MicrofacetType::ggx, 5e-4f, 5e-4f));
    EXPECT_EQ(b.flags(), kBsdfReflection | kBsdfTransmission | kBsdfSpecular);
    Pcg32 rng(17, 17);
    for (float side : {1.0f, -1.0f})
        for (float t : {0.0f, 20.0f, 40.0f, 60.0f, 80.0f}) {
            const Vec3 w = direction_deg(t, 110);
            const Vec3 wo(w.x, w.y, side * w.z);
            const float etap = side > 0 ? kEta : 1 / kEta;
            const double sin_o = std::sin(t * stats::kPiD / 180);
            const bool tir = sin_o / etap >= 1;
            const double fr = tir ? 1 : fresnel_reference(std::cos(t * stats::kPiD / 180), etap);
            int reflected = 0;
            const int n = 4000;
            for (int k = 0; k < n; ++k) {
                const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
                ASSERT_TRUE(s);
                ASSERT_TRUE(s->specular());
                const double weight = s->f.g * std::abs(s->wi.z) / s->pdf;
                if (s->wi.z * wo.z > 0) {
                    ++reflected;
                    ASSERT_EQ(s->flags, kBsdfReflection | kBsdfSpecular);
                    ASSERT_EQ(s->wi, Vec3(-wo.x, -wo.y, wo.z));
                    ASSERT_NEAR(s->pdf, fr, 1e-5);
                    ASSERT_NEAR(weight, 1.0, 1e-5);
                } else {
                    ASSERT_FALSE(tir);
                    ASSERT_EQ(s->flags, kBsdfTransmission | kBsdfSpecular);
                    ASSERT_EQ(s->eta, etap);
                    ASSERT_NEAR(s->pdf, 1 - fr, 1e-5);
                    ASSERT_NEAR(weight * etap * etap, 1.0, 1e-5); // T/T, radiance 1/η'²
                    // Snell: η' sin θt = sin θo, in the plane of incidence, opposite azimuth.
                    const double sin_t = std::hypot(s->wi.x, s->wi.y);
                    ASSERT_NEAR(etap * sin_t, sin_o, 1e-5);
                    ASSERT_NEAR(length(s->wi), 1.0f, 1e-5f);
                    if (t > 0) {
                        ASSERT_LT(s->wi.x * wo.x + s->wi.y * wo.y, 0.0f);
                    }
                    ASSERT_NEAR(s->wi.x * wo.y - s->wi.y * wo.x, 0.0f, 1e-6f);
                }
                // Deltas: eval and pdf are zero everywhere.
                ASSERT_TRUE(b.eval(wo, s->wi).is_black());
                ASSERT_EQ(b.pdf(wo, s->wi), 0.0f);
            }
            // The reflected fraction is F (binomial, 4σ).
            const double p = double(reflected) / n;
            EXPECT_TRUE(stats::within_z(p, std::sqrt(fr * (1 - fr) / n), fr, 4.0, 1e-9))
                << "θo " << t << " side " << side;
            if (tir) {
                EXPECT_EQ(reflected, n) << "total internal reflection";
            }
        }
}

TEST(Dielectric, TotalInternalReflectionFromInside) {
    const double critical = std::asin(1 / kEta) * 180 / stats::kPiD; // 41.8°
    Pcg32 rng(23, 23);
    for (float t : {float(critical) + 1.0f, 60.0f, 85.0f}) {
        const Vec3 w = direction_deg(t, 10);
        const Vec3 wo(w.x, w.y, -w.z);
        // Smooth: always the mirror, the whole energy.
        const DielectricBsdf smooth(kEta, MicrofacetDistribution(MicrofacetType::ggx, 0, 0));
        for (int k = 0; k < 200; ++k) {
            const auto s = smooth.sample(wo, rng.next_float(), {0.5f, 0.5f});
            ASSERT_TRUE(s);
            ASSERT_EQ(s->flags, kBsdfReflection | kBsdfSpecular);
            ASSERT_NEAR(s->f.g * std::abs(s->wi.z) / s->pdf, 1.0f, 1e-6f);
        }
        // Just below the critical angle some light gets out.
        const Vec3 v = direction_deg(critical - 1, 10);
        EXPECT_LT(fresnel_reference(std::cos((critical - 1) * stats::kPiD / 180), 1 / kEta), 1);
        bool out = false;
        for (int k = 0; k < 200 && !out; ++k)
            out = is_transmission(smooth.sample({v.x, v.y, -v.z}, rng.next_float(), {0, 0})->flags);
        EXPECT_TRUE(out);
    }
    // Rough but nearly smooth, well beyond the critical angle: no microfacet lets light out.
    const DielectricBsdf rough(kEta, MicrofacetDistribution(MicrofacetType::ggx, 0.01f, 0.01f));
    const Vec3 w = direction_deg(70, 10);
    for (int k = 0; k < 2000; ++k) {
        const auto s =
            rough.sample({w.x, w.y, -w.z}, rng.next_float(), {rng.next_float(), rng.next_float()});
        if (s) {
            ASSERT_EQ(s->flags, kBsdfReflection | kBsdfGlossy);
        }
    }
}

// (g)
TEST(Dielectric, RefractObeysSnell) {
    Pcg32 rng(3, 3);
    int tir = 0;
    for (int k = 0; k < 2000; ++k) {
        const Vec3 n = sample_uniform_sphere({rng.next_float(), rng.next_float()});
        Vec3 wo = sample_uniform_sphere({rng.next_float(), rng.next_float()});
        if (dot(wo, n) < 0) wo = -wo;
        const float eta = k % 2 ? 1.5f : 1 / 1.5f;
        const float cos_o = dot(wo, n), sin_o = std::sqrt(std::max(0.0f, 1 - cos_o * cos_o));
        const auto t = refract(wo, n, eta);
        if (sin_o / eta >= 1.0001f) {
            ASSERT_FALSE(t);
            ++tir;
            continue;
        }
        if (sin_o / eta > 0.9999f) continue;
        ASSERT_TRUE(t);
        ASSERT_NEAR(length(*t), 1.0f, 1e-5f);
        ASSERT_LT(dot(*t, n), 0.0f); // on the other side
        const float cos_t = -dot(*t, n), sin_t = std::sqrt(std::max(0.0f, 1 - cos_t * cos_t));
        ASSERT_NEAR(eta * sin_t, sin_o, 2e-5f);
        ASSERT_NEAR(dot(cross(wo, n), *t), 0.0f, 1e-5f); // in the plane of incidence
    }
    EXPECT_GT(tir, 100);
}

TEST(Dielectric, InvalidParametersThrow) {
    const MicrofacetDistribution d(MicrofacetType::ggx, 0.3f, 0.3f);
    EXPECT_THROW(DielectricBsdf(0.0f, d), Error);
    EXPECT_THROW(DielectricBsdf(1.0f, d), Error);
    EXPECT_THROW(DielectricBsdf(NAN, d), Error);
    EXPECT_THROW(DielectricBsdf(1.5f, MicrofacetDistribution(MicrofacetType::ggx, 0.3f, 0.3f,
                                                             VndfMethod::bounded)),
                 Error);
    EXPECT_NO_THROW(DielectricBsdf(1 / 1.5f, d));
}

} // namespace
} // namespace lumis
