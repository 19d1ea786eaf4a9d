// Image textures through OpenImageIO's texture system, on small images the tests write: the
// texel values of an 8-bit PNG under each encoding, of float EXR and PFM files (never decoded),
// each wrap mode, bilinear interpolation, MIP-mapping under a wide footprint, the image's
// orientation (t up, as in pbrt-v4) and scale/invert, and a clear error for a missing file.
#include <gtest/gtest.h>

#include <cmath>

#include "image/texel_checks.h"
#include "lumis/image/exr_io.h"
#include "lumis/image/image8.h"
#include "lumis/image/pfm_io.h"
#include "lumis/image/png_io.h"
#include "lumis/image/texture_file.h"
#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"
#include "lumis/textures/image_texture.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

class ImageTextureTest : public testing_support::TempDirTest {
  protected:
    // A 4 × 2 PNG: red codes 0, 64, 128, 255 along the top row, 10, 20, 30, 40 along the bottom;
    // green 200 everywhere, blue the column index.
    std::string png() {
        Image8 im(4, 2);
        const uint8_t top[4] = {0, 64, 128, 255}, bottom[4] = {10, 20, 30, 40};
        for (int x = 0; x < 4; ++x) {
            im.set(x, 0, top[x], 200, uint8_t(x));
            im.set(x, 1, bottom[x], 200, uint8_t(x));
        }
        const std::string path = file("t.png");
        write_png8(path, im);
        return path;
    }
    // A 4 × 2 float image with values above 1: texel (x, y) = (x + 1.5, 10 y, 0.25).
    Image float_image() {
        Image im(4, 2);
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 4; ++x) im.at(x, y) = Rgb(x + 1.5f, 10.0f * y, 0.25f);
        return im;
    }
    static TextureLookup texel(int x, int y, int w = 4, int h = 2) {
        return {(x + 0.5f) / w, (y + 0.5f) / h};
    }
};

TEST_F(ImageTextureTest, EightBitTexelsDecodeByTheirEncoding) {
    const std::string path = png();
    TextureFileOptions o;
    o.filter = TextureFilter::point;
    o.encoding = color_encoding_from_name("sRGB");
    const TextureFile srgb(path, o);
    EXPECT_EQ(srgb.width(), 4);
    EXPECT_EQ(srgb.height(), 2);
    EXPECT_NEAR(srgb.rgb(texel(1, 0)).r, srgb_decode(64 / 255.0f), 1e-5);
    EXPECT_NEAR(srgb.rgb(texel(2, 0)).r, srgb_decode(128 / 255.0f), 1e-5);
    EXPECT_NEAR(srgb.rgb(texel(3, 1)).r, srgb_decode(40 / 255.0f), 1e-5);
    EXPECT_NEAR(srgb.rgb(texel(0, 1)).g, srgb_decode(200 / 255.0f), 1e-5);
    o.encoding = color_encoding_from_name("linear");
    const TextureFile linear(path, o);
    EXPECT_NEAR(linear.rgb(texel(1, 0)).r, 64 / 255.0f, 1e-5);
    EXPECT_NEAR(linear.first_channel(texel(3, 0)), 1.0f, 1e-5);
    EXPECT_NEAR(linear.rgb(texel(2, 1)).b, 2 / 255.0f, 1e-5);
    o.encoding = color_encoding_from_name("gamma 2.2");
    const TextureFile gamma(path, o);
    EXPECT_NEAR(gamma.rgb(texel(2, 0)).r, std::pow(128 / 255.0f, 2.2f), 1e-5);
}

TEST_F(ImageTextureTest, FloatTexelsAreLinearWhateverTheEncoding) {
    write_exr(file("t.exr"), float_image());
    write_pfm(file("t.pfm"), float_image());
    for (const char* name : {"t.exr", "t.pfm"}) {
        TextureFileOptions o;
        o.filter = TextureFilter::point;
        o.encoding = color_encoding_from_name("sRGB"); // ignored for float data
        const TextureFile t(file(name), o);
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 4; ++x) {
                const Rgb v = t.rgb(texel(x, y));
                EXPECT_NEAR(v.r, x + 1.5f, 1e-4) << name << " " << x << "," << y;
                EXPECT_NEAR(v.g, 10.0f * y, 1e-4) << name << " " << x << "," << y;
                EXPECT_NEAR(v.b, 0.25f, 1e-5) << name;
            }
    }
}

