#include "lumis/image/image_io.h"

#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <stdlib.h>

#include "lumis/image/exr_io.h"
#include "lumis/image/png_io.h"
#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;

class ImageIoTest : public testing_support::TempDirTest {};

Image small_image() {
    Image image(3, 2);
    image.at(0, 0) = {0.5f, 0.25f, 1};
    image.at(2, 1) = {0.125f, 0, 0.75f};
    return image;
}

TEST_F(ImageIoTest, FloatFormatsRoundTripByExtensionInAnyCase) {
    for (const std::string name : {"a.exr", "b.PFM", "c.Exr"}) {
        write_image(file(name), small_image());
        EXPECT_EQ(read_image(file(name)).pixels(), small_image().pixels()) << name;
    }
}

TEST_F(ImageIoTest, LayersGoToExrAndExposureToPng) {
    write_image(file("a.exr"), small_image(), {{"var", small_image()}});
    ASSERT_EQ(read_exr_layers(file("a.exr")).size(), 1u);

    write_image(file("a.png"), small_image(), {{"var", small_image()}}, 1);
    EXPECT_EQ(read_png8(file("a.png")).at(0, 0)[1], 188); // 0.25 * 2^1 = 0.5
    EXPECT_NEAR(read_image(file("a.png")).at(0, 0).g, 0.5f, 0.003f);
}

TEST_F(ImageIoTest, UnknownExtensionsAreErrorsListingTheSupportedOnes) {
    const std::string path = file("out.JPG");
    try {
        write_image(path, small_image());
        FAIL() << "expected lumis::Error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "unsupported output format '.jpg' for '" + path +
                                             "' (expected .exr, .pfm or .png)");
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_THROW(write_image(file("noext"), small_image()), Error);
    EXPECT_THROW(read_image(file("x.hdr")), Error);
}

// Writes `pixels` (RGB floats, row-major) through OpenImageIO in the format of `path`'s extension
// and the given pixel type, as another program would have written the file.
void write_with_oiio(const std::string& path, int w, int h, const std::vector<float>& pixels,
                     OIIO::TypeDesc type) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(w, h, 3, type);
    ASSERT_TRUE(out->open(path, spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
    out->close();
}

TEST_F(ImageIoTest, OtherFormatsAreReadThroughOpenImageIo) {
    const std::vector<float> px = {0.5f, 0.25f, 1, 0.125f, 0, 0.75f, 2, 4, 8, 0.01f, 0.02f, 0.03f};
    // Radiance HDR: linear floats with 8-bit mantissas (relative error below 1 %).
    write_with_oiio(file("a.hdr"), 2, 2, px, OIIO::TypeDesc::FLOAT);
    const Image hdr = read_image(file("a.hdr"));
    ASSERT_EQ(hdr.width(), 2);
    ASSERT_EQ(hdr.height(), 2);
    EXPECT_NEAR(hdr.at(0, 1).r, 2.0f, 0.02f);
    EXPECT_NEAR(hdr.at(0, 1).b, 8.0f, 0.08f);
    EXPECT_NEAR(hdr.at(1, 0).b, 0.75f, 0.0075f);
    // 8-bit formats hold sRGB codes: a code of 0.5 (written as 0.5 of the range) is 0.214 linear.
    for (const std::string name : {"b.tga", "c.tif"}) {
        write_with_oiio(file(name), 2, 2, px, OIIO::TypeDesc::UINT8);
        const Image ldr = read_image(file(name));
        EXPECT_NEAR(ldr.at(0, 0).r, srgb_decode(128 / 255.0f), 1e-4f) << name;
        EXPECT_NEAR(ldr.at(0, 0).b, 1.0f, 1e-4f) << name;
        EXPECT_EQ(ldr.at(1, 0).g, 0.0f) << name;
    }
}

TEST_F(ImageIoTest, TheSharedEnvironmentMapsRead) {
    const Image map = read_image(std::string(LUMIS_SHARED_DIR) + "/envmaps/venice_sunset_1k.hdr");
    EXPECT_EQ(map.width(), 2 * map.height());
    double sum = 0;
    for (const Rgb& c : map.pixels()) sum += c.r + c.g + c.b;
    EXPECT_GT(sum, 0);
}

std::string read_error(const std::string& path) {
    try {
        read_image(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST_F(ImageIoTest, BadTruncatedAndEmptyFilesAreErrorsNamingTheFile) {
    // Missing.
    EXPECT_EQ(read_error(file("none.hdr")).rfind(file("none.hdr") + ": ", 0), 0u);
    // Zero bytes.
    { std::ofstream(file("empty.hdr")); }
    EXPECT_EQ(read_error(file("empty.hdr")).rfind(file("empty.hdr") + ": ", 0), 0u);
    // Not an image at all.
    { std::ofstream(file("junk.tga")) << "this is not a picture"; }
    EXPECT_EQ(read_error(file("junk.tga")).rfind(file("junk.tga") + ": ", 0), 0u);
    // A real file cut in half.
    std::vector<float> px(64 * 64 * 3, 0.5f);
    write_with_oiio(file("whole.hdr"), 64, 64, px, OIIO::TypeDesc::FLOAT);
    const auto size = fs::file_size(file("whole.hdr"));
    fs::copy_file(file("whole.hdr"), file("cut.hdr"));
    fs::resize_file(file("cut.hdr"), size / 2);
    EXPECT_EQ(read_error(file("cut.hdr")).rfind(file("cut.hdr") + ": ", 0), 0u)
        << read_error(file("cut.hdr"));
}

} // namespace
} // namespace lumis
