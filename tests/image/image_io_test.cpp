#include "lumis/image/image_io.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <stdlib.h>

#include "lumis/image/exr_io.h"
#include "lumis/image/png_io.h"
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

} // namespace
} // namespace lumis
