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

// Whatever reads it (lumis' own readers for EXR, PFM and PNG, OpenImageIO for the rest), a file
// that is missing, empty, not an image or cut in half is an error that begins with its name.
TEST_F(ImageIoTest, BadTruncatedAndEmptyFilesAreErrorsNamingTheFile) {
    Image whole(64, 64);
    for (Rgb& c : whole.pixels()) c = {0.5f, 0.25f, 0.125f};
    for (const std::string ext : {".exr", ".pfm", ".png", ".hdr", ".tga", ".jpg"}) {
        const auto named = [&](const std::string& path) {
            const std::string what = read_error(path);
            EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
        };
        named(file("none" + ext));
        { std::ofstream(file("empty" + ext)); }
        named(file("empty" + ext));
        { std::ofstream(file("junk" + ext)) << "this is not a picture, only some text"; }
        named(file("junk" + ext));
        const std::string path = file("whole" + ext);
        if (ext == ".hdr" || ext == ".tga" || ext == ".jpg")
            write_with_oiio(path, 64, 64, std::vector<float>(64 * 64 * 3, 0.5f),
                            ext == ".hdr" ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
        else
            write_image(path, whole);
        EXPECT_EQ(read_image(path).width(), 64) << path; // the whole file reads
        fs::copy_file(path, file("cut" + ext));
        fs::resize_file(file("cut" + ext), fs::file_size(path) / 2);
        named(file("cut" + ext));
    }
}

} // namespace
} // namespace lumis
