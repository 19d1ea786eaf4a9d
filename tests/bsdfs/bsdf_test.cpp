// BSDFs (bsdfs/): Lambert, modified Phong and their mixture, each at several outgoing
// directions, against the conventions of bsdfs/bsdf.h:
//   (a) sample() draws wi with density pdf() — chi-square over the sphere of directions, draws
//       the BSDF rejects (below the horizon) in the harness's lost cell;
//   (b) sample() returns exactly eval() and pdf() at the direction it drew;
//   (c) ∫ pdf dω = 1 − P(lost), with P(lost) measured by sampling (exactly 1 for Phong at
//       normal incidence, whose lobe is the normal's);
//   (d) energy: ∫ f cos θi dωi (the directional albedo) matches the closed forms — ρ for
//       Lambert, ρs for Phong at normal incidence — never exceeds them, and f·cos/pdf is an
//       unbiased estimator of it;
//   (e) reciprocity, f(wo, wi) = f(wi, wo);
//   (f) invalid parameters throw lumis::Error;
//   (g) sharp Phong lobes (n = 80 000 and 100 000, where cosⁿα amplifies an error of cos α
//       n-fold): pdf() and eval() against a long-double reference to 1e-4, and the albedo at
//       normal incidence estimated with a density independent of Phong::pdf.
//
// Significance: kChi2Tests chi-square tests (the Chi2 cases below), each at
// α = sidak_alpha(0.01, kChi2Tests), fixed seeds (lumis/sampling/stats/chi2.h).
#include <cctype>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/mixture.h"
#include "lumis/bsdfs/phong.h"
#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

const float kThetaO[] = {0.0f, 30.0f, 45.0f, 60.0f, 80.0f, 85.0f};
const float kPhongExponents[] = {1.0f, 10.0f, 50.0f, 300.0f, 2000.0f};
// Sharp lobes: the built-in scenes use n = 80 000; 100 000 is beyond it.
const float kSharpExponents[] = {80000.0f, 100000.0f};

struct Case {
    std::string name;
    std::shared_ptr<const Bsdf> bsdf;
    float theta_o_deg, phi_o_deg;
    float phong_exponent = 0;                // 0: no Phong lobe to align the grid with
    double closed_form_albedo_normal = 0;    // albedo at θo = 0, an upper bound at every θo
    bool albedo_exact_at_all_angles = false; // Lambert: ρ at every θo
};

Vec3 direction_deg(float theta_deg, float phi_deg) {
    const double t = theta_deg * stats::kPiD / 180, p = phi_deg * stats::kPiD / 180;
    return {float(std::sin(t) * std::cos(p)), float(std::sin(t) * std::sin(p)), float(std::cos(t))};
}

Vec3 mirror(Vec3 wo) { return {-wo.x, -wo.y, wo.z}; }

// Lambert ×6 θo, Phong 5 exponents ×6 θo, mixture ×6 θo, sharp Phong 2 exponents ×6 θo (last,
// so that the earlier cases keep their φo and seeds); φo varies from case to case.
std::vector<Case> all_cases() {
    std::vector<Case> cases;
    int k = 0;
    auto phi_for = [&k] { return std::fmod(37.0f + 71.0f * float(k++), 360.0f); };
    const auto lambert = std::make_shared<Lambert>(Spectrum(0.5f));
    for (float t : kThetaO) {
        const float phi = phi_for();
        cases.push_back({fmt::format("lambert_t{}_p{}", t, phi), lambert, t, phi, 0, 0.5, true});
    }
    for (float n : kPhongExponents) {
        const auto phong = std::make_shared<Phong>(Spectrum(0.8f), n);
        for (float t : kThetaO) {
            const float phi = phi_for();
            cases.push_back({fmt::format("phong{}_t{}_p{}", n, t, phi), phong, t, phi, n, 0.8});
        }
    }
    const auto mixture = std::make_shared<MixtureBsdf>(
        std::make_shared<Lambert>(Spectrum(0.3f)), std::make_shared<Phong>(Spectrum(0.5f), 20.0f));
    for (float t : kThetaO) {
        const float phi = phi_for();
        cases.push_back({fmt::format("mixture_t{}_p{}", t, phi), mixture, t, phi, 0, 0.3 + 0.5});
    }
    for (float n : kSharpExponents) {
        const auto phong = std::make_shared<Phong>(Spectrum(0.8f), n);
        for (float t : kThetaO) {
            const float phi = phi_for();
            cases.push_back({fmt::format("phong{}_t{}_p{}", n, t, phi), phong, t, phi, n, 0.8});
        }
    }
    return cases;
}