TEST_F(ImageTextureTest, WrapModesDecideOutsideTheImage) {
    write_exr(file("t.exr"), float_image());
    // One texel beyond the right edge, and one beyond the top, at texel centres.
    const TextureLookup right = {1 + 0.5f / 4, 0.25f}, above = {0.125f, -0.25f};
    TextureFileOptions o;
    o.wrap = TextureWrap::repeat;
    const TextureFile repeat(file("t.exr"), o);
    EXPECT_NEAR(repeat.rgb(right).r, 1.5f, 1e-4);  // texel (0, 0)
    EXPECT_NEAR(repeat.rgb(above).g, 10.0f, 1e-4); // texel (0, 1)
    o.wrap = TextureWrap::clamp;
    const TextureFile clamp(file("t.exr"), o);
    EXPECT_NEAR(clamp.rgb(right).r, 4.5f, 1e-4); // texel (3, 0)
    EXPECT_NEAR(clamp.rgb(above).g, 0.0f, 1e-4); // texel (0, 0)
    o.wrap = TextureWrap::black;
    const TextureFile black(file("t.exr"), o);
    EXPECT_EQ(black.rgb(right).r, 0);
    EXPECT_EQ(black.rgb(above).b, 0);
    EXPECT_NEAR(black.rgb(texel(3, 0)).r, 4.5f, 1e-4); // inside, unchanged
}

TEST_F(ImageTextureTest, BilinearInterpolatesBetweenTexelCentres) {
    write_exr(file("t.exr"), float_image());
    const TextureFile t(file("t.exr"), {}); // pbrt-v4's default: bilinear
    // A quarter of the way from texel (1, 0) to (2, 0), and halfway down to row 1.
    const Rgb v = t.rgb({(1.5f + 0.25f) / 4, 0.5f});
    EXPECT_NEAR(v.r, 2.5f + 0.25f, 1e-4);
    EXPECT_NEAR(v.g, 5.0f, 1e-4);
}

TEST_F(ImageTextureTest, AWideFootprintReadsACoarseMipLevel) {
    // 16 × 16 texels alternating 0 and 255 (linear): a footprint of the whole image averages
    // them to ½, the finest level gives the texel itself.
    write_png8(file("checks.png"), testing_support::texel_checks(16));
    TextureFileOptions o;
    o.encoding = color_encoding_from_name("linear");
    for (TextureFilter f :
         {TextureFilter::bilinear, TextureFilter::trilinear, TextureFilter::ewa}) {
        o.filter = f;
        const TextureFile t(file("checks.png"), o);
        EXPECT_NEAR(t.first_channel(texel(1, 0, 16, 16)), 1.0f, 1e-4) << int(f);
        TextureLookup wide = texel(1, 0, 16, 16);
        wide.dsdx = wide.dtdy = 1;
        EXPECT_NEAR(t.first_channel(wide), 0.5f, 0.05f) << int(f);
    }
}

TEST_F(ImageTextureTest, TheMipLevelIsPbrtV4s) {
    // 64² texels alternating 0 and 1: level 0 gives a texel's own value, every coarser level ½.
    // pbrt-v4 with a footprint of w texels: bilinear reads level ⌊1 + log2 w⌋ (0 for w = 0.9,
    // 1 for w = 1.2); trilinear blends levels 0 and 1 by 1 + log2 w (w = 0.75: 0.58 of level 1,
    // a value of 0.71).
    write_png8(file("c.png"), testing_support::texel_checks(64));
    const auto at = [](float w) {
        TextureLookup l = texel(1, 0, 64, 64); // a texel of value 1
        l.dsdx = l.dtdy = w / 64;
        return l;
    };
    TextureFileOptions o;
    o.encoding = color_encoding_from_name("linear");
    const TextureFile bilinear(file("c.png"), o);
    EXPECT_NEAR(bilinear.first_channel(at(0.9f)), 1.0f, 1e-3);
    EXPECT_NEAR(bilinear.first_channel(at(1.2f)), 0.5f, 1e-2);
    o.filter = TextureFilter::trilinear;
    const TextureFile trilinear(file("c.png"), o);
    EXPECT_NEAR(trilinear.first_channel(at(0.75f)), 1 - 0.5f * (1 + std::log2(0.75f)), 0.05f);
}

