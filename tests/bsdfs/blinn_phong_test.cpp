// Blinn–Phong (bsdfs/blinn_phong.h):
//   (a) chi-square of sample() against pdf() at θo ∈ {0°, 45°, 85°} for n ∈ {1, 20, 500}, from
//       above and below (two-sided);
//   (b) sample ↔ eval ↔ pdf: the returned f and pdf are eval(wo, wi) and pdf(wo, wi);
//   (c) the albedo by sample()'s weights equals the uniform-direction estimate of
//       ∫ f |cos θi| dωi and never exceeds ρs (the weight is ≤ ρs by construction); at normal
//       incidence it is the closed form of normal_albedo;
//   (d) reciprocity f(wo, wi) = f(wi, wo), and f = 0 across the surface.
// Significance: 18 chi-square tests at Šidák α = sidak_alpha(0.01, 18); the z-tests at 4.5
// standard errors; fixed seeds.
#include <cmath>

#include <gtest/gtest.h>

#include "bsdfs/bsdf_chi2.h"
#include "lumis/bsdfs/blinn_phong.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/warp.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

const float kExponents[] = {1.0f, 20.0f, 500.0f};
const float kThetas[] = {0.0f, 45.0f, 85.0f};
const double kAlpha = stats::sidak_alpha(0.01, 18);

Vec3 direction_deg(float theta, float phi, float side) {
    const double t = theta * stats::kPiD / 180, p = phi * stats::kPiD / 180;
    return {float(std::sin(t) * std::cos(p)), float(std::sin(t) * std::sin(p)),
            side * float(std::cos(t))};
}

TEST(BlinnPhong, Chi2SampleMatchesPdf) {
    int k = 0;
    for (float n : kExponents)
        for (float t : kThetas)
            for (float side : {1.0f, -1.0f}) {
                const BlinnPhong b(Spectrum(0.8f), n);
                stats::SphereChi2Config cfg;
                cfg.samples = 300'000;
                cfg.seed = 700 + k++;
                test::expect_sample_follows_pdf(b, direction_deg(t, 25, side), cfg, kAlpha);
            }
}

TEST(BlinnPhong, SampleReturnsEvalAndPdf) {
    const BlinnPhong b(Spectrum(0.6f, 0.7f, 0.8f), 40);
    Pcg32 rng(3, 4);
    const Vec3 wo = direction_deg(60, 10, 1);
    for (int k = 0; k < 2000; ++k) {
        const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
        if (!s) continue;
        EXPECT_EQ(s->f.g, b.eval(wo, s->wi).g);
        EXPECT_EQ(s->pdf, b.pdf(wo, s->wi));
        EXPECT_FALSE(s->pdf_is_proportional);
    }
}

// At θo = 0 the weight is cos θi = 2 cos²θh − 1 where positive (cos θo = 1 is the max), and
// cos θh = u^(1/(n+1)) for u uniform: the albedo is ∫ from u₀ to 1 of (2 u^a − 1) du with
// a = 2/(n+1) and u₀ = 2^(−(n+1)/2), the u below which the reflection goes under the horizon.
double normal_albedo(double n) {
    const double a = 2 / (n + 1), u0 = std::pow(2.0, -(n + 1) / 2);
    return 2 * (1 - std::pow(u0, a + 1)) / (a + 1) - (1 - u0);
}

TEST(BlinnPhong, AlbedoMatchesEvalIntegralAndStaysBelowTheSpecular) {
    for (float n : {0.0f, 1.0f, 20.0f, 500.0f})
        for (float t : kThetas) {
            const BlinnPhong b(Spectrum(1.0f), n);
            const Vec3 wo = direction_deg(t, 40, 1);
            stats::RunningStats by_sample, by_uniform;
            Pcg32 rng(uint64_t(n * 10 + t), 9);
            for (int k = 0; k < 200000; ++k) {
                const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
                const double w = s ? s->f.r * std::abs(s->wi.z) / s->pdf : 0.0;
                EXPECT_LE(w, 1.0 + 1e-5);
                by_sample.add(w);
                const Vec3 wi = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
                by_uniform.add(b.eval(wo, wi).r * wi.z / uniform_hemisphere_pdf());
            }
            const double se = std::hypot(by_sample.standard_error(), by_uniform.standard_error());
            EXPECT_TRUE(stats::within_z(by_sample.mean(), se, by_uniform.mean(), 4.5, 1e-6))
                << "n " << n << " θo " << t;
            EXPECT_LE(by_sample.mean(), 1.0 + 4.5 * by_sample.standard_error());
            if (t == 0) { // closed form at normal incidence (below)
                EXPECT_NEAR(by_sample.mean(), normal_albedo(n),
                            4.5 * by_sample.standard_error() + 1e-6)
                    << "n " << n;
            }
        }
}

TEST(BlinnPhong, ReciprocalAndOneSidedPerSide) {
    const BlinnPhong b(Spectrum(0.9f), 15);
    Pcg32 rng(5, 6);
    for (int k = 0; k < 1000; ++k) {
        const Vec3 a = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
        const Vec3 c = sample_uniform_hemisphere({rng.next_float(), rng.next_float()});
        EXPECT_NEAR(b.eval(a, c).r, b.eval(c, a).r, 1e-5f * (1 + b.eval(a, c).r));
        EXPECT_NEAR(b.eval(-a, -c).r, b.eval(a, c).r, 1e-5f * (1 + b.eval(a, c).r));
        EXPECT_EQ(b.eval(a, -c).r, 0.0f);
        EXPECT_EQ(b.pdf(a, -c), 0.0f);
    }
    EXPECT_THROW(BlinnPhong(Spectrum(1.0f), -1), Error);
}

} // namespace
} // namespace lumis