const int kChi2Tests = int(all_cases().size()); // 54
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

// The grid: the whole sphere around the normal for broad lobes; for Phong lobes with n ≥ 50
// (width ~1/√n, below a 4.5° cell) a cap around the mirror direction that holds all but 1e-6 of
// the lobe, so that 40 rings resolve it.
stats::SphereGrid grid_for(const Case& c) {
    stats::SphereGrid g;
    if (c.phong_exponent >= 50) {
        const Vec3 wo = direction_deg(c.theta_o_deg, c.phi_o_deg);
        g.frame = Frame(mirror(wo));
        g.theta_max = std::acos(std::pow(1e-6, 1.0 / (c.phong_exponent + 1.0)));
    }
    return g;
}

class BsdfCase : public ::testing::TestWithParam<int> {
  protected:
    const Case& c() const {
        static const std::vector<Case> cases = all_cases();
        return cases[GetParam()];
    }
    Vec3 wo() const { return direction_deg(c().theta_o_deg, c().phi_o_deg); }
};

std::string case_name(const ::testing::TestParamInfo<int>& info) {
    std::string s = all_cases()[info.param].name;
    for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return s;
}

// (a) chi-square of sample() against pdf().
TEST_P(BsdfCase, Chi2SampleMatchesPdf) {
    const Bsdf& bsdf = *c().bsdf;
    const Vec3 wo = this->wo();
    stats::SphereChi2Config cfg;
    static_cast<stats::SphereGrid&>(cfg) = grid_for(c());
    cfg.samples = 500'000;
    cfg.seed = 1000 + GetParam();
    // No normalization slack: pdf() takes 1 − cos α without cancellation (bsdfs/phong.h), so the
    // float rounding of wo and wi is no longer amplified n-fold, even at n = 100 000.
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float ue) -> std::optional<Vec3> {
            const auto s = bsdf.sample(wo, ue, u);
            return s ? std::optional<Vec3>(s->wi) : std::nullopt;
        },
        [&](Vec3 wi) { return bsdf.pdf(wo, wi); }, cfg);
    EXPECT_GT(r.p_value, kAlpha) << bsdf.describe() << "\n" << r.message;
    EXPECT_EQ(r.non_unit, 0) << r.message;
    EXPECT_EQ(r.invalid, 0) << r.message;
}

// (b) sample() returns eval() and pdf() at the sampled direction; (d, Monte Carlo) f·cos/pdf
// is an unbiased estimator of the albedo.
TEST_P(BsdfCase, SampleAgreesWithEvalAndPdf) {
    const Bsdf& bsdf = *c().bsdf;
    const Vec3 wo = this->wo();
    Pcg32 rng(mix_bits(77 + GetParam()), 5);
    stats::RunningStats weight;
    for (int k = 0; k < 20000; ++k) {
        const float ue = rng.next_float();
        const Vec2 u(rng.next_float(), rng.next_float());
        const auto s = bsdf.sample(wo, ue, u);
        if (!s) {
            weight.add(0.0);
            continue;
        }
        ASSERT_FALSE(s->specular());
        ASSERT_GT(s->wi.z, 0.0f) << "sampled below the horizon";
        ASSERT_GT(s->pdf, 0.0f);
        const Spectrum f = bsdf.eval(wo, s->wi);
        const float p = bsdf.pdf(wo, s->wi);
        ASSERT_NEAR(s->pdf, p, 1e-5f * p) << "sample " << k;
        for (int ch = 0; ch < 3; ++ch)
            ASSERT_NEAR(s->f[ch], f[ch], 1e-5f * f[ch]) << "sample " << k;
        weight.add(double(s->f.r) * s->wi.z / s->pdf);
    }
    // The albedo by quadrature (in the lobe-aligned grid for narrow lobes).
    const double albedo =
        stats::integrate_sphere([&](Vec3 wi) { return bsdf.eval(wo, wi).r * std::max(0.0f, wi.z); },
                                grid_for(c()))
            .value;
    EXPECT_TRUE(stats::within_z(weight.mean(), weight.standard_error(), albedo, 4.0, 1e-6 * albedo))
        << "f·cos/pdf against ∫ f cos dω";
}

