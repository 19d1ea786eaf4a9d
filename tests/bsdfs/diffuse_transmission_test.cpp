// Diffuse transmission (bsdfs/diffuse_transmission.h): f is R/π on wo's side and T/π on the
// other; sample() follows pdf() over the whole sphere (chi-square, Šidák-corrected α = 0.01 over
// the file's 4 tests, fixed seeds), returns eval's f and pdf's density, and its weight
// f·|cos|/pdf is (max R + max T)·(R or T)/max of that lobe: with grey R and T, exactly R + T.
#include <gtest/gtest.h>

#include <cmath>

#include "bsdf_chi2.h"
#include "lumis/bsdfs/diffuse_transmission.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/warp.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 8; // 4 θo × 2 sides
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

Vec3 direction(float theta_deg, float side) {
    const float t = theta_deg * kPi / 180;
    return {std::sin(t) * 0.6f, std::sin(t) * 0.8f, side * std::cos(t)};
}

TEST(DiffuseTransmission, EvalIsRorTOverPiBySide) {
    const DiffuseTransmissionBsdf b(Spectrum(0.2f, 0.3f, 0.4f), Spectrum(0.5f));
    const Vec3 wo = direction(30, 1);
    EXPECT_FLOAT_EQ(b.eval(wo, direction(60, 1)).g, 0.3f / kPi);
    EXPECT_FLOAT_EQ(b.eval(wo, direction(60, -1)).g, 0.5f / kPi);
    EXPECT_FLOAT_EQ(b.eval(direction(10, -1), direction(60, -1)).b, 0.4f / kPi); // back side
    EXPECT_EQ(b.flags(), kBsdfReflection | kBsdfTransmission | kBsdfDiffuse);
    EXPECT_EQ(DiffuseTransmissionBsdf(Spectrum(0.5f), Spectrum()).flags(),
              kBsdfReflection | kBsdfDiffuse);
}

// Both sides see the same medium, so reflection and transmission are reciprocal:
// f(wo, wi) = f(wi, wo) for every pair, through the sheet or not.
TEST(DiffuseTransmission, IsReciprocal) {
    const DiffuseTransmissionBsdf b(Spectrum(0.2f, 0.3f, 0.4f), Spectrum(0.6f, 0.1f, 0.1f));
    Pcg32 rng(8, 8);
    for (int k = 0; k < 10000; ++k) {
        const Vec3 wo = sample_uniform_sphere({rng.next_float(), rng.next_float()});
        const Vec3 wi = sample_uniform_sphere({rng.next_float(), rng.next_float()});
        ASSERT_EQ(b.eval(wo, wi), b.eval(wi, wo)) << k;
        ASSERT_EQ(b.pdf(wo, wi) > 0, b.pdf(wi, wo) > 0) << k;
    }
}

TEST(DiffuseTransmission, SampleFollowsPdfOverTheSphere) {
    const DiffuseTransmissionBsdf b(Spectrum(0.2f, 0.3f, 0.4f), Spectrum(0.6f, 0.1f, 0.1f));
    stats::SphereChi2Config cfg;
    cfg.samples = 400'000;
    for (float side : {1.0f, -1.0f})
        for (float t : {0.0f, 45.0f, 70.0f, 85.0f}) {
            cfg.seed = uint64_t(t + 3 * side + 10);
            test::expect_sample_follows_pdf(b, direction(t, side), cfg, kAlpha);
        }
}

TEST(DiffuseTransmission, SampleAgreesWithEvalAndPdfAndWeighsRPlusT) {
    const DiffuseTransmissionBsdf b(Spectrum(0.25f), Spectrum(0.5f));
    Pcg32 rng(5, 5);
    const Vec3 wo = direction(40, 1);
    int transmitted = 0;
    const int n = 10000;
    for (int i = 0; i < n; ++i) {
        const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
        ASSERT_TRUE(s);
        EXPECT_NEAR(s->f.r, b.eval(wo, s->wi).r, 1e-7f);
        EXPECT_NEAR(s->pdf, b.pdf(wo, s->wi), 1e-5f * s->pdf);
        EXPECT_NEAR(s->f.r * std::abs(s->wi.z) / s->pdf, 0.75f, 1e-4f);
        EXPECT_EQ(is_transmission(s->flags), s->wi.z < 0);
        transmitted += s->wi.z < 0;
    }
    // Transmission with probability ⅔: Binomial(n, ⅔) within 4σ (two-sided, 6e-5).
    EXPECT_NEAR(transmitted, n * 2.0 / 3, 4 * std::sqrt(n * 2.0 / 9));
}

} // namespace
} // namespace lumis
