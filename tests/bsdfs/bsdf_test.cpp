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
//   (f) invalid parameters throw lumis::Error.
//
// Significance: kChi2Tests chi-square tests (the Chi2 cases below), each at
// α = sidak_alpha(0.01, kChi2Tests), fixed seeds (tests/stats/chi2.h).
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
#include "lumis/sampling/warp.h"
#include "stats/chi2.h"
#include "stats/estimate.h"
#include "stats/sphere_chi2.h"

namespace lumis {
namespace {

const float kThetaO[] = {0.0f, 30.0f, 60.0f, 80.0f};
const float kPhongExponents[] = {1.0f, 10.0f, 50.0f, 300.0f, 2000.0f};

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

// Lambert ×4 θo, Phong 5 exponents ×4 θo, mixture ×4 θo; φo varies from case to case.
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
    return cases;
}

const int kChi2Tests = int(all_cases().size()); // 28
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
    // cosⁿα amplifies the float rounding of wo (|wo| = 1 ± 6e-8) n-fold in pdf()'s
    // normalization: forgive n·1e-7 of it (stats/sphere_chi2.h); (c) checks ∫pdf separately.
    cfg.normalization_slack = c().phong_exponent * 1e-7;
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
