// The layered BSDFs (bsdfs/layered.h, coated_diffuse.h, coated_conductor.h): pbrt-v4's
// stochastic coated diffuse and coated conductor.
//   (a) consistency: the mean of sample()'s weight f·|cos θi|/pdf equals the uniform-direction
//       estimate of ∫ eval(wo, wi) |cos θi| dωi, in total and per ring of θi (the histogram of
//       sample()'s directions weighted by its weights against what eval() predicts for each
//       ring), for coated diffuse with smooth and rough coats (the killeroo's two materials),
//       with a scattering medium, and coated conductor; θo ∈ {15°, 65°}, both sides. The two
//       estimators share no code but the interfaces' BSDFs: a dropped cosine, a wrong MIS
//       weight, a missing η'² in the adjoint connection or a wrong Jacobian breaks one only;
//   (b) white furnace: with a white base and the default slab the directional albedo (both
//       estimators) is ≤ 1 within noise for several θo; with a zero-thickness slab (or a
//       non-absorbing medium) and a large maxdepth nothing is lost, and sample()'s weights are
//       exactly 1 for every path that leaves (1/η² in × η² out, F/F per internal reflection),
//       so the albedo is 1 − (the walks cut by maxdepth), < 1e-4 here; eval() gives the same;
//   (c) the closed form of a smooth coat over a Lambertian base (no medium, zero thickness),
//           A(θo) = F(θo) + (1 − F(θo)) ρ (1 − F̄i) / (1 − ρ F̄i),
//       the specular reflection plus the geometric series of internal bounces: light enters with
//       probability 1 − F(θo), is reflected diffusely by the base (ρ) and leaves with probability
//       1 − F̄i, or is reflected back (F̄i) for another bounce. F̄i is the cosine-weighted
//       hemispherical average of the Fresnel reflectance seen from inside, which by étendue
//       conservation is 1 − (1 − F̄o)/η² with F̄o the outside average (Kelemen & Szirmay-Kalos
//       2001, "A microfacet based coupled specular-matte BRDF model with importance sampling";
//       Weidlich & Wilkie 2007, "Arbitrarily layered micro-facet surfaces"; d'Eon 2016, "A
//       Hitchhiker's Guide to Multiple Scattering"). The test computes both averages from its
//       own Fresnel in double and checks that relation too. Catches a missing 1/η², a wrong
//       Fresnel (of the coat or of the test) or a mistake in the walk's bookkeeping;
//   (d) pdf(): pbrt-v4's estimate is an approximation (layered.h) whose integral is not 1, so
//       what is tested is that it is pbrt's: for a smooth coat over Lambert it is deterministic,
//       0.1/(4π) + 0.9 cos θt/π with θt the refracted angle of wi, which integrates to
//       0.1 + 1.8 ∫₀¹ √(1 − (1 − x²)/η²) dx (checked by quadrature); for every case it is
//       ≥ 0.1/(4π) where f > 0, finite, and its integral (Monte Carlo) is in a plausible range;
//   (e) determinism and two-sidedness: eval, pdf and sample are functions of their arguments,
//       and f(−wo, −wi) = f(wo, wi), pdf likewise, sample(−wo) the mirror of sample(wo); f = 0
//       across the surface; sample() says pdf_is_proportional; flags().
//   (f) an analog random walk in the slab, written in the test from the interfaces' own sample(),
//       agrees with sample()'s albedo for rough coats over Lambert and over a conductor;
//   (g) pbrt-v4's exit weight (LayeredExitWeight::pbrt_v4) is brighter than the consistent one
//       only where the coat is rough.
// No chi-square of sample() against pdf(): pdf() is not sample()'s density (layered.h), so such
// a test would fail for a correct implementation. (a)'s rings play its role: they compare where
// sample()'s weight goes against what eval() predicts there.
//
// Significance: no chi-square test in this file (k = 0). The z-tests use 4.5 standard errors of
// the difference of the two estimates (about 400 comparisons here, each failing with
// probability 7e-6 when correct: 0.3 % for the file); fixed seeds.
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/coated_diffuse.h"
#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

constexpr float kEta = 1.5f;
constexpr double kZ = 4.5;

DielectricBsdf coat(float alpha) {
    return DielectricBsdf(kEta, MicrofacetDistribution(MicrofacetType::ggx, alpha, alpha));
}

