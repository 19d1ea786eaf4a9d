// Point, spot and distant lights (delta lights): each gives a receiver the closed-form
// irradiance (point I cos θ / d², spot the same times its falloff, distant E₀ cos θ), marks its
// sample as a delta with pdf 1, and reports the power pbrt-v4 gives it. The spot's power is
// checked against a numerical integral of its intensity over the sphere, so a wrong falloff or a
// wrong power formula both fail.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/lights/distant_light.h"
#include "lumis/lights/point_light.h"
#include "lumis/lights/spot_light.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

const SampledWavelengths kRgb = SampledWavelengths::rgb();

// The irradiance a receiver gets from a delta light: Li |cos| / pdf for its one sample.
double irradiance(const Light& light, const Receiver& ref) {
    const auto ls = light.sample_li(ref, {0.3f, 0.7f}, kRgb);
    if (!ls) return 0;
    EXPECT_TRUE(ls->delta);
    EXPECT_EQ(ls->pdf, 1.0f);
    EXPECT_EQ(light.pdf_li(ref, ls->wi), 0.0f); // no other technique can find a delta
    return to_rgb(ls->li, kRgb).g * std::max(0.0f, dot(ref.n, ls->wi)) / ls->pdf;
}

TEST(PointLight, InverseSquareLawAndCosine) {
    const PointLight light({1, 2, 3}, Rgb(2, 5, 1));
    const Receiver ref{{1, 0, 0}, normalize(Vec3(0, 1, 1))};
    const Vec3 d = Vec3(1, 2, 3) - ref.p;
    const double expected = 5.0 * dot(normalize(d), ref.n) / length_squared(d);
    EXPECT_NEAR(irradiance(light, ref), expected, 1e-6 * expected);
    const auto ls = light.sample_li(ref, {0, 0}, kRgb);
    ASSERT_TRUE(ls);
    EXPECT_EQ(ls->p, Vec3(1, 2, 3)); // the shadow ray ends at the light
    EXPECT_FALSE(ls->infinite);
    EXPECT_NEAR(light.power(), 4 * kPi * (2 + 5 + 1) / 3.0, 1e-4);
    EXPECT_THROW(PointLight({0, 0, 0}, Rgb(-1, 0, 0)), Error);
}

TEST(SpotLight, FalloffIsFullInsideZeroOutsideAndSmoothBetween) {
    const SpotLight spot({0, 0, 0}, {0, 0, -2}, Rgb(4), 30, 10); // full to 20°, off past 30°
    auto at = [&](double deg) {
        const double a = deg * kPi / 180;
        return spot.falloff(Vec3(float(std::sin(a)), 0, float(-std::cos(a))));
    };
    EXPECT_EQ(at(0), 1.0f);
    EXPECT_EQ(at(19.9), 1.0f);
    EXPECT_EQ(at(30.1), 0.0f);
    EXPECT_GT(at(25), 0.0f);
    EXPECT_LT(at(25), 1.0f);
    EXPECT_GT(at(22), at(28)); // decreasing
    // Straight below at distance 2: I / d²; beside the cone: nothing.
    EXPECT_NEAR(irradiance(spot, {{0, 0, -2}, {0, 0, 1}}), 4.0 / 4.0, 1e-6);
    EXPECT_FALSE(spot.sample_li({{2, 0, -1}, {0, 0, 1}}, {0, 0}, kRgb));
    EXPECT_THROW(SpotLight({0, 0, 0}, {0, 0, 1}, Rgb(1), 30, 40), Error);
    EXPECT_THROW(SpotLight({0, 0, 0}, {0, 0, 0}, Rgb(1), 30, 5), Error);
}

TEST(SpotLight, PowerIsTheIntegralOfItsIntensity) {
    const SpotLight spot({0, 0, 0}, {1, 1, 0}, Rgb(3), 40, 15);
    const Frame f(normalize(Vec3(1, 1, 0)));
    // Φ = ∫ I(ω) dω, midpoint rule in cos θ about the axis (the falloff depends on θ only).
    const int n = 200000;
    double phi = 0;
    for (int i = 0; i < n; ++i) {
        const double c = -1 + 2 * (i + 0.5) / n, s = std::sqrt(1 - c * c);
        phi += 3.0 * spot.falloff(f.to_world(Vec3(float(s), 0, float(c)))) * 2 * kPi * (2.0 / n);
    }
    EXPECT_NEAR(spot.power(), phi, 1e-3 * phi);
}

TEST(DistantLight, IrradianceIsE0CosTheta) {
    DistantLight sun({0, -1, -1}, Rgb(3)); // travelling down and toward −y
    const Receiver ref{{5, 5, 5}, {0, 0, 1}};
    EXPECT_NEAR(irradiance(sun, ref), 3.0 * std::cos(kPi / 4), 1e-6);
    const auto ls = sun.sample_li(ref, {0, 0}, kRgb);
    ASSERT_TRUE(ls);
    EXPECT_TRUE(ls->infinite); // the shadow ray is unbounded
    EXPECT_NEAR(dot(ls->wi, normalize(Vec3(0, 1, 1))), 1.0f, 1e-6f);
    sun.preprocess(Bounds3(Vec3(-1, -1, -1), Vec3(1, 1, 1)));
    EXPECT_NEAR(sun.power(), kPi * 3.0 * 3.0, 1e-4); // π r² E with r² = 3
    EXPECT_THROW(DistantLight({0, 0, 0}, Rgb(1)), Error);
}

} // namespace
} // namespace lumis
