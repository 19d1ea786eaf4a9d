// The constant environment (lights/constant_environment.h) by each --env-sampling mode: its
// directions follow pdf_li over the sphere (chi-square), the irradiance it estimates is πL
// (Lambert's cosine law over the hemisphere), and cosine sampling estimates it with no variance
// at all, since L cos θ / (cos θ / π) = πL for every direction.
// Significance: kChi2Tests chi-square tests, α = sidak_alpha(0.01, kChi2Tests); means within 4
// standard errors; fixed seeds.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/lights/constant_environment.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 3; // uniform, cosine, cosine with no normal
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
const SampledWavelengths kRgb = SampledWavelengths::rgb();
const Rgb kL(0.5f, 1.0f, 2.0f);

void expect_follows_pdf(const ConstantEnvironment& env, const Receiver& ref, uint64_t seed) {
    stats::SphereChi2Config cfg;
    cfg.seed = seed;
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float) -> std::optional<Vec3> {
            const auto ls = env.sample_li(ref, u, kRgb);
            if (!ls) return std::nullopt;
            EXPECT_FLOAT_EQ(ls->pdf, env.pdf_li(ref, ls->wi));
            return ls->wi;
        },
        [&](Vec3 w) { return env.pdf_li(ref, w); }, cfg);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
}

TEST(ConstantEnvironment, EveryModeDrawsByItsPdf) {
    const Receiver tilted{{0, 0, 0}, normalize(Vec3(0.3f, -0.2f, 1))};
    SCOPED_TRACE("uniform");
    expect_follows_pdf(ConstantEnvironment(kL, EnvSampling::uniform), tilted, 1);
    SCOPED_TRACE("cosine");
    expect_follows_pdf(ConstantEnvironment(kL, EnvSampling::cosine), tilted, 2);
    SCOPED_TRACE("cosine, a point in a medium (no normal): uniform");
    expect_follows_pdf(ConstantEnvironment(kL, EnvSampling::cosine), Receiver{{0, 0, 0}, {}}, 3);
}

TEST(ConstantEnvironment, EveryModeEstimatesPiLAndCosineExactly) {
    const Vec3 n = normalize(Vec3(-0.4f, 0.1f, 1));
    const Receiver ref{{1, 2, 3}, n};
    uint64_t seed = 10;
    for (EnvSampling mode : {EnvSampling::uniform, EnvSampling::cosine, EnvSampling::image,
                             EnvSampling::compensated}) {
        const ConstantEnvironment env(kL, mode);
        Pcg32 rng(++seed, 3);
        const auto est = stats::mean_and_stderr(100000, [&](int64_t) {
            const auto ls = env.sample_li(ref, {rng.next_float(), rng.next_float()}, kRgb);
            if (!ls) return 0.0;
            return double(to_rgb(ls->li, kRgb).g) * std::max(0.0f, dot(n, ls->wi)) / ls->pdf;
        });
        EXPECT_TRUE(stats::within_z(est, kPi * kL.g, 4.0, 1e-4)) << env_sampling_name(mode);
        if (mode == EnvSampling::cosine) {
            EXPECT_LT(est.standard_error, 1e-5 * est.mean) << "cosine sampling is exact";
        } else {
            EXPECT_GT(est.standard_error, 1e-3 * est.mean) << env_sampling_name(mode);
        }
    }
}

} // namespace
} // namespace lumis
