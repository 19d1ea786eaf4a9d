// The two reductions of spectrum_to_rgb.h. Reflectances: a constant spectrum c gives exactly
// (c, c, c); the reduction is the D65-lit colour (checked against the illuminant reduction of
// s · D65, and pinned for copper, whose red is where a dropped D65 weight shows most). Lights:
// luminance 1, scale-free, and D65 and illuminant A land on their published chromaticities.
// The veach-mis scene's copper RGB is pbrt-v3's equal-energy reduction of the same tables; the
// test reproduces it to 1e-3 from our CMFs and matrix, which checks both independently.
#include <gtest/gtest.h>

#include <vector>

#include "lumis/math/cie.h"
#include "lumis/math/named_spectra.h"
#include "lumis/math/spectrum_to_rgb.h"

namespace lumis {
namespace {

void expect_rgb_near(Rgb got, Rgb want, double tolerance) {
    EXPECT_NEAR(got.r, want.r, tolerance) << "red";
    EXPECT_NEAR(got.g, want.g, tolerance) << "green";
    EXPECT_NEAR(got.b, want.b, tolerance) << "blue";
}

// s · D65 sampled at every nm of the integration grid (so the product is exact there).
PiecewiseLinearSpectrum lit_by_d65(const PiecewiseLinearSpectrum& s) {
    std::vector<double> l, v;
    for (int nm = cie::kLambdaMin; nm <= cie::kLambdaMax; ++nm) {
        l.push_back(nm);
        v.push_back(s(nm) * cie::tables().d65(nm));
    }
    return PiecewiseLinearSpectrum(l, v);
}

// A test spectrum with structure across the visible range.
const PiecewiseLinearSpectrum kRamp =
    PiecewiseLinearSpectrum::from_pairs({380, 0.1, 480, 0.8, 560, 0.3, 650, 0.9, 780, 0.5}, "ramp");

TEST(SpectrumToRgb, ConstantReflectancesRoundTripExactly) {
    for (double c : {0.0, 0.18, 0.5, 1.0, 1.5168, 3.9}) {
        const Rgb rgb = reflectance_to_rgb(PiecewiseLinearSpectrum::constant(c));
        EXPECT_FLOAT_EQ(rgb.r, float(c));
        EXPECT_FLOAT_EQ(rgb.g, float(c));
        EXPECT_FLOAT_EQ(rgb.b, float(c));
    }
}

TEST(SpectrumToRgb, ReflectanceIsTheColourOfTheSurfaceLitByD65) {
    // reflectance_to_rgb(s) = M ∫ s D65 x̄ / ∫ D65 ȳ / c(1) and illuminant_to_rgb(s D65) =
    // M ∫ s D65 x̄ / ∫ s D65 ȳ: they differ by the luminance of s under D65 (c(1) = 1 to 4e-4).
    const Rgb refl = reflectance_to_rgb(kRamp);
    const Rgb light = illuminant_to_rgb(lit_by_d65(kRamp));
    expect_rgb_near(refl, light * refl.luminance(), 1e-3);
    // Not a grey: the D65 weighting matters here.
    EXPECT_GT(refl.max_component() - std::min(refl.r, std::min(refl.g, refl.b)), 0.05f);
}

TEST(SpectrumToRgb, ReflectanceIsLinear) {
    const Rgb one = reflectance_to_rgb(kRamp);
    const auto doubled_plus_one = PiecewiseLinearSpectrum::from_pairs(
        {380, 1.2, 480, 2.6, 560, 1.6, 650, 2.8, 780, 2.0}, "2 ramp + 1");
    expect_rgb_near(reflectance_to_rgb(doubled_plus_one), one * 2 + Rgb(1), 1e-5);
}

TEST(SpectrumToRgb, D65AsALightIsWhite) {
    expect_rgb_near(illuminant_to_rgb(cie::tables().d65), Rgb(1), 1e-3);
}

TEST(SpectrumToRgb, LightsHaveLuminanceOneWhateverTheirScale) {
    const Rgb rgb = illuminant_to_rgb(kRamp);
    EXPECT_NEAR(rgb.luminance(), 1, 1e-4);
    const auto scaled = PiecewiseLinearSpectrum::from_pairs(
        {380, 10, 480, 80, 560, 30, 650, 90, 780, 50}, "100 ramp");
    expect_rgb_near(illuminant_to_rgb(scaled), rgb, 1e-6);
    EXPECT_EQ(illuminant_to_rgb(PiecewiseLinearSpectrum::constant(0)), Rgb(0));
}

TEST(SpectrumToRgb, IlluminantAHasItsPublishedChromaticity) {
    // CIE illuminant A: x = 0.44757, y = 0.40745 (CIE 15:2004); its sRGB at Y = 1 is M XYZ.
    const double x = 0.44757, y = 0.40745;
    const auto want = cie::xyz_to_linear_srgb({x / y, 1, (1 - x - y) / y});
    expect_rgb_near(illuminant_to_rgb(cie::read_illuminant("CIE-A")),
                    Rgb(float(want[0]), float(want[1]), float(want[2])), 1e-3);
}

// pbrt-v3's reduction (the one the veach-mis scene's rgb came from): XYZ = ∫ s x̄ / ∫ ȳ, equal
// energy, no white normalisation.
Rgb equal_energy_rgb(const PiecewiseLinearSpectrum& s) {
    const cie::Tables& t = cie::tables();
    cie::Xyz xyz{};
    double y_integral = 0;
    for (int l = cie::kLambdaMin; l <= cie::kLambdaMax; ++l) {
        xyz[0] += s(l) * t.x_bar(l);
        xyz[1] += s(l) * t.y_bar(l);
        xyz[2] += s(l) * t.z_bar(l);
        y_integral += t.y_bar(l);
    }
    for (double& c : xyz) c /= y_integral;
    const auto rgb = cie::xyz_to_linear_srgb(xyz);
    return {float(rgb[0]), float(rgb[1]), float(rgb[2])};
}

TEST(SpectrumToRgb, VeachCopperIsPbrtV3sEqualEnergyReductionOfTheSameTables) {
    expect_rgb_near(equal_energy_rgb(*named_spectrum("metal-Cu-eta")),
                    Rgb(0.200438f, 0.924033f, 1.102212f), 1.5e-3);
    expect_rgb_near(equal_energy_rgb(*named_spectrum("metal-Cu-k")),
                    Rgb(3.912949f, 2.452848f, 2.142188f), 1.5e-3);
}

TEST(SpectrumToRgb, CopperUnderD65) {
    // Ours against the veach-mis rgb: green and blue within 15%, but red is half of it (0.105
    // against 0.200): η_Cu falls from 1.2 to 0.2 across the spectrum and the red CMF of sRGB is
    // negative at 440–540 nm, so red is sensitive to the weighting (D65 vs equal energy) and to
    // c(1) (equal energy's "white" is (1.20, 0.95, 0.91) in sRGB).
    const Rgb eta = reflectance_to_rgb(*named_spectrum("metal-Cu-eta"));
    const Rgb k = reflectance_to_rgb(*named_spectrum("metal-Cu-k"));
    EXPECT_NEAR(eta.g, 0.924033, 0.15 * 0.924033);
    EXPECT_NEAR(eta.b, 1.102212, 0.15 * 1.102212);
    EXPECT_NEAR(k.r, 3.912949, 0.20 * 3.912949);
    EXPECT_NEAR(k.g, 2.452848, 0.15 * 2.452848);
    EXPECT_NEAR(k.b, 2.142188, 0.15 * 2.142188);
    // Pinned (this implementation, 1 nm trapezoid): a dropped D65 weight moves red by 60%.
    expect_rgb_near(eta, Rgb(0.10509f, 0.97784f, 1.20464f), 2e-4);
    expect_rgb_near(k, Rgb(3.27353f, 2.59259f, 2.36921f), 2e-4);
}

} // namespace
} // namespace lumis