// eval_pdf() is eval() and pdf() together, at sampled directions (where both are large) and at
// uniform ones over the whole sphere (either side of the surface and outside the lobes).
TEST_P(BsdfCase, EvalPdfIsEvalAndPdf) {
    const Bsdf& bsdf = *c().bsdf;
    const Vec3 wo = this->wo();
    Pcg32 rng(mix_bits(91 + GetParam()), 3);
    for (int k = 0; k < 4000; ++k) {
        const Vec2 u(rng.next_float(), rng.next_float());
        const auto s = bsdf.sample(wo, rng.next_float(), u);
        const Vec3 wi = (k % 2 == 0 && s) ? s->wi : sample_uniform_sphere(u);
        const BsdfEval e = bsdf.eval_pdf(wo, wi);
        const Spectrum f = bsdf.eval(wo, wi);
        const float p = bsdf.pdf(wo, wi);
        ASSERT_NEAR(e.pdf, p, 1e-6f * p) << "direction " << k;
        for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(e.f[ch], f[ch], 1e-6f * f[ch]) << k;
    }
}

// (c) ∫ pdf = 1 − P(lost): P(lost) measured by sampling.
TEST_P(BsdfCase, PdfIntegratesToTheKeptFraction) {
    const Bsdf& bsdf = *c().bsdf;
    const Vec3 wo = this->wo();
    const double integral =
        stats::pdf_integral_sphere([&](Vec3 wi) { return bsdf.pdf(wo, wi); }, grid_for(c()));
    Pcg32 rng(mix_bits(99 + GetParam()), 9);
    const int n = 100000;
    int lost = 0;
    for (int k = 0; k < n; ++k) {
        const float ue = rng.next_float();
        const Vec2 u(rng.next_float(), rng.next_float());
        lost += !bsdf.sample(wo, ue, u);
    }
    const double kept = 1.0 - double(lost) / n;
    const double se = std::sqrt(std::max(kept * (1 - kept), 1.0 / n) / n);
    EXPECT_TRUE(stats::within_z(kept, se, integral, 4.0, 1e-3)) << "kept fraction vs ∫pdf";
    EXPECT_LE(integral, 1.0 + 1e-3);
    if (c().theta_o_deg == 0.0f) {
        // At normal incidence no lobe reaches below the horizon: nothing is lost.
        EXPECT_NEAR(integral, 1.0, 1e-4);
        EXPECT_EQ(lost, 0);
    }
    // The pdf is zero below the horizon.
    EXPECT_EQ(bsdf.pdf(wo, Vec3(0.3f, 0.1f, -0.9486833f)), 0.0f);
}

// (d) Energy: the albedo by quadrature matches the closed form at normal incidence and never
// exceeds it at other angles.
TEST_P(BsdfCase, AlbedoClosedFormAndEnergyConservation) {
    const Bsdf& bsdf = *c().bsdf;
    const Vec3 wo = this->wo();
    const auto a = stats::integrate_sphere(
        [&](Vec3 wi) { return bsdf.eval(wo, wi).r * std::max(0.0f, wi.z); }, grid_for(c()));
    // Lambert: ρ exactly, at every angle. Phong at θo = 0: ρs (n+2)/(2π) ∫ cosⁿ⁺¹θ dω = ρs.
    // Mixture: the sum of its lobes' albedos.
    const double bound = c().closed_form_albedo_normal;
    if (c().albedo_exact_at_all_angles) {
        EXPECT_NEAR(a.value, bound, 1e-5 * bound) << bsdf.describe();
    } else if (c().theta_o_deg == 0.0f) {
        EXPECT_NEAR(a.value, bound, 1e-3 * bound) << bsdf.describe();
    }
    EXPECT_LE(a.value, bound * (1 + 1e-3)) << bsdf.describe();
    EXPECT_GT(a.value, 0.0);
}