// Copper's η and k at R, G, B (roughly), relative to the coat as pbrt-v4 takes them.
ConductorBsdf copper_under_coat(float alpha) {
    return ConductorBsdf(MicrofacetDistribution(MicrofacetType::ggx, alpha, alpha),
                         Spectrum(0.27f, 0.68f, 1.22f) / kEta,
                         Spectrum(3.61f, 2.62f, 2.29f) / kEta);
}

struct Case {
    const char* name;
    std::function<std::shared_ptr<const Bsdf>()> make;
};

LayerParams medium(Spectrum albedo, float g, float thickness) {
    LayerParams p;
    p.albedo = albedo;
    p.g = g;
    p.thickness = thickness;
    return p;
}

template <typename B>
std::shared_ptr<const Bsdf> share(B b) {
    return std::make_shared<B>(std::move(b));
}

const std::vector<Case>& cases() {
    static const std::vector<Case> c = {
        {"diffuse_smooth",
         [] { return share(make_coated_diffuse(coat(0), Spectrum(0.4f, 0.5f, 0.4f))); }},
        {"diffuse_killeroo_0025",
         [] {
             return share(
                 make_coated_diffuse(coat(roughness_to_alpha(0.025f)), Spectrum(0.4f, 0.2f, 0.2f)));
         }},
        {"diffuse_killeroo_015",
         [] {
             return share(
                 make_coated_diffuse(coat(roughness_to_alpha(0.15f)), Spectrum(0.4f, 0.5f, 0.4f)));
         }},
        {"diffuse_smooth_medium",
         [] {
             return share(make_coated_diffuse(coat(0), Spectrum(0.6f),
                                              medium(Spectrum(0.8f, 0.6f, 0.4f), 0.5f, 0.3f)));
         }},
        {"diffuse_rough_medium",
         [] {
             return share(make_coated_diffuse(coat(0.3f), Spectrum(0.6f),
                                              medium(Spectrum(0.9f), -0.3f, 0.2f)));
         }},
        {"conductor_rough",
         [] { return share(make_coated_conductor(coat(0.2f), copper_under_coat(0.3f))); }},
        {"conductor_smooth_coat",
         [] { return share(make_coated_conductor(coat(0), copper_under_coat(0.25f))); }},
    };
    return c;
}

Vec3 direction_deg(double theta_deg, double phi_deg, float side) {
    const double t = theta_deg * stats::kPiD / 180, p = phi_deg * stats::kPiD / 180;
    return {float(std::sin(t) * std::cos(p)), float(std::sin(t) * std::sin(p)),
            side * float(std::cos(t))};
}

// Rings of equal solid angle in |cos θi| on wo's side.
constexpr int kRings = 6;
int ring_of(Vec3 wi) { return std::min(kRings - 1, int((1.0f - std::abs(wi.z)) * kRings)); }

// Per channel (3) and per ring (kRings) plus the total (index kRings): Σ estimates.
struct Tally {
    stats::RunningStats s[3][kRings + 1];
    void add(Spectrum v, int ring) {
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r <= kRings; ++r)
                s[c][r].add(r == kRings || r == ring ? double(v[c]) : 0.0);
    }
};

// sample()'s weights; the coat's own specular reflection (a delta eval() cannot see) left out
// unless `with_specular`.
Tally sample_tally(const Bsdf& b, Vec3 wo, int n, uint64_t seed, bool with_specular) {
    Tally t;
    Pcg32 rng(mix_bits(seed), seed);
    for (int k = 0; k < n; ++k) {
        const float ul = rng.next_float();
        const Vec2 u(rng.next_float(), rng.next_float());
        const auto s = b.sample(wo, ul, u);
        if (!s || (s->specular() && !with_specular)) {
            t.add(Spectrum(0), 0);
            continue;
        }
        t.add(s->f * (std::abs(s->wi.z) / s->pdf), ring_of(s->wi));
    }
    return t;
}

// eval()·|cos θi| / (1/2π) with wi uniform on wo's hemisphere.
Tally eval_tally(const Bsdf& b, Vec3 wo, int n, uint64_t seed) {
    Tally t;
    Pcg32 rng(mix_bits(seed), seed + 1);
    for (int k = 0; k < n; ++k) {
        Vec3 wi = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
        if (wo.z < 0) wi.z = -wi.z;
        t.add(b.eval(wo, wi) * (std::abs(wi.z) / uniform_hemisphere_pdf()), ring_of(wi));
    }
    return t;
}

