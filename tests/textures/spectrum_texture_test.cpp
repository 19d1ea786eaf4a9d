// Spectrum textures in spectral mode (textures/texture.h, at_wavelengths): a scene spectrum
// (scene_spectrum_texture.h) reads its table at each wavelength, exactly, and its RGB reduction in
// RGB mode; an RGB constant is lifted by the role of the parameter; scale, mix, checkerboard and
// directionmix combine their inputs' values at the wavelengths (pbrt-v4's SpectrumTextures), so a
// mix of a spectrum and an RGB is the mix of the table and the lifted colour, not the lift of the
// mixed RGB; bilerp lifts each corner. has_spectrum() follows the inputs.
#include <gtest/gtest.h>

#include <memory>

#include "lumis/math/named_spectra.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/textures/bilerp_texture.h"
#include "lumis/textures/checkerboard_texture.h"
#include "lumis/textures/mix_texture.h"
#include "lumis/textures/scale_texture.h"
#include "lumis/textures/scene_spectrum_texture.h"

namespace lumis {
namespace {

const SampledWavelengths kLambda = SampledWavelengths::sample_visible(0.17f);

// A spiky reflectance: 0.9 from 530 to 560 nm, 0.05 elsewhere (5 nm ramps).
std::shared_ptr<const SceneSpectrumTexture> spike() {
    const auto table =
        std::make_shared<const PiecewiseLinearSpectrum>(PiecewiseLinearSpectrum::from_pairs(
            {360, 0.05, 525, 0.05, 530, 0.9, 560, 0.9, 565, 0.05, 830, 0.05}, "spike"));
    return std::make_shared<SceneSpectrumTexture>(SceneSpectrum(table), reflectance_to_rgb(*table));
}

Spectrum table_at(const SceneSpectrumTexture& t, const SampledWavelengths& lambda) {
    Spectrum s;
    for (int i = 0; i < kSpectrumSamples; ++i) s[i] = t.spectrum()(lambda.lambda(i));
    return s;
}

TEST(SpectrumTexture, SceneSpectrumReadsItsTableAndItsReductionInRgb) {
    const auto s = spike();
    EXPECT_TRUE(s->is_constant());
    EXPECT_TRUE(s->has_spectrum());
    EXPECT_EQ(s->evaluate({}), reflectance_to_rgb(s->spectrum().table()));
    // A wavelength in the spike and one outside it.
    const SampledWavelengths lambda = SampledWavelengths::sample_visible(0.5f);
    const Spectrum v = s->at_wavelengths({}, lambda, ColorRole::reflectance);
    for (int i = 0; i < kSpectrumSamples; ++i) {
        const float l = lambda.lambda(i);
        EXPECT_EQ(v[i], float(s->spectrum().table()(l))) << l << " nm";
    }
    // The table's values are not those of the lift of its RGB.
    const Spectrum lifted = to_spectrum(s->evaluate({}), kLambda, ColorRole::reflectance);
    const Spectrum exact = s->at_wavelengths({}, kLambda, ColorRole::reflectance);
    float diff = 0;
    for (int i = 0; i < kSpectrumSamples; ++i)
        diff = std::max(diff, std::abs(lifted[i] - exact[i]));
    EXPECT_GT(diff, 0.05f);
}

TEST(SpectrumTexture, RgbConstantsAreLiftedByTheirRole) {
    const auto c = constant_texture(Rgb(1.4f, 0.3f, 0.2f));
    EXPECT_FALSE(c->has_spectrum());
    EXPECT_EQ(c->at_wavelengths({}, kLambda, ColorRole::reflectance),
              to_spectrum(Rgb(1, 0.3f, 0.2f), kLambda, ColorRole::reflectance));
    EXPECT_EQ(c->at_wavelengths({}, kLambda, ColorRole::unbounded),
              to_spectrum(Rgb(1.4f, 0.3f, 0.2f), kLambda, ColorRole::unbounded));
}

TEST(SpectrumTexture, CombinatorsCombineTheirInputsAtTheWavelengths) {
    const auto s = spike();
    const Rgb red(0.8f, 0.1f, 0.1f);
    const auto r = constant_texture(red);
    const Spectrum sv = table_at(*s, kLambda);
    const Spectrum rv = to_spectrum(red, kLambda, ColorRole::reflectance);
    const auto role = ColorRole::reflectance;

    const ScaleTexture<Rgb> scaled(s, constant_texture(0.5f));
    EXPECT_TRUE(scaled.has_spectrum());
    EXPECT_EQ(scaled.at_wavelengths({}, kLambda, role), sv * 0.5f);
    EXPECT_EQ(scaled.evaluate({}), s->evaluate({}) * 0.5f); // RGB mode: the reduction, scaled

    const MixTexture<Rgb> mix(s, r, constant_texture(0.25f));
    EXPECT_TRUE(mix.has_spectrum());
    EXPECT_EQ(mix.at_wavelengths({}, kLambda, role), sv * 0.75f + rv * 0.25f);

    const DirectionMixTexture<Rgb> dmix(s, r, Vec3(0, 0, 1));
    TextureEvalContext tilted;
    tilted.n = normalize(Vec3(0, 0.6f, 0.8f));
    const float a = std::abs(dot(tilted.n, Vec3(0, 0, 1)));
    const Spectrum d = dmix.at_wavelengths(tilted, kLambda, role);
    const Spectrum expected = sv * a + rv * (1 - a);
    for (int i = 0; i < kSpectrumSamples; ++i) EXPECT_FLOAT_EQ(d[i], expected[i]);

    // Checkerboard: tex1 on even squares (s + t), tex2 on odd ones; no footprint, point values.
    const CheckerboardTexture<Rgb> checks(TextureMapping2D::uv(1, 1, 0, 0), s, r);
    EXPECT_TRUE(checks.has_spectrum());
    TextureEvalContext even, odd;
    even.uv = {0.5f, 0.5f}, odd.uv = {1.5f, 0.5f};
    EXPECT_EQ(checks.at_wavelengths(even, kLambda, role), sv);
    EXPECT_EQ(checks.at_wavelengths(odd, kLambda, role), rv);

    // Without a spectrum anywhere, nothing claims one.
    EXPECT_FALSE(MixTexture<Rgb>(r, r, constant_texture(0.5f)).has_spectrum());
    EXPECT_FALSE(ScaleTexture<Rgb>(r, constant_texture(2.0f)).has_spectrum());
}

TEST(SpectrumTexture, BilerpLiftsEachCorner) {
    const Rgb c00(1, 0, 0), c01(0, 1, 0), c10(0, 0, 1), c11(0.5f, 0.5f, 0.5f);
    const BilerpTexture<Rgb> t(TextureMapping2D::uv(1, 1, 0, 0), c00, c01, c10, c11);
    TextureEvalContext c;
    c.uv = {0.25f, 0.5f};
    const auto lift = [](Rgb v) { return to_spectrum(v, kLambda, ColorRole::reflectance); };
    const Spectrum expected = lift(c00) * (0.75f * 0.5f) + lift(c10) * (0.25f * 0.5f) +
                              lift(c01) * (0.75f * 0.5f) + lift(c11) * (0.25f * 0.5f);
    const Spectrum v = t.at_wavelengths(c, kLambda, ColorRole::reflectance);
    for (int i = 0; i < kSpectrumSamples; ++i) EXPECT_FLOAT_EQ(v[i], expected[i]);
    // Not the lift of the interpolated RGB, which is a less saturated colour.
    EXPECT_NE(v, lift(t.evaluate(c)));
}

} // namespace
} // namespace lumis