// (e) Reciprocity.
TEST_P(BsdfCase, Reciprocity) {
    const Bsdf& bsdf = *c().bsdf;
    Pcg32 rng(mix_bits(5 + GetParam()), 3);
    for (int k = 0; k < 2000; ++k) {
        const Vec3 a = sample_cosine_hemisphere({rng.next_float(), rng.next_float()});
        const Vec3 b = sample_cosine_hemisphere({rng.next_float(), rng.next_float()});
        const Spectrum fab = bsdf.eval(a, b), fba = bsdf.eval(b, a);
        for (int ch = 0; ch < 3; ++ch)
            ASSERT_NEAR(fab[ch], fba[ch], 1e-6f * std::max(fab[ch], 1e-20f));
    }
}

INSTANTIATE_TEST_SUITE_P(Bsdf, BsdfCase, ::testing::Range(0, kChi2Tests), case_name);

// ---------------------------------------------------------------------------------------------
// Per-BSDF facts.

TEST(Lambert, WeightIsExactlyTheAlbedo) {
    const Lambert l(Spectrum(0.5f, 0.25f, 0.125f));
    const Vec3 wo = direction_deg(45, 10);
    Pcg32 rng(1, 1);
    for (int k = 0; k < 10000; ++k) {
        const auto s = l.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
        if (!s) continue; // only at the disk's rim, where cos θ = 0
        EXPECT_NEAR(s->f.r * s->wi.z / s->pdf, 0.5f, 1e-6f);
        EXPECT_NEAR(s->f.g * s->wi.z / s->pdf, 0.25f, 1e-6f);
        EXPECT_NEAR(s->f.b * s->wi.z / s->pdf, 0.125f, 1e-6f);
    }
    EXPECT_NEAR(l.eval(wo, direction_deg(20, 200)).r, 0.5f / kPi, 1e-7f);
}

// Two-sided: nothing crosses the surface, and a viewer below it gets the mirror image of what a
// viewer above gets (bsdf.h: the frame is not turned toward the viewer).
TEST(Bsdfs, NothingCrossesTheSurfaceAndBothSidesReflect) {
    const Lambert l(Spectrum(0.5f));
    const Phong p(Spectrum(0.8f), 10);
    const MixtureBsdf m(std::make_shared<Lambert>(Spectrum(0.3f)),
                        std::make_shared<Phong>(Spectrum(0.5f), 20.0f));
    const Vec3 up = direction_deg(30, 40), down = direction_deg(120, 40);
    for (const Bsdf* b : {static_cast<const Bsdf*>(&l), static_cast<const Bsdf*>(&p),
                          static_cast<const Bsdf*>(&m)}) {
        EXPECT_TRUE(b->eval(up, down).is_black()) << b->describe();
        EXPECT_TRUE(b->eval(down, up).is_black()) << b->describe();
        EXPECT_EQ(b->pdf(up, down), 0.0f) << b->describe();
        EXPECT_EQ(b->pdf(down, up), 0.0f) << b->describe();
        const auto flip = [](Vec3 v) { return Vec3(v.x, v.y, -v.z); };
        const auto s_up = b->sample(up, 0.5f, {0.3f, 0.6f});
        const auto s_down = b->sample(flip(up), 0.5f, {0.3f, 0.6f});
        ASSERT_TRUE(s_up && s_down) << b->describe();
        EXPECT_LT(s_down->wi.z, 0.0f) << b->describe();
        // The value and density below are those of the mirror image above.
        const Vec3 above = flip(s_down->wi);
        EXPECT_NEAR(s_down->pdf, b->pdf(up, above), 1e-5f * s_down->pdf) << b->describe();
        EXPECT_NEAR(b->eval(flip(up), s_down->wi).g, b->eval(up, above).g,
                    1e-5f * b->eval(up, above).g)
            << b->describe();
        EXPECT_NEAR(b->pdf(flip(up), s_down->wi), b->pdf(up, above), 1e-5f * s_down->pdf);
    }
}

