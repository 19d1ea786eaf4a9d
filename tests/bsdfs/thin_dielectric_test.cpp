// The thin dielectric sheet (bsdfs/thin_dielectric.h):
//   (a) R' against its closed form 2R/(1 + R) (the sum R + T²R/(1 − R²) simplified, with R the
//       single-face Fresnel reflectance, Snell's angles), at many angles, from both sides;
//   (b) sample() picks the mirror with probability R' (binomial z-test, 4σ) and otherwise goes
//       straight through (wi = −wo, η = 1: no 1/η², the light exits into the medium it came
//       from); every weight f·|cos|/pdf is exactly 1, so R' + T' = 1; eval and pdf are 0.
// No chi-square: both lobes are deltas.
#include <cmath>

#include <gtest/gtest.h>

#include "lumis/bsdfs/thin_dielectric.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "microfacet_cases.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

double fresnel_snell(double theta, double eta) {
    if (theta < 1e-6) return (eta - 1) * (eta - 1) / ((eta + 1) * (eta + 1));
    const double tt = std::asin(std::sin(theta) / eta);
    const double rs = std::sin(theta - tt) / std::sin(theta + tt),
                 rp = std::tan(theta - tt) / std::tan(theta + tt);
    return 0.5 * (rs * rs + rp * rp);
}

TEST(ThinDielectric, ReflectanceIsTheSumOfInnerBounces) {
    const ThinDielectricBsdf b(1.5f);
    for (double t = 0; t < 89; t += 4) {
        const double r = fresnel_snell(t * stats::kPiD / 180, 1.5);
        const double c = std::cos(t * stats::kPiD / 180);
        EXPECT_NEAR(b.reflectance(float(c)), 2 * r / (1 + r), 2e-6) << "θ " << t;
        EXPECT_EQ(b.reflectance(float(c)), b.reflectance(-float(c))); // both sides alike
        EXPECT_GT(b.reflectance(float(c)), r);                        // the sheet adds to it
    }
    // Normal incidence, glass: R = 0.04, R' = 0.08/1.04.
    EXPECT_NEAR(b.reflectance(1.0f), 0.08 / 1.04, 1e-6);
}

TEST(ThinDielectric, SamplesMirrorOrStraightThroughWithWeightOne) {
    const ThinDielectricBsdf b(1.5f);
    EXPECT_EQ(b.flags(), kBsdfReflection | kBsdfTransmission | kBsdfSpecular);
    Pcg32 rng(41, 41);
    for (float side : {1.0f, -1.0f})
        for (float t : {0.0f, 45.0f, 75.0f, 88.0f}) {
            const Vec3 w = microfacet_cases::direction_deg(t, 200);
            const Vec3 wo(w.x, w.y, side * w.z);
            const double r = 2 * fresnel_snell(t * stats::kPiD / 180, 1.5) /
                             (1 + fresnel_snell(t * stats::kPiD / 180, 1.5));
            const int n = 20000;
            int reflected = 0;
            for (int k = 0; k < n; ++k) {
                const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
                ASSERT_TRUE(s);
                ASSERT_TRUE(s->specular());
                ASSERT_EQ(s->eta, 1.0f);
                ASSERT_NEAR(s->f.g * std::abs(s->wi.z) / s->pdf, 1.0f, 1e-6f);
                if (is_transmission(s->flags)) {
                    ASSERT_EQ(s->wi, -wo);
                    ASSERT_NEAR(s->pdf, 1 - r, 1e-5);
                } else {
                    ++reflected;
                    ASSERT_EQ(s->wi, Vec3(-wo.x, -wo.y, wo.z));
                    ASSERT_NEAR(s->pdf, r, 1e-5);
                }
                ASSERT_TRUE(b.eval(wo, s->wi).is_black());
                ASSERT_EQ(b.pdf(wo, s->wi), 0.0f);
            }
            EXPECT_TRUE(stats::within_z(double(reflected) / n, std::sqrt(r * (1 - r) / n), r))
                << "θ " << t << " side " << side;
        }
    EXPECT_THROW(ThinDielectricBsdf(0.0f), Error);
    const float inf = INFINITY;
    EXPECT_THROW(ThinDielectricBsdf{inf}, Error);
}

} // namespace
} // namespace lumis
