// White balance (math/white_balance.h): the illuminant's chromaticity against published CIE
// values, the Bradford adaptation against Lindbloom's published matrix, and the balanced light
// coming out grey. All checks are deterministic.
#include <gtest/gtest.h>

#include "lumis/math/blackbody.h"
#include "lumis/math/cie.h"
#include "lumis/math/error.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/math/white_balance.h"

namespace lumis {
namespace {

// CIE 15:2004 table T.3: D65 (x, y) = (0.31272, 0.32903) at 6504 K, D50 (0.34567, 0.35851) at
// 5003 K; pbrt-v4's temperature correction (× 1.4388 / 1.4380) makes 6500 and 5000 those CCTs
// to within 1.5 K. The Planckian locus at 3000 K: (0.43693, 0.40407) (Wyszecki & Stiles,
// table 1(3.11)), a blackbody below 4000 K being what pbrt-v4 uses there.
TEST(WhiteBalance, ChromaticitiesAreTheCiesIlluminants) {
    const auto d65 = white_balance_chromaticity(6500), d50 = white_balance_chromaticity(5000);
    EXPECT_NEAR(d65[0], 0.31272, 2e-4);
    EXPECT_NEAR(d65[1], 0.32903, 2e-4);
    EXPECT_NEAR(d50[0], 0.34567, 2e-4);
    EXPECT_NEAR(d50[1], 0.35851, 2e-4);
    const auto a = white_balance_chromaticity(3000);
    EXPECT_NEAR(a[0], 0.43693, 1e-3);
    EXPECT_NEAR(a[1], 0.40407, 1e-3);
    EXPECT_THROW(white_balance_chromaticity(0), Error);
}

// Lindbloom's Bradford matrix from D65 to D50 (brucelindbloom.com, "Chromatic Adaptation"),
// from the whites (0.95047, 1, 1.08883) and (0.96422, 1, 0.82521).
TEST(WhiteBalance, BradfordMatchesThePublishedD65ToD50Matrix) {
    const double published[3][3] = {{1.0478112, 0.0228866, -0.0501270},
                                    {0.0295424, 0.9904844, -0.0170491},
                                    {-0.0092345, 0.0150436, 0.7521316}};
    const auto xy = [](double x, double y, double z) {
        return std::array<double, 2>{x / (x + y + z), y / (x + y + z)};
    };
    const Matrix3 m = bradford_adaptation(xy(0.95047, 1, 1.08883), xy(0.96422, 1, 0.82521));
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(m[i][j], published[i][j], 1e-5) << i << j;
    const Matrix3 same = bradford_adaptation({0.3127, 0.329}, {0.3127, 0.329});
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(same[i][j], i == j ? 1.0 : 0.0, 1e-12);
}

// The point of white balance: a light of the balanced temperature comes out grey, keeping its
// luminance to within the adaptation's change of Y (Bradford keeps Y of the white: 1e-3 here).
TEST(WhiteBalance, TheBalancedLightComesOutGrey) {
    for (const double kelvin : {2500.0, 3000.0, 5000.0, 6500.0, 9000.0}) {
        Rgb light;
        if (kelvin * 1.4388 / 1.4380 < 4000) {
            light = illuminant_to_rgb(blackbody_spectrum(kelvin * 1.4388 / 1.4380));
        } else { // the daylight chromaticity at luminance 1, in linear sRGB
            const auto c = white_balance_chromaticity(kelvin);
            const cie::Xyz xyz{c[0] / c[1], 1, (1 - c[0] - c[1]) / c[1]};
            const auto rgb = cie::xyz_to_linear_srgb(xyz);
            light = Rgb(float(rgb[0]), float(rgb[1]), float(rgb[2]));
        }
        const Rgb grey = srgb_white_balance(kelvin) * light;
        EXPECT_NEAR(grey.r / grey.g, 1.0, 1e-3) << kelvin;
        EXPECT_NEAR(grey.b / grey.g, 1.0, 1e-3) << kelvin;
        EXPECT_NEAR(grey.luminance(), light.luminance(), 2e-3 * light.luminance()) << kelvin;
    }
    // Warm light balanced toward D65 loses red and gains blue.
    const Rgb white = srgb_white_balance(3000) * Rgb(1, 1, 1);
    EXPECT_LT(white.r, 1.0f);
    EXPECT_GT(white.b, 1.0f);
}

} // namespace
} // namespace lumis