TEST(Phong, MirrorDirectionIsTheLobeMaximum) {
    const Phong p(Spectrum(0.8f), 300);
    const Vec3 wo = direction_deg(35, 75);
    const Vec3 r = mirror(wo);
    EXPECT_NEAR(p.eval(wo, r).r, 0.8f * 302.0f / (2 * kPi), 1e-3f);
    EXPECT_NEAR(p.pdf(wo, r), 301.0f / (2 * kPi), 1e-3f);
    EXPECT_LT(p.eval(wo, direction_deg(37, 75)).r, p.eval(wo, r).r);
}

// ---------------------------------------------------------------------------------------------
// Sharp lobes (the built-in scenes use n = 80 000). cosⁿα amplifies any error in 1 − cos α
// n-fold, so pdf() and eval() are checked point by point against a reference computed by another
// route, and the albedo is estimated with a density that does not come from Phong::pdf (Phong's
// own f/pdf is a constant, blind to an error both share).

// wo at normal incidence as the renderer hands it: to_local(−ray.d) is unit only to float
// precision, here z = 1 − 6e-8.
const Vec3 kNormalRounded(0.0f, 0.0f, 0x1.fffffep-1f);

// The Phong density of wi in long double, by another route than phong.cpp: cos α = m·w/(|m||w|)
// of the float vectors as given (normalized here: a float "unit" vector is unit to ~6e-8 only),
// and cosⁿα by powl. Long double's 64-bit mantissa leaves 1 − cos α ≈ 1e-5 with a relative error
// of ~1e-14, far below the 1e-4 the tests ask for.
long double phong_pdf_reference(Vec3 wo, Vec3 wi, long double n) {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    const long double mx = -(long double)wo.x, my = -(long double)wo.y, mz = wo.z;
    const long double wx = wi.x, wy = wi.y, wz = wi.z;
    const long double c = (mx * wx + my * wy + mz * wz) /
                          std::sqrt((mx * mx + my * my + mz * mz) * (wx * wx + wy * wy + wz * wz));
    if (c <= 0) return 0;
    return (n + 1) / (2 * (long double)stats::kPiD) * std::pow(c, n);
}

double relative_error(double value, long double reference) {
    return double(std::abs((long double)value - reference) / reference);
}

TEST(Phong, SharpLobePdfAndEvalMatchAPreciseReference) {
    const float rho = 0.8f;
    const Vec3 wos[] = {direction_deg(0, 0),    kNormalRounded,         direction_deg(30, 37),
                        direction_deg(60, 200), direction_deg(80, 300), direction_deg(45, 123)};
    for (float n : kSharpExponents) {
        const Phong phong(Spectrum(rho), n);
        for (const Vec3 wo : wos) {
            Pcg32 rng(mix_bits(uint64_t(n) + uint64_t(1000 * wo.z)), 17);
            double worst = 0;
            Vec3 worst_wi;
            auto check = [&](Vec3 wi, double value, long double reference) {
                const double e = relative_error(value, reference);
                if (e > worst) worst = e, worst_wi = wi;
            };
            for (int k = 0; k < 20000; ++k) {
                // Directions sample() draws, and directions of the cap 1 − cos α ≤ 50/n around
                // the lobe (its tail, down to cosⁿα ≈ e⁻⁵⁰).
                const float ue = rng.next_float();
                const Vec2 u(rng.next_float(), rng.next_float());
                const auto s = phong.sample(wo, ue, u);
                const Vec3 wi = k % 2 == 0 && s
                                    ? s->wi
                                    : Frame(mirror(wo)).to_world(sample_uniform_cone(u, 50.0f / n));
                const long double p_ref = phong_pdf_reference(wo, wi, n);
                if (p_ref <= 0) continue; // below the horizon
                const long double f_ref = rho * (n + 2.0L) / (n + 1.0L) * p_ref;
                if (k % 2 == 0 && s) {
                    check(wi, s->pdf, p_ref);
                    check(wi, s->f.r, f_ref);
                }
                check(wi, phong.pdf(wo, wi), p_ref);
                check(wi, phong.eval(wo, wi).r, f_ref);
                const BsdfEval e = phong.eval_pdf(wo, wi);
                check(wi, e.pdf, p_ref);
                check(wi, e.f.r, f_ref);
            }
            EXPECT_LE(worst, 1e-4) << "n = " << n << ", wo = (" << wo.x << ", " << wo.y << ", "
                                   << wo.z << "): worst relative error " << worst << " at wi = ("
                                   << worst_wi.x << ", " << worst_wi.y << ", " << worst_wi.z << ")";
        }
    }
}

