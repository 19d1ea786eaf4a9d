// Planck's law against a hand value and Wien's peak, and blackbody_rgb against the Planckian
// locus (Kim et al.'s cubic fit, independent of our tables), its luminance and its hue.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/math/blackbody.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

TEST(Blackbody, PlanckMatchesAHandValue) {
    // 2hc²/λ⁵ / (exp(hc/λkT) − 1) at 500 nm, 5000 K, by hand (Python, double): 1.21071906e13.
    EXPECT_NEAR(planck(500, 5000) / 1.2107190590398e13, 1, 1e-10);
    // Rayleigh–Jeans limit 2ckT/λ⁴ far in the infrared (relative error hc/2λkT ≈ 1.4e-6 here).
    const double l = 1; // 1 m
    EXPECT_NEAR(planck(l * 1e9, 5000) / (2 * kSpeedOfLight * kBoltzmann * 5000 / std::pow(l, 4)), 1,
                1e-5);
}

TEST(Blackbody, PeaksAtWiensWavelength) {
    for (double t : {3000.0, 5800.0, 9000.0}) {
        const double peak = wien_peak_nm(t);
        EXPECT_NEAR(peak, 2.897771955e6 / t, 1e-9);
        EXPECT_GT(planck(peak, t), planck(peak * 0.999, t));
        EXPECT_GT(planck(peak, t), planck(peak * 1.001, t));
        // pbrt-v4's normalised spectrum is 1 at the peak (when it lies in 360–830 nm).
        if (peak >= 360 && peak <= 830) {
            const auto s = blackbody_spectrum(t);
            EXPECT_NEAR(s(std::round(peak)), 1, 1e-5);
            EXPECT_LE(s(400), 1.0);
            EXPECT_LE(s(800), 1.0);
        }
    }
}

// Kim et al., "Design of advanced color temperature control system for HDTV applications",
// J. Korean Phys. Soc. 41 (2002): the Planckian locus (x, y) for 1667–25000 K.
std::pair<double, double> planckian_xy(double t) {
    const double x =
        t <= 4000 ? -0.2661239e9 / (t * t * t) - 0.2343589e6 / (t * t) + 0.8776956e3 / t + 0.179910
                  : -3.0258469e9 / (t * t * t) + 2.1070379e6 / (t * t) + 0.2226347e3 / t + 0.240390;
    const double y =
        t <= 2222   ? -1.1063814 * x * x * x - 1.34811020 * x * x + 2.18555832 * x - 0.20219683
        : t <= 4000 ? -0.9549476 * x * x * x - 1.37418593 * x * x + 2.09137015 * x - 0.16748867
                    : 3.0817580 * x * x * x - 5.87338670 * x * x + 3.75112997 * x - 0.37001483;
    return {x, y};
}

TEST(Blackbody, RgbLiesOnThePlanckianLocus) {
    for (double t : {2000.0, 3000.0, 4000.0, 6504.0, 10000.0}) {
        const Rgb c = blackbody_rgb(t);
        // Back to XYZ with the published sRGB → XYZ matrix (IEC 61966-2-1).
        const double x = 0.4124 * c.r + 0.3576 * c.g + 0.1805 * c.b;
        const double y = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
        const double z = 0.0193 * c.r + 0.1192 * c.g + 0.9505 * c.b;
        const auto [xc, yc] = planckian_xy(t);
        EXPECT_NEAR(x / (x + y + z), xc, 1e-3) << t << " K";
        EXPECT_NEAR(y / (x + y + z), yc, 1e-3) << t << " K";
    }
}

TEST(Blackbody, LuminanceIsOne) {
    for (double t : {1500.0, 2000.0, 6504.0, 10000.0, 20000.0})
        EXPECT_NEAR(blackbody_rgb(t).luminance(), 1, 1e-4) << t << " K";
}

TEST(Blackbody, HuesFromRedToBlue) {
    // 6504 K is D65's correlated colour temperature, but D65 lies off the Planckian locus
    // (Δuv ≈ 0.003): the blackbody is (1.043, 0.984, 1.036), white within 5%, not 2%.
    const Rgb white = blackbody_rgb(6504);
    EXPECT_NEAR(white.r, 1, 0.05);
    EXPECT_NEAR(white.g, 1, 0.05);
    EXPECT_NEAR(white.b, 1, 0.05);
    const Rgb red = blackbody_rgb(2000);
    EXPECT_GT(red.r, red.g);
    EXPECT_GT(red.g, red.b);
    const Rgb blue = blackbody_rgb(10000);
    EXPECT_GT(blue.b, blue.g);
    EXPECT_GT(blue.g, blue.r);
}

TEST(Blackbody, NonPositiveTemperaturesAreErrors) {
    EXPECT_THROW(blackbody_rgb(0), Error);
    EXPECT_THROW(blackbody_rgb(-300), Error);
    EXPECT_THROW(planck(500, NAN), Error);
}

} // namespace
} // namespace lumis