TEST_F(ImageTextureTest, ImageTextureRunsTUpAndScalesAndInverts) {
    const std::string path = png();
    TextureFileOptions o;
    o.filter = TextureFilter::point;
    o.encoding = color_encoding_from_name("linear");
    const auto f = std::make_shared<TextureFile>(path, o);
    TextureEvalContext c;
    c.uv = {0.375f, 0.75f}; // column 1, the upper half of the image: the top row
    ImageTextureParams p;
    EXPECT_NEAR(ImageTexture<Rgb>(f, p).evaluate(c).r, 64 / 255.0f, 1e-5);
    c.uv = {0.375f, 0.25f}; // the bottom row
    EXPECT_NEAR(ImageTexture<float>(f, p).evaluate(c), 20 / 255.0f, 1e-5);
    p.scale = 2;
    p.invert = true;
    EXPECT_NEAR(ImageTexture<float>(f, p).evaluate(c), 1 - 40 / 255.0f, 1e-5);
    c.uv = {0.875f, 0.75f}; // code 255: 1 − 2 < 0 → 0
    EXPECT_EQ(ImageTexture<float>(f, p).evaluate(c), 0);
}

// Image textures stay RGB in spectral mode, lifted by the role of the parameter that reads them,
// as pbrt-v4 lifts texels: a reflectance through the bounded (albedo) spectrum of the texel
// clamped to [0, 1], an η or k through the unbounded one of the texel as it is.
TEST_F(ImageTextureTest, SpectralModeLiftsTexelsByTheirRole) {
    write_exr(file("t.exr"), float_image());
    TextureFileOptions o;
    o.filter = TextureFilter::point;
    const auto f = std::make_shared<TextureFile>(file("t.exr"), o);
    const ImageTexture<Rgb> tex(f, ImageTextureParams{});
    TextureEvalContext c;
    c.uv = {0.375f, 0.75f}; // texel (1, 0), the top row: (2.5, 0, 0.25) as t runs up
    const Rgb v = tex.evaluate(c);
    ASSERT_GT(v.max_component(), 1);
    const SampledWavelengths lambda = SampledWavelengths::sample_visible(0.41f);
    const Spectrum bounded = tex.at_wavelengths(c, lambda, ColorRole::reflectance);
    const Spectrum unbounded = tex.at_wavelengths(c, lambda, ColorRole::unbounded);
    const Rgb clamped(std::min(v.r, 1.f), std::min(v.g, 1.f), std::min(v.b, 1.f));
    EXPECT_EQ(bounded, to_spectrum(clamped, lambda, ColorRole::reflectance));
    EXPECT_EQ(unbounded, to_spectrum(v, lambda, ColorRole::unbounded));
    for (int i = 0; i < kSpectrumSamples; ++i) {
        EXPECT_LE(bounded[i], 1) << "a reflectance is bounded";
        EXPECT_NE(bounded[i], unbounded[i]);
    }
    EXPECT_GT(unbounded.max_component(), 1);
}

TEST_F(ImageTextureTest, BadInputThrowsNamingTheFile) {
    try {
        TextureFile(file("missing.png"), {});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
    }
    EXPECT_THROW(color_encoding_from_name("gamma -1"), Error);
    EXPECT_THROW(color_encoding_from_name("srgb"), Error);
    EXPECT_THROW(texture_wrap_from_name("mirror"), Error);
    EXPECT_THROW(texture_filter_from_name("gaussian"), Error);
}

} // namespace
} // namespace lumis
