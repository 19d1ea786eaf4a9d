// The RGB → spectrum uplift (Jakob & Hanika 2019, math/rgb_to_spectrum_table.h, rgb_spectra.h):
// greys give constant spectra exactly; every colour of a grid of the sRGB reflectance gamut comes
// back through the reflectance reduction (spectrum_to_rgb.h) within 1e-3; the interpolated table
// alone stays within its documented bound; unbounded colours scale; the illuminant of white is
// D65 at luminance 1; the table file round-trips and a bad one is a clear lumis::Error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "lumis/math/cie.h"
#include "lumis/math/error.h"
#include "lumis/math/rgb_spectra.h"
#include "lumis/math/rgb_to_spectrum_table.h"
#include "lumis/math/spectrum_to_rgb.h"

namespace lumis {
namespace {

// ρ(s): the reflectance reduction of a spectrum given as a function of λ (nm).
template <typename F>
Rgb reflectance_of(const F& s) {
    const auto& w = reflectance_weights();
    double rgb[3] = {0, 0, 0};
    for (int n = 0; n < cie::kSamples; ++n) {
        const double v = s(float(cie::kLambdaMin + n));
        for (int c = 0; c < 3; ++c) rgb[c] += w[c][n] * v;
    }
    return {float(rgb[0]), float(rgb[1]), float(rgb[2])};
}

float max_difference(Rgb a, Rgb b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

// The colours of an n³ grid of [0, 1]³.
std::vector<Rgb> gamut_grid(int n) {
    std::vector<Rgb> out;
    for (int r = 0; r < n; ++r)
        for (int g = 0; g < n; ++g)
            for (int b = 0; b < n; ++b) out.push_back(Rgb(r, g, b) / float(n - 1));
    return out;
}

TEST(RgbToSpectrum, GreysGiveConstantSpectra) {
    for (float v : {0.0f, 0.05f, 0.18f, 0.5f, 0.9f, 1.0f}) {
        const RgbAlbedoSpectrum s{Rgb(v)};
        for (float l = 360; l <= 830; l += 10) ASSERT_NEAR(s(l), v, 1e-6) << v << " at " << l;
        const RgbSigmoidPolynomial p = RgbToSpectrumTable::srgb()(Rgb(v));
        EXPECT_EQ(p.c0, 0);
        EXPECT_EQ(p.c1, 0);
    }
    const RgbUnboundedSpectrum u(Rgb(3.5f));
    for (float l = 360; l <= 830; l += 10) ASSERT_NEAR(u(l), 3.5f, 1e-5);
}

TEST(RgbToSpectrum, FittedRoundTripIsWithin1e3OverTheGamut) {
    // 21³ colours, corners and faces of the cube included. Measured worst: see design.md.
    float worst = 0;
    Rgb worst_colour;
    for (Rgb c : gamut_grid(21)) {
        const float e = max_difference(reflectance_of(RgbAlbedoSpectrum(c)), c);
        if (e > worst) worst = e, worst_colour = c;
    }
    std::printf("fitted round trip, worst over 21³: %.2e at (%g, %g, %g)\n", worst, worst_colour.r,
                worst_colour.g, worst_colour.b);
    EXPECT_LT(worst, 1e-3);
}

TEST(RgbToSpectrum, InterpolatedTableStaysWithinItsBound) {
    // The table alone (texels): the bound of rgb_to_spectrum_table.h, and most colours far
    // closer (the error concentrates near white).
    const RgbToSpectrumTable& table = RgbToSpectrumTable::srgb();
    float worst = 0;
    int within = 0;
    const auto grid = gamut_grid(21);
    for (Rgb c : grid) {
        const RgbSigmoidPolynomial p = table(c);
        const float e = max_difference(reflectance_of(p), c);
        worst = std::max(worst, e);
        within += e < 5e-3;
    }
    std::printf("interpolated table (n = %d), worst over 21³: %.2e, %.1f%% within 5e-3\n",
                table.resolution(), worst, 100.0 * within / grid.size());
    EXPECT_LT(worst, 2e-2);
    EXPECT_GT(within, 0.9 * grid.size());
}

TEST(RgbToSpectrum, AlbedoSpectraAreReflectances) {
    for (Rgb c : gamut_grid(6)) {
        const RgbAlbedoSpectrum s(c);
        for (float l = 360; l <= 830; l += 5) {
            ASSERT_GE(s(l), 0) << c.r << " " << c.g << " " << c.b;
            ASSERT_LE(s(l), 1);
        }
        EXPECT_LE(s.polynomial().max_value(), 1);
    }
}

TEST(RgbToSpectrum, UnboundedColoursScaleAndRoundTrip) {
    for (Rgb c : {Rgb(2.0f, 1.0f, 0.5f), Rgb(0.1f, 0.4f, 0.2f), Rgb(7, 0, 3)}) {
        const Rgb back = reflectance_of(RgbUnboundedSpectrum(c));
        EXPECT_LT(max_difference(back, c), 1e-3 * c.max_component());
        // The shape is that of c / 2m, the scale 2m: twice the colour is twice the spectrum.
        const RgbUnboundedSpectrum once(c), twice(c * 2);
        for (float l = 400; l <= 800; l += 50) EXPECT_NEAR(twice(l), 2 * once(l), 1e-5 * twice(l));
    }
    const RgbUnboundedSpectrum black(Rgb(0));
    EXPECT_EQ(black(550), 0);
}

TEST(RgbToSpectrum, IlluminantOfWhiteIsD65AtLuminanceOne) {
    const RgbIlluminantSpectrum white(Rgb(1));
    const cie::Tables& t = cie::tables();
    double xyz[3] = {0, 0, 0};
    for (int n = 0; n < cie::kSamples; ++n) {
        const double l = cie::kLambdaMin + n, w = n == 0 || n == cie::kSamples - 1 ? 0.5 : 1;
        const double v = w * white(float(l));
        xyz[0] += v * t.x_bar(l), xyz[1] += v * t.y_bar(l), xyz[2] += v * t.z_bar(l);
    }
    const double sum = xyz[0] + xyz[1] + xyz[2];
    // D65's chromaticity (CIE 15:2004, 2° observer): (0.31271, 0.32902).
    EXPECT_NEAR(xyz[0] / sum, 0.31271, 2e-4);
    EXPECT_NEAR(xyz[1] / sum, 0.32902, 2e-4);
    EXPECT_NEAR(xyz[1], 1, 1e-5);
    // A coloured light keeps its colour: the RGB of its spectrum over its luminance ≈ c / Y(c).
    const Rgb c(0.8f, 0.3f, 0.1f);
    const RgbIlluminantSpectrum light(c);
    double cxyz[3] = {0, 0, 0};
    for (int n = 0; n < cie::kSamples; ++n) {
        const double l = cie::kLambdaMin + n, w = n == 0 || n == cie::kSamples - 1 ? 0.5 : 1;
        const double v = w * light(float(l));
        cxyz[0] += v * t.x_bar(l), cxyz[1] += v * t.y_bar(l), cxyz[2] += v * t.z_bar(l);
    }
    const auto rgb = cie::xyz_to_linear_srgb({cxyz[0], cxyz[1], cxyz[2]});
    EXPECT_NEAR(rgb[0], c.r, 2e-3);
    EXPECT_NEAR(rgb[1], c.g, 2e-3);
    EXPECT_NEAR(rgb[2], c.b, 2e-3);
}

TEST(RgbToSpectrum, SigmoidPolynomialMaximum) {
    // A dip (c0 > 0) peaks at an end; a bump (c0 < 0) at its vertex, here 550 nm.
    const RgbSigmoidPolynomial bump{-1e-4f, 2 * 550e-4f, -550 * 550e-4f + 1};
    EXPECT_NEAR(bump.max_value(), sigmoid(1), 1e-5);
    const RgbSigmoidPolynomial dip{1e-4f, -2 * 550e-4f, 550 * 550e-4f};
    EXPECT_NEAR(dip.max_value(), std::max(dip(360), dip(830)), 1e-6);
    EXPECT_EQ(sigmoid(INFINITY), 1);
    EXPECT_EQ(sigmoid(-INFINITY), 0);
}

TEST(RgbToSpectrum, PerEvaluationLiftIsTheInterpolatedSpectrumCachedOrNot) {
    const SampledWavelengths w = SampledWavelengths::sample_visible(0.3f);
    // More colours than the cache has slots, twice over: misses, hits and evictions.
    for (int pass = 0; pass < 2; ++pass)
        for (Rgb c : gamut_grid(6)) {
            const Rgb e = c * 3.0f;
            if (c.r == c.g && c.g == c.b) { // a grey skips the table: its spectrum is flat
                EXPECT_EQ(lift_interpolated(c, ColorRole::reflectance, w), Spectrum(c.r));
                EXPECT_EQ(lift_interpolated(e, ColorRole::unbounded, w), Spectrum(e.r));
                const Spectrum white = lift_interpolated(Rgb(1), ColorRole::illuminant, w);
                const Spectrum grey = lift_interpolated(e, ColorRole::illuminant, w);
                for (int i = 0; i < kSpectrumSamples; ++i) EXPECT_FLOAT_EQ(grey[i], e.r * white[i]);
                continue;
            }
            EXPECT_EQ(lift_interpolated(c, ColorRole::reflectance, w),
                      RgbAlbedoSpectrum(c, kInterpolated).sample(w));
            EXPECT_EQ(lift_interpolated(e, ColorRole::unbounded, w),
                      RgbUnboundedSpectrum(e, kInterpolated).sample(w));
            EXPECT_EQ(lift_interpolated(e, ColorRole::illuminant, w),
                      RgbIlluminantSpectrum(e, kInterpolated).sample(w));
        }
    // to_spectrum reads the mode: RGB lanes (G repeated) or the lifted spectrum.
    EXPECT_EQ(to_spectrum(Rgb(0.1f, 0.2f, 0.3f), SampledWavelengths::rgb()),
              Spectrum(0.1f, 0.2f, 0.3f, 0.2f));
    EXPECT_EQ(to_spectrum(Rgb(0.1f, 0.2f, 0.3f), w, ColorRole::illuminant),
              RgbIlluminantSpectrum(Rgb(0.1f, 0.2f, 0.3f), kInterpolated).sample(w));
}

class RgbTableFile : public ::testing::Test {
  protected:
    std::string path(const char* name) {
        return (std::filesystem::temp_directory_path() /
                (std::string("lumis_rgb_table_test_") + name))
            .string();
    }
};

TEST_F(RgbTableFile, WritesAndReadsTheSameTable) {
    const RgbToSpectrumTable small = RgbToSpectrumTable::fit(4);
    const std::string p = path("small.bin");
    small.write(p);
    const RgbToSpectrumTable back = RgbToSpectrumTable::read(p);
    EXPECT_EQ(back.resolution(), 4);
    for (Rgb c : gamut_grid(5)) {
        const RgbSigmoidPolynomial a = small(c), b = back(c);
        EXPECT_EQ(a.c0, b.c0);
        EXPECT_EQ(a.c1, b.c1);
        EXPECT_EQ(a.c2, b.c2);
    }
    std::filesystem::remove(p);
}

TEST_F(RgbTableFile, BadFilesAreErrorsNamingTheFile) {
    const std::string missing = path("missing.bin");
    std::filesystem::remove(missing);
    try {
        RgbToSpectrumTable::read(missing);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
    const std::string garbage = path("garbage.bin");
    std::ofstream(garbage) << "not a table";
    EXPECT_THROW(RgbToSpectrumTable::read(garbage), Error);
    // A real table cut short.
    const std::string cut = path("cut.bin");
    RgbToSpectrumTable::fit(3).write(cut);
    std::filesystem::resize_file(cut, std::filesystem::file_size(cut) - 4);
    EXPECT_THROW(RgbToSpectrumTable::read(cut), Error);
    EXPECT_THROW(RgbToSpectrumTable::fit(2), Error);
    std::filesystem::remove(garbage);
    std::filesystem::remove(cut);
}

} // namespace
} // namespace lumis
