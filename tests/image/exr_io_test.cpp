#include "lumis/image/exr_io.h"

#include <filesystem>
#include <fstream>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <stdlib.h>

#include "lumis/math/error.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;

class ExrIoTest : public testing_support::TempDirTest {};

// Values a half float could not hold: tiny, huge, and with more than 11 bits of mantissa.
Image test_image(int w, int h, float offset) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.at(x, y) = {offset + 1.000123f * x + 0.1f * y, 1e-8f * (x + 1), 123456.789f + y};
    return image;
}

void expect_same_pixels(const Image& a, const Image& b) {
    ASSERT_EQ(a.width(), b.width());
    ASSERT_EQ(a.height(), b.height());
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            EXPECT_EQ(a.at(x, y), b.at(x, y)) << "at " << x << "," << y;
        }
}

TEST_F(ExrIoTest, RoundTripIsExactIncludingLayers) {
    const Image rgb = test_image(5, 3, 0.5f);
    const std::vector<NamedLayer> layers = {{"variance", test_image(5, 3, 7.0f)},
                                            {"light.direct", test_image(5, 3, -2.0f)}};
    write_exr(file("a.exr"), rgb, layers);

    expect_same_pixels(read_exr(file("a.exr")), rgb);
    const std::vector<NamedLayer> back = read_exr_layers(file("a.exr"));
    ASSERT_EQ(back.size(), 2u);
    // Sorted by name; a dot inside the name stays part of it.
    EXPECT_EQ(back[0].name, "light.direct");
    expect_same_pixels(back[0].image, layers[1].image);
    EXPECT_EQ(back[1].name, "variance");
    expect_same_pixels(back[1].image, layers[0].image);
}

TEST_F(ExrIoTest, WritesZipCompressedFloatChannels) {
    write_exr(file("a.exr"), test_image(2, 2, 0), {{"var", test_image(2, 2, 0)}});
    Imf::InputFile in(file("a.exr").c_str());
    EXPECT_EQ(in.header().compression(), Imf::ZIP_COMPRESSION);
    std::vector<std::string> names;
    for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
        names.push_back(it.name());
        EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
    }
    EXPECT_EQ(names, (std::vector<std::string>{"B", "G", "R", "var.B", "var.G", "var.R"}));
}

// Writes one float channel per name with OpenEXR directly, pixel value = value(x, y, channel).
template <typename F>
void write_raw_exr(const std::string& path, Imath::Box2i display, Imath::Box2i data,
                   const std::vector<std::string>& channels, F value) {
    Imf::Header header(display, data);
    const int w = data.max.x - data.min.x + 1, h = data.max.y - data.min.y + 1;
    std::vector<std::vector<float>> planes(channels.size(), std::vector<float>(size_t(w) * h));
    Imf::FrameBuffer fb;
    for (size_t c = 0; c < channels.size(); ++c) {
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                planes[c][size_t(y) * w + x] = value(x + data.min.x, y + data.min.y, int(c));
        header.channels().insert(channels[c], Imf::Channel(Imf::FLOAT));
        fb.insert(channels[c], Imf::Slice::Make(Imf::FLOAT, planes[c].data(), data, sizeof(float),
                                                sizeof(float) * w));
    }
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(h);
}

TEST_F(ExrIoTest, DataWindowIsPlacedInTheDisplayWindow) {
    // Display window 4x3 at (10, 20); pixels exist only for x in 11..12, y in 21..22.
    const Imath::Box2i display({10, 20}, {13, 22});
    const Imath::Box2i data({11, 21}, {12, 22});
    auto value = [](int x, int y, int c) { return float(100 * c + 10 * x + y); };
    write_raw_exr(file("dw.exr"), display, data, {"R", "G", "B"}, value);

    const Image image = read_exr(file("dw.exr"));
    ASSERT_EQ(image.width(), 4);
    ASSERT_EQ(image.height(), 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) {
            const int fx = x + 10, fy = y + 20;
            const bool inside = fx >= 11 && fx <= 12 && fy >= 21;
            const Rgb expected =
                inside ? Rgb(value(fx, fy, 0), value(fx, fy, 1), value(fx, fy, 2)) : Rgb(0);
            EXPECT_EQ(image.at(x, y), expected) << "at " << x << "," << y;
        }
}

TEST_F(ExrIoTest, DataOutsideTheDisplayWindowIsDropped) {
    const Imath::Box2i display({0, 0}, {1, 1});
    const Imath::Box2i data({-1, 0}, {1, 1});
    write_raw_exr(file("over.exr"), display, data, {"R", "G", "B"},
                  [](int x, int y, int) { return float(100 + 10 * x + y); });
    const Image image = read_exr(file("over.exr"));
    ASSERT_EQ(image.width(), 2);
    EXPECT_EQ(image.at(0, 0), Rgb(100)); // file x = 0, not the overscan column x = -1
    EXPECT_EQ(image.at(1, 1), Rgb(111));
}

TEST_F(ExrIoTest, LuminanceOnlyFileReadsAsGrey) {
    const Imath::Box2i window({0, 0}, {2, 1});
    write_raw_exr(file("y.exr"), window, window, {"Y"},
                  [](int x, int y, int) { return 0.25f * x + y; });
    const Image image = read_exr(file("y.exr"));
    EXPECT_EQ(image.at(2, 1), Rgb(1.5f));
    EXPECT_EQ(image.at(1, 0), Rgb(0.25f));
}

TEST_F(ExrIoTest, MissingGreenAndBlueCopyRed) {
    const Imath::Box2i window({0, 0}, {1, 0});
    write_raw_exr(file("r.exr"), window, window, {"R", "B"},
                  [](int x, int, int c) { return float(x + 10 * c); });
    const Image image = read_exr(file("r.exr"));
    EXPECT_EQ(image.at(1, 0), Rgb(1, 1, 11)); // G from R, B its own
}

TEST_F(ExrIoTest, FileWithoutColourChannelsIsAnError) {
    const Imath::Box2i window({0, 0}, {1, 1});
    write_raw_exr(file("z.exr"), window, window, {"Z"}, [](int, int, int) { return 1.0f; });
    EXPECT_THROW(read_exr(file("z.exr")), Error);
    EXPECT_TRUE(read_exr_layers(file("z.exr")).empty());
}

TEST_F(ExrIoTest, LayerOfAnotherSizeIsRejectedAndNothingIsWritten) {
    EXPECT_THROW(write_exr(file("bad.exr"), test_image(4, 4, 0), {{"v", test_image(4, 3, 0)}}),
                 Error);
    EXPECT_THROW(write_exr(file("bad.exr"), test_image(4, 4, 0), {{"", test_image(4, 4, 0)}}),
                 Error);
    EXPECT_FALSE(fs::exists(file("bad.exr")));
    EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(ExrIoTest, MissingFileIsAnErrorNamingIt) {
    const std::string path = file("nope.exr");
    try {
        read_exr(path);
        FAIL() << "expected lumis::Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

TEST_F(ExrIoTest, GarbageFileIsAnError) {
    std::ofstream(file("junk.exr")) << "this is not an OpenEXR file, just some text";
    EXPECT_THROW(read_exr(file("junk.exr")), Error);
    EXPECT_THROW(read_exr_layers(file("junk.exr")), Error);
}

TEST_F(ExrIoTest, UnwritableDestinationIsAnError) {
    EXPECT_THROW(write_exr(file("no/such/dir.exr"), test_image(2, 2, 0)), Error);
}

} // namespace
} // namespace lumis
