#include "lumis/image/png_io.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <png.h>
#include <stdlib.h>

#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;

class PngIoTest : public testing_support::TempDirTest {};

TEST(Tonemap, SrgbCodesOfKnownValues) {
    EXPECT_EQ(linear_to_srgb8(0.0f), 0);
    EXPECT_EQ(linear_to_srgb8(1.0f), 255);
    EXPECT_EQ(linear_to_srgb8(0.5f), 188);      // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354
    EXPECT_EQ(linear_to_srgb8(0.2f), 124);      // 0.4845 * 255 = 123.55
    EXPECT_EQ(linear_to_srgb8(0.0031308f), 10); // the end of the linear segment: 0.04045
    EXPECT_EQ(linear_to_srgb8(0.001f), 3);      // linear segment: 12.92 * 0.001 * 255 = 3.29
    EXPECT_EQ(linear_to_srgb8(-0.5f), 0);       // clipped
    EXPECT_EQ(linear_to_srgb8(7.0f), 255);      // clipped
    EXPECT_EQ(linear_to_srgb8(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(linear_to_srgb8(std::numeric_limits<float>::infinity()), 255);
}

TEST(Tonemap, CurveIsContinuousAndDecodeInvertsEncode) {
    EXPECT_NEAR(srgb_encode(0.0031308f), 0.04045f, 1e-6f);
    EXPECT_NEAR(srgb_encode(std::nextafter(0.0031308f, 1.0f)), 0.04045f, 1e-5f);
    EXPECT_FLOAT_EQ(srgb_encode(1.0f), 1.0f);
    for (float v = 0; v <= 1.0f; v += 1.0f / 64)
        EXPECT_NEAR(srgb_decode(srgb_encode(v)), v, 1e-6f) << v;
    for (int code = 0; code < 256; ++code) EXPECT_EQ(linear_to_srgb8(srgb8_to_linear(code)), code);
}

TEST(Tonemap, ExposurePlusOneDoubles) {
    EXPECT_FLOAT_EQ(exposure_factor(1), 2.0f);
    EXPECT_FLOAT_EQ(exposure_factor(-2), 0.25f);
    Image image(1, 1);
    image.at(0, 0) = {0.25f, 0.1f, 0.0005f};
    const Image8 brighter = tonemap_srgb8(image, 1);
    EXPECT_EQ(brighter.at(0, 0)[0], linear_to_srgb8(0.5f));
    EXPECT_EQ(brighter.at(0, 0)[1], linear_to_srgb8(0.2f));
    EXPECT_EQ(brighter.at(0, 0)[2], linear_to_srgb8(0.001f));
}

TEST_F(PngIoTest, WritesTheExactCodes) {
    Image image(3, 2);
    image.at(0, 0) = {0, 0.5f, 1};
    image.at(2, 1) = {0.2f, 0.001f, 2};
    write_png(file("a.png"), image);
    const Image8 back = read_png8(file("a.png"));
    ASSERT_EQ(back.width, 3);
    ASSERT_EQ(back.height, 2);
    EXPECT_EQ(std::vector<uint8_t>(back.at(0, 0), back.at(0, 0) + 3),
              (std::vector<uint8_t>{0, 188, 255}));
    EXPECT_EQ(std::vector<uint8_t>(back.at(2, 1), back.at(2, 1) + 3),
              (std::vector<uint8_t>{124, 3, 255}));
}

TEST_F(PngIoTest, ExposureIsAppliedOnWrite) {
    Image image(1, 1);
    image.at(0, 0) = Rgb(0.25f);
    write_png(file("e.png"), image, 1);
    EXPECT_EQ(read_png8(file("e.png")).at(0, 0)[0], 188); // 0.25 * 2 = 0.5
}

TEST_F(PngIoTest, RoundTripIsWithinHalfACode) {
    Image image(64, 3);
    for (int x = 0; x < 64; ++x)
        image.at(x, 1) = {x / 63.0f, (x / 63.0f) * (x / 63.0f), 0.003f * x};
    write_png(file("r.png"), image);
    const Image back = read_png(file("r.png"));
    ASSERT_EQ(back.width(), 64);
    for (int x = 0; x < 64; ++x)
        for (int c = 0; c < 3; ++c) {
            // Rounding to 8 bits moves the encoded value by at most half a code.
            const float error =
                std::fabs(srgb_encode(back.at(x, 1)[c]) - srgb_encode(image.at(x, 1)[c]));
            EXPECT_LE(error, 0.5f / 255 + 1e-6f) << x << " " << c;
        }
}

// Writes an 8-bit PNG in any libpng format, to read files lumis itself never writes.
void write_raw_png(const std::string& path, int w, int h, png_uint_32 format,
                   const std::vector<uint8_t>& data) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = w;
    png.height = h;
    png.format = format;
    ASSERT_TRUE(png_image_write_to_file(&png, path.c_str(), 0, data.data(), 0, nullptr));
}

TEST_F(PngIoTest, ReadsGreyAndRgbaFiles) {
    write_raw_png(file("grey.png"), 2, 1, PNG_FORMAT_GRAY, {0, 188});
    const Image grey = read_png(file("grey.png"));
    EXPECT_EQ(grey.at(0, 0), Rgb(0));
    EXPECT_EQ(grey.at(1, 0), Rgb(srgb8_to_linear(188))); // code 188 is 0.5029 linear

    // Alpha is dropped, not composited: a transparent pixel keeps its colour.
    write_raw_png(file("rgba.png"), 1, 1, PNG_FORMAT_RGBA, {255, 10, 188, 0});
    const Image8 rgba = read_png8(file("rgba.png"));
    EXPECT_EQ(std::vector<uint8_t>(rgba.at(0, 0), rgba.at(0, 0) + 3),
              (std::vector<uint8_t>{255, 10, 188}));
}

TEST_F(PngIoTest, BadFilesAreErrorsNamingThem) {
    std::ofstream(file("junk.png")) << "not a png at all";
    for (const std::string& path : {file("junk.png"), file("missing.png")}) {
        try {
            read_png(path);
            ADD_FAILURE() << "expected lumis::Error for " << path;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(write_png(file("no/dir.png"), Image(1, 1)), Error);
    EXPECT_THROW(write_png(file("empty.png"), Image()), Error);
}

} // namespace
} // namespace lumis