// Unbiasedness at normal incidence: ∫ f cos θi dωi = ρs. Estimated with the power-cosine warp
// around the normal, weighted by its density computed in long double (phong_pdf_reference with
// the lobe axis as wo), so an error of eval() shows instead of cancelling against pdf(). The
// weight f·cos/p is nearly constant, so the standard error is tiny and a bias of 1e-4 stands out.
TEST(Phong, SharpLobeAlbedoAtNormalIncidenceIsUnbiased) {
    const float rho = 0.8f;
    for (float n : kSharpExponents)
        for (const Vec3 wo : {Vec3(0, 0, 1), kNormalRounded}) {
            const Phong phong(Spectrum(rho), n);
            Pcg32 rng(mix_bits(uint64_t(n) + (wo.z == 1.0f)), 23);
            stats::RunningStats weight;
            for (int k = 0; k < 200000; ++k) {
                const Vec3 wi = sample_power_cosine({rng.next_float(), rng.next_float()}, n);
                const long double p = phong_pdf_reference(Vec3(0, 0, 1), wi, n);
                const double cos_i = wi.z / std::sqrt(double(wi.x) * wi.x + double(wi.y) * wi.y +
                                                      double(wi.z) * wi.z);
                weight.add(double(phong.eval(wo, wi).r * cos_i / p));
            }
            EXPECT_TRUE(
                stats::within_z(weight.mean(), weight.standard_error(), rho, 4.0, 1e-5 * rho))
                << "n = " << n << ", wo.z = 1 − " << 1.0 - wo.z;
        }
}

TEST(Phong, InvalidExponentThrows) {
    EXPECT_THROW(Phong(Spectrum(0.8f), -1.0f), Error);
    EXPECT_THROW(Phong(Spectrum(0.8f), -1e-6f), Error);
    EXPECT_THROW(Phong(Spectrum(0.8f), std::numeric_limits<float>::quiet_NaN()), Error);
    EXPECT_THROW(Phong(Spectrum(0.8f), std::numeric_limits<float>::infinity()), Error);
    EXPECT_NO_THROW(Phong(Spectrum(0.8f), 0.0f));
    try {
        Phong(Spectrum(0.8f), -2.0f);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("-2"), std::string::npos) << e.what();
    }
}

TEST(Mixture, LobeProbabilityFollowsTheAlbedoEstimates) {
    const MixtureBsdf m(std::make_shared<Lambert>(Spectrum(0.3f)),
                        std::make_shared<Phong>(Spectrum(0.5f), 20.0f));
    EXPECT_NEAR(m.probability_a(), 0.3f / 0.8f, 1e-7f);
    EXPECT_NEAR(m.albedo_estimate(), 0.8f, 1e-7f);
    EXPECT_THROW(MixtureBsdf(nullptr, std::make_shared<Lambert>(Spectrum(0.3f))), Error);
}

} // namespace
} // namespace lumis