::testing::AssertionResult agree(const stats::RunningStats& a, const stats::RunningStats& b) {
    const double se = std::hypot(a.standard_error(), b.standard_error());
    return stats::within_z(a.mean(), se, b.mean(), kZ, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// (a)

struct ConsistencyParam {
    int c;
    float theta_o, side;
};

std::vector<ConsistencyParam> consistency_params() {
    std::vector<ConsistencyParam> p;
    for (int c = 0; c < int(cases().size()); ++c)
        for (float t : {15.0f, 65.0f})
            for (float side : {1.0f, -1.0f}) p.push_back({c, t, side});
    return p;
}

class LayeredConsistency : public ::testing::TestWithParam<int> {};

TEST_P(LayeredConsistency, SampleWeightsMatchEvalIntegralPerRing) {
    const ConsistencyParam p = consistency_params()[GetParam()];
    const auto b = cases()[p.c].make();
    const Vec3 wo = direction_deg(p.theta_o, 20, p.side);
    const Tally ts = sample_tally(*b, wo, 60000, 100 + GetParam(), false);
    const Tally te = eval_tally(*b, wo, 60000, 500 + GetParam());
    EXPECT_GT(te.s[1][kRings].mean(), 0.01) << "nothing to compare";
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r <= kRings; ++r)
            EXPECT_TRUE(agree(ts.s[c][r], te.s[c][r]))
                << b->describe() << "\nchannel " << c << (r == kRings ? " total" : " ring ")
                << (r == kRings ? "" : std::to_string(r)) << ": sample() against eval()";
}

INSTANTIATE_TEST_SUITE_P(Layered, LayeredConsistency,
                         ::testing::Range(0, int(consistency_params().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                             const ConsistencyParam p = consistency_params()[info.param];
                             return fmt::format("{}_t{}_{}", cases()[p.c].name, int(p.theta_o),
                                                p.side > 0 ? "front" : "back");
                         });

// pbrt-v4's exit weight (LayeredExitWeight::pbrt_v4) is the one departure from (a): eval() then
// exceeds the true f where the coat is rough, and matches the consistent weight exactly where
// the coat is smooth (no MIS there). Paired estimates (the same wi, the same walks) make the
// difference precise; its size is what pbrt-v4 renders brighter than sample() would.
TEST(LayeredExitWeight, PbrtV4sWeightIsBrighterOnlyWhereTheCoatIsRough) {
    const auto pair = [](float alpha, Spectrum reflectance) {
        LayerParams pbrt;
        pbrt.exit_weight = LayeredExitWeight::pbrt_v4;
        const Vec3 wo = direction_deg(15, 20, 1);
        const Tally c = eval_tally(make_coated_diffuse(coat(alpha), reflectance), wo, 60000, 7);
        const Tally p =
            eval_tally(make_coated_diffuse(coat(alpha), reflectance, pbrt), wo, 60000, 7);
        return p.s[1][kRings].mean() / c.s[1][kRings].mean();
    };
    EXPECT_EQ(pair(0, Spectrum(0.4f, 0.5f, 0.4f)), 1.0);
    const double rough = pair(roughness_to_alpha(0.15f), Spectrum(0.4f, 0.5f, 0.4f));
    std::printf("pbrt-v4 / consistent directional albedo, coat roughness 0.15: %.4f\n", rough);
    EXPECT_GT(rough, 1.03);
    EXPECT_LT(rough, 1.15);
    EXPECT_EQ(layered_exit_weight_from_name("pbrt-v4"), LayeredExitWeight::pbrt_v4);
    EXPECT_EQ(layered_exit_weight_from_name("consistent"), LayeredExitWeight::consistent);
    EXPECT_THROW(layered_exit_weight_from_name("pbrt"), Error);
}

// An independent estimate: the analog random walk in the slab, written here from the interfaces'
// own sample() (both lobes, each with its Fresnel choice) and Tr = exp(−thickness/|cos θ|) per
// crossing: enter or reflect at the coat, bounce off the base, leave or reflect back at the coat,
// until the walk leaves (or 200 events). Its mean weight is the directional albedo
// ∫ f |cos θi| dωi, which sample()'s weights (max depth raised to 200 so that neither walk is
// cut) must match — the check of the layered walk's bookkeeping that (a) cannot make, since
// there eval() and sample() share it. Rough coats (the killeroo's and a conductor's), θo ∈ {0°,
// 45°, 70°}; 4.5 standard errors (the file's kZ).
Spectrum analog_walk(const DielectricBsdf& top, const Bsdf& bottom, float thickness, Vec3 wo,
                     Pcg32& rng) {
    const auto next = [&rng] { return std::min(rng.next_float(), 0x1.fffffep-1f); };
    auto s = top.sample(wo, next(), {next(), next()});
    if (!s) return {};
    Spectrum beta = s->f * (std::abs(s->wi.z) / s->pdf);
    if (s->wi.z > 0) return beta; // reflected by the coat
    Vec3 w = s->wi;
    for (int event = 0; event < 200; ++event) {
        beta *= std::exp(-thickness / std::abs(w.z));
        const auto b = bottom.sample(-w, next(), {next(), next()});
        if (!b || b->wi.z <= 0) return {};
        beta *= b->f * (std::abs(b->wi.z) / b->pdf);
        w = b->wi;
        beta *= std::exp(-thickness / std::abs(w.z));
        const auto t = top.sample(-w, next(), {next(), next()});
        if (!t) return {};
        beta *= t->f * (std::abs(t->wi.z) / t->pdf);
        if (t->wi.z > 0) return beta; // out through the coat
        w = t->wi;
    }
    return {};
}

TEST(LayeredAnalogWalk, AlbedoMatchesABruteForceWalkInTheSlab) {
    LayerParams deep;
    deep.max_depth = 200;
    const DielectricBsdf rough_coat = coat(roughness_to_alpha(0.15f));
    const Lambert base(Spectrum(0.4f, 0.5f, 0.4f));
    const ConductorBsdf copper = copper_under_coat(0.3f);
    struct Pair {
        const char* name;
        const Bsdf& bottom;
        std::shared_ptr<const Bsdf> layered;
    } pairs[] = {
        {"coated diffuse", base,
         share(make_coated_diffuse(rough_coat, Spectrum(0.4f, 0.5f, 0.4f), deep))},
        {"coated conductor", copper, share(make_coated_conductor(coat(0.2f), copper, deep))},
    };
    const DielectricBsdf coats[] = {rough_coat, coat(0.2f)};
    for (int k = 0; k < 2; ++k)
        for (double theta : {0.0, 45.0, 70.0}) {
            const Vec3 wo = direction_deg(theta, 30, 1);
            const Tally layered = sample_tally(*pairs[k].layered, wo, 200000, 40 + k, true);
            stats::RunningStats analog[3];
            Pcg32 rng(mix_bits(uint64_t(90 + k)), uint64_t(theta));
            for (int n = 0; n < 200000; ++n) {
                const Spectrum a = analog_walk(coats[k], pairs[k].bottom, deep.thickness, wo, rng);
                for (int c = 0; c < 3; ++c) analog[c].add(a[c]);
            }
            for (int c = 0; c < 3; ++c)
                EXPECT_TRUE(agree(layered.s[c][kRings], analog[c]))
                    << pairs[k].name << " at θo " << theta << "°, channel " << c;
        }
}

// The same brute force in a slab that scatters: the walk flies exponential distances (σt = 1, z
// from the base at 0 to the coat at the thickness), scatters with the albedo by Henyey–Greenstein
// (sampled here by its own inverse cdf, cos θ = (1 + g² − ((1 − g²)/(1 − g + 2gξ))²)/(2g), θ
// from the direction of flight), and meets the base or the coat where its flight crosses them.
Vec3 henyey_greenstein_turn(Vec3 d, float g, float u1, float u2) {
    const float s = (1 - g * g) / (1 - g + 2 * g * u1);
    const float cos_t = std::abs(g) < 1e-4f ? 1 - 2 * u1 : (1 + g * g - s * s) / (2 * g);
    const float sin_t = std::sqrt(std::max(0.0f, 1 - cos_t * cos_t)), phi = 2 * kPi * u2;
    const Frame f(d);
    return f.to_world({sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t});
}

Spectrum analog_walk_in_medium(const DielectricBsdf& top, const Bsdf& bottom,
                               const LayerParams& slab, Vec3 wo, Pcg32& rng) {
    const auto next = [&rng] { return std::min(rng.next_float(), 0x1.fffffep-1f); };
    auto s = top.sample(wo, next(), {next(), next()});
    if (!s) return {};
    Spectrum beta = s->f * (std::abs(s->wi.z) / s->pdf);
    if (s->wi.z > 0) return beta; // reflected by the coat
    Vec3 w = s->wi;
    double z = slab.thickness;
    for (int event = 0; event < 400; ++event) {
        z += -std::log(1 - double(next())) * w.z;
        if (z > 0 && z < slab.thickness) { // scattered inside the slab
            beta *= slab.albedo;
            w = henyey_greenstein_turn(w, slab.g, next(), next());
            continue;
        }
        const bool at_base = z <= 0;
        const auto b =
            (at_base ? static_cast<const Bsdf&>(bottom) : top).sample(-w, next(), {next(), next()});
        if (!b) return {};
        beta *= b->f * (std::abs(b->wi.z) / b->pdf);
        if (!at_base && b->wi.z > 0) return beta; // out through the coat
        if (at_base && b->wi.z <= 0) return {};
        w = b->wi;
        z = at_base ? 0.0 : double(slab.thickness);
    }
    return {};
}

TEST(LayeredAnalogWalk, AlbedoMatchesABruteForceWalkInAScatteringSlab) {
    struct Slab {
        const char* name;
        float coat_alpha;
        LayerParams params;
    } slabs[] = {
        {"smooth coat, forward scattering", 0, medium(Spectrum(0.8f, 0.6f, 0.4f), 0.5f, 0.3f)},
        {"rough coat, backward scattering", 0.3f, medium(Spectrum(0.9f), -0.3f, 0.2f)}};
    const Lambert base(Spectrum(0.6f));
    for (int k = 0; k < 2; ++k) {
        LayerParams deep = slabs[k].params;
        deep.max_depth = 400;
        const auto layered =
            share(make_coated_diffuse(coat(slabs[k].coat_alpha), Spectrum(0.6f), deep));
        for (double theta : {0.0, 60.0}) {
            const Vec3 wo = direction_deg(theta, 30, 1);
            const Tally t = sample_tally(*layered, wo, 200000, 60 + k, true);
            stats::RunningStats analog[3];
            Pcg32 rng(mix_bits(uint64_t(70 + k)), uint64_t(theta));
            for (int n = 0; n < 200000; ++n) {
                const Spectrum a =
                    analog_walk_in_medium(coat(slabs[k].coat_alpha), base, deep, wo, rng);
                for (int c = 0; c < 3; ++c) analog[c].add(a[c]);
            }
            for (int c = 0; c < 3; ++c)
                EXPECT_TRUE(agree(t.s[c][kRings], analog[c]))
                    << slabs[k].name << " at θo " << theta << "°, channel " << c << ": "
                    << analog[c].mean();
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Fresnel and the closed form, in double, independent of lumis' fresnel.cpp.

// Unpolarized reflectance for light meeting the interface at cos θ from the side whose relative
// index (far side over this side) is n.
double fresnel_ref(double cos_t, double n) {
    const double s2 = (1 - cos_t * cos_t) / (n * n);
    if (s2 >= 1) return 1;
    const double ct = std::sqrt(1 - s2);
    const double rs = (cos_t - n * ct) / (cos_t + n * ct), rp = (n * cos_t - ct) / (n * cos_t + ct);
    return 0.5 * (rs * rs + rp * rp);
}

// Cosine-weighted hemispherical average ∫ F(θ) 2 cos θ sin θ dθ = ∫₀¹ F(√x) dx (x = cos² θ),
// midpoint rule on a fine grid (F is smooth but for the kink at the critical angle).
double cosine_average(double n) {
    const int steps = 200000;
    double sum = 0;
    for (int i = 0; i < steps; ++i) sum += fresnel_ref(std::sqrt((i + 0.5) / steps), n);
    return sum / steps;
}

double internal_average() { return cosine_average(1.0 / kEta); }

TEST(LayeredClosedForm, InternalFresnelAverageObeysEtendue) {
    const double fo = cosine_average(kEta), fi = internal_average();
    EXPECT_NEAR(1 - fi, (1 - fo) / (kEta * kEta), 1e-5) << "F̄o " << fo << " F̄i " << fi;
}

LayerParams lossless(int max_depth) {
    LayerParams p;
    p.thickness = 0;
    p.max_depth = max_depth;
    return p;
}

// (c)
TEST(LayeredClosedForm, SmoothCoatOverLambertMatchesTheGeometricSeries) {
    const double fi = internal_average();
    for (float rho : {0.3f, 0.8f})
        for (double theta : {10.0, 50.0, 80.0}) {
            const auto b = make_coated_diffuse(coat(0), Spectrum(rho), lossless(100));
            const Vec3 wo = direction_deg(theta, 40, 1);
            const double f0 = fresnel_ref(wo.z, kEta);
            const double diffuse = (1 - f0) * rho * (1 - fi) / (1 - rho * fi);
            const uint64_t seed = uint64_t(rho * 10 + theta);
            const Tally ts = sample_tally(b, wo, 100000, seed, true);
            const Tally te = eval_tally(b, wo, 100000, seed);
            EXPECT_TRUE(stats::within_z(ts.s[0][kRings].mean(), ts.s[0][kRings].standard_error(),
                                        f0 + diffuse, kZ, 1e-5))
                << "sample(), ρ " << rho << " θo " << theta;
            EXPECT_TRUE(stats::within_z(te.s[0][kRings].mean(), te.s[0][kRings].standard_error(),
                                        diffuse, kZ, 1e-5))
                << "eval(), ρ " << rho << " θo " << theta;
        }
}

// An index-matched coat (η = 1.0001: Fresnel 3e-9) over a Lambertian base, in a slab of optical
// thickness τ that only absorbs: light crosses the slab down along wo and up along a
// cosine-distributed direction, so the albedo is Beer–Lambert's closed form
//   A(μo) = ρ e^(−τ/μo) ∫ 2μ e^(−τ/μ) dμ = ρ e^(−τ/μo) · 2 E₃(τ),
//   E₃(τ) = ½ (e^(−τ) (1 − τ) + τ² E₁(τ)),  E₁(τ) = −Ei(−τ).
// At pbrt-v4's default thickness (0.01) the slab's attenuation is a fraction of a percent, so only
// a thick slab shows whether the transmittance has σt = 1. 4.5σ, fixed seeds.
TEST(LayeredClosedForm, AnIndexMatchedCoatAttenuatesAsBeerLambert) {
    const DielectricBsdf matched(1.0001f, MicrofacetDistribution(MicrofacetType::ggx, 0, 0));
    for (const float tau : {0.25f, 1.0f}) {
        LayerParams slab;
        slab.thickness = tau;
        const double e1 = -std::expint(-double(tau));
        const double e3 = 0.5 * (std::exp(-double(tau)) * (1 - tau) + double(tau) * tau * e1);
        for (const double theta : {0.0, 60.0}) {
            const auto b = make_coated_diffuse(matched, Spectrum(0.8f), slab);
            const Vec3 wo = direction_deg(theta, 20, 1);
            const double expected = 0.8 * std::exp(-tau / double(wo.z)) * 2 * e3;
            const Tally t = sample_tally(b, wo, 100000, uint64_t(7 + theta + 10 * tau), true);
            EXPECT_TRUE(stats::within_z(t.s[0][kRings].mean(), t.s[0][kRings].standard_error(),
                                        expected, kZ, 1e-5))
                << "τ " << tau << " θo " << theta << ": " << t.s[0][kRings].mean() << " vs "
                << expected;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// (b)

TEST(LayeredFurnace, WhiteBaseReflectsAtMostEverything) {
    for (float alpha : {0.0f, roughness_to_alpha(0.025f), 0.3f})
        for (double theta : {5.0, 45.0, 75.0}) {
            const auto b = make_coated_diffuse(coat(alpha), Spectrum(1.0f));
            const Vec3 wo = direction_deg(theta, 10, 1);
            const uint64_t seed = uint64_t(theta + 1000 * alpha);
            const auto& s = sample_tally(b, wo, 40000, seed, true).s[0][kRings];
            // eval() misses the smooth coat's delta reflection F(θo): add it.
            const double spec = alpha == 0 ? fresnel_ref(wo.z, kEta) : 0.0;
            const auto& e = eval_tally(b, wo, 40000, seed).s[0][kRings];
            EXPECT_LE(s.mean(), 1 + kZ * s.standard_error()) << b.describe() << " θo " << theta;
            EXPECT_LE(e.mean() + spec, 1 + kZ * e.standard_error())
                << b.describe() << " θo " << theta;
            // And the default slab (thickness 0.01, absorbing) does lose a little.
            EXPECT_LT(s.mean(), 0.999) << b.describe() << " θo " << theta;
        }
}

TEST(LayeredFurnace, NothingIsLostWithoutAbsorption) {
    LayerParams scattering = medium(Spectrum(1.0f), 0.3f, 0.5f);
    scattering.max_depth = 300;
    for (const LayerParams& p : {lossless(100), scattering})
        for (double theta : {20.0, 70.0}) {
            const auto b = make_coated_diffuse(coat(0), Spectrum(1.0f), p);
            const Vec3 wo = direction_deg(theta, 70, -1);
            const auto& s = sample_tally(b, wo, 20000, 7, true).s[0][kRings];
            EXPECT_NEAR(s.mean(), 1.0, 1e-4) << b.describe() << " θo " << theta;
            const auto& e = eval_tally(b, wo, 40000, 8).s[0][kRings];
            EXPECT_TRUE(stats::within_z(e.mean(), e.standard_error(),
                                        1 - fresnel_ref(std::abs(wo.z), kEta), kZ))
                << b.describe() << " θo " << theta;
        }
}

// ---------------------------------------------------------------------------------------------
// (d)

double refracted_cos(double cos_i) { return std::sqrt(1 - (1 - cos_i * cos_i) / (kEta * kEta)); }

TEST(LayeredPdf, SmoothCoatOverLambertIsPbrtsClosedForm) {
    const auto b = make_coated_diffuse(coat(0), Spectrum(0.5f));
    const double uniform = 0.1 / (4 * stats::kPiD);
    for (double to : {0.0, 40.0, 80.0})
        for (double ti = 1; ti < 180; ti += 7.5) {
            const Vec3 wo = direction_deg(to, 0, 1), wi = direction_deg(ti, 100, 1);
            const double expected =
                uniform + (wi.z > 0 ? 0.9 * refracted_cos(wi.z) / stats::kPiD : 0.0);
            EXPECT_NEAR(b.pdf(wo, wi), expected, 1e-5 * expected) << to << " " << ti;
            EXPECT_NEAR(b.pdf(-wo, -wi), expected, 1e-5 * expected) << to << " " << ti;
        }
    // ∫ pdf = 0.1 + 0.9 · 2 ∫₀¹ cos θt(x) dx, x = cos θi.
    double trt = 0;
    const int steps = 100000;
    for (int i = 0; i < steps; ++i) trt += 2 * refracted_cos((i + 0.5) / steps) / steps;
    const Vec3 wo = direction_deg(30, 0, 1);
    EXPECT_NEAR(stats::pdf_integral_sphere([&](Vec3 wi) { return b.pdf(wo, wi); }), 0.1 + 0.9 * trt,
                1e-4);
}

TEST(LayeredPdf, PositiveWhereFIsAndIntegrable) {
    for (const Case& c : cases()) {
        const auto b = c.make();
        Pcg32 rng(mix_bits(31), 3);
        stats::RunningStats integral;
        for (int k = 0; k < 20000; ++k) {
            const Vec3 wo = direction_deg(50, 0, 1);
            const Vec3 wi = sample_uniform_sphere({rng.next_float(), rng.next_float()});
            const float p = b->pdf(wo, wi);
            ASSERT_TRUE(std::isfinite(p)) << c.name;
            ASSERT_GE(p, 0.1f * kInv4Pi * (1 - 1e-6f)) << c.name;
            integral.add(p / uniform_sphere_pdf());
        }
        // pbrt-v4's estimate: the coat's reflection (≈ 1 where rough) plus one
        // transmit-reflect-transmit term (≈ 1.8 through a smooth coat), mixed 0.9 : 0.1.
        EXPECT_GT(integral.mean(), 1.0) << c.name;
        EXPECT_LT(integral.mean(), 3.0) << c.name;
    }
}

// ---------------------------------------------------------------------------------------------
// (e)

TEST(LayeredDeterminism, FunctionsOfTheirArgumentsAndTwoSided) {
    for (const Case& c : cases()) {
        const auto b = c.make();
        Pcg32 rng(mix_bits(77), 7);
        for (int k = 0; k < 300; ++k) {
            const Vec3 wo = sample_uniform_sphere({rng.next_float(), rng.next_float()});
            Vec3 wi = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
            if (wo.z < 0) wi.z = -wi.z;
            const Spectrum f = b->eval(wo, wi);
            ASSERT_EQ(f, b->eval(wo, wi)) << c.name;
            ASSERT_EQ(f, b->eval(-wo, -wi)) << c.name;
            ASSERT_EQ(b->pdf(wo, wi), b->pdf(wo, wi)) << c.name;
            ASSERT_EQ(b->pdf(wo, wi), b->pdf(-wo, -wi)) << c.name;
            ASSERT_TRUE(b->eval(wo, -wi).is_black()) << c.name << ": light through the base";
            const float ul = rng.next_float();
            const Vec2 u(rng.next_float(), rng.next_float());
            const auto s1 = b->sample(wo, ul, u), s2 = b->sample(wo, ul, u);
            const auto sm = b->sample(-wo, ul, u);
            ASSERT_EQ(s1.has_value(), s2.has_value()) << c.name;
            ASSERT_EQ(s1.has_value(), sm.has_value()) << c.name;
            if (!s1) continue;
            ASSERT_EQ(s1->wi, s2->wi) << c.name;
            ASSERT_EQ(s1->f, s2->f) << c.name;
            ASSERT_EQ(s1->pdf, s2->pdf) << c.name;
            ASSERT_EQ(sm->wi, -s1->wi) << c.name;
            ASSERT_EQ(sm->f, s1->f) << c.name;
            ASSERT_EQ(sm->pdf, s1->pdf) << c.name;
            ASSERT_TRUE(s1->pdf_is_proportional) << c.name;
            ASSERT_GT(s1->wi.z * wo.z, 0) << c.name << ": sampled through the base";
            ASSERT_TRUE(s1->f.is_finite() && s1->pdf > 0) << c.name;
        }
    }
}

// Reciprocity in expectation: eval() is a random estimate, but its mean, the slab's BSDF, obeys
// f(wo, wi) = f(wi, wo) (the medium above both is the same). The BSDF is isotropic, so turning
// both directions about the normal leaves the mean alone and changes the walks' seeds: the mean
// of many turned evaluations estimates f with a standard error. 4.5 σ of the difference.
TEST(LayeredReciprocity, EvalIsReciprocalInExpectation) {
    constexpr int kTurns = 20000;
    const auto mean_eval = [](const Bsdf& b, Vec3 wo, Vec3 wi) {
        return stats::mean_and_stderr(kTurns, [&](int64_t k) {
            const float a = 2 * kPi * (float(k) + 0.5f) / kTurns, c = std::cos(a), s = std::sin(a);
            const auto turn = [&](Vec3 w) {
                return Vec3(c * w.x - s * w.y, s * w.x + c * w.y, w.z);
            };
            return double(b.eval(turn(wo), turn(wi)).g);
        });
    };
    for (const Case& c : cases())
        for (const auto& [to, ti] : {std::pair{20.0, 60.0}, std::pair{75.0, 10.0}}) {
            const auto b = c.make();
            const Vec3 wo = direction_deg(to, 0, 1), wi = direction_deg(ti, 130, 1);
            const auto fwd = mean_eval(*b, wo, wi), back = mean_eval(*b, wi, wo);
            const double se = std::hypot(fwd.standard_error, back.standard_error);
            EXPECT_TRUE(stats::within_z(fwd.mean, se, back.mean, kZ, 1e-6))
                << c.name << " θo " << to << " θi " << ti << ": " << fwd.mean << " ± "
                << fwd.standard_error << " against " << back.mean << " ± " << back.standard_error;
        }
}

TEST(LayeredFlags, AsTheInterfacesAre) {
    const uint8_t refl = kBsdfReflection;
    EXPECT_EQ(make_coated_diffuse(coat(0), Spectrum(0.5f)).flags(),
              refl | kBsdfSpecular | kBsdfDiffuse);
    EXPECT_EQ(make_coated_diffuse(coat(0.2f), Spectrum(0.5f)).flags(),
              refl | kBsdfGlossy | kBsdfDiffuse);
    EXPECT_EQ(make_coated_conductor(coat(0.2f), copper_under_coat(0.3f)).flags(),
              refl | kBsdfGlossy);
    EXPECT_EQ(make_coated_conductor(coat(0), copper_under_coat(0)).flags(), refl | kBsdfSpecular);
    EXPECT_EQ(make_coated_conductor(coat(0), copper_under_coat(0), medium(Spectrum(0.5f), 0, 0.1f))
                  .flags(),
              refl | kBsdfSpecular | kBsdfDiffuse);
    const std::string d = make_coated_diffuse(coat(0.2f), Spectrum(0.5f)).describe();
    EXPECT_NE(d.find("layered(top dielectric"), std::string::npos) << d;
    EXPECT_NE(d.find("bottom lambert"), std::string::npos) << d;
    EXPECT_THROW(make_coated_diffuse(coat(0), Spectrum(0.5f), medium(Spectrum(0.5f), 1.0f, 0.1f)),
                 Error);
}

} // namespace
} // namespace lumis
