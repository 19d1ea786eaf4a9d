#include "lumis/image/pfm_io.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <stdlib.h>

#include "lumis/math/error.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;

class PfmIoTest : public testing_support::TempDirTest {
  protected:
    std::string write_bytes(const std::string& name, const std::string& bytes) const {
        std::ofstream(file(name), std::ios::binary) << bytes;
        return file(name);
    }
};

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The bytes of floats in little-endian (or, swapped, big-endian) order.
std::string float_bytes(std::initializer_list<float> values, bool big_endian = false) {
    std::string out;
    for (float v : values) {
        char b[4];
        std::memcpy(b, &v, 4); // the tests run on little-endian machines (x86, arm64)
        if (big_endian) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
        out.append(b, 4);
    }
    return out;
}

Image numbered_image(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) image.at(x, y) = {x + 0.1f * y, 1e-7f * y, -3.25f + x * y};
    return image;
}

// The message of the lumis::Error that `f` throws ("" if it throws none).
template <typename F>
std::string error_of(F f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST_F(PfmIoTest, RoundTripIsExact) {
    const Image image = numbered_image(7, 4);
    write_pfm(file("a.pfm"), image);
    const Image back = read_pfm(file("a.pfm"));
    ASSERT_EQ(back.width(), 7);
    ASSERT_EQ(back.height(), 4);
    EXPECT_EQ(back.pixels(), image.pixels());
}

TEST_F(PfmIoTest, FileStartsWithTheBottomRow) {
    const Image image = numbered_image(2, 3);
    write_pfm(file("a.pfm"), image);
    const std::string bytes = read_bytes(file("a.pfm"));
    const std::string header = "PF\n2 3\n-1.0\n";
    ASSERT_EQ(bytes.substr(0, header.size()), header);
    ASSERT_EQ(bytes.size(), header.size() + 2 * 3 * 12);
    float first[3];
    std::memcpy(first, bytes.data() + header.size(), sizeof first);
    EXPECT_EQ(Rgb(first[0], first[1], first[2]), image.at(0, 2)); // bottom-left pixel
}

TEST_F(PfmIoTest, GreyFileIsReplicatedAndFlipped) {
    // Two rows of one pixel: the file's first row (0.25) is the bottom of the image.
    const std::string path = write_bytes("g.pfm", "Pf\n1 2\n-1.000000\n" + float_bytes({0.25f, 4}));
    const Image image = read_pfm(path);
    ASSERT_EQ(image.height(), 2);
    EXPECT_EQ(image.at(0, 0), Rgb(4));
    EXPECT_EQ(image.at(0, 1), Rgb(0.25f));
}

TEST_F(PfmIoTest, PositiveScaleMeansBigEndian) {
    const std::string path = write_bytes("be.pfm", "PF\n1 1\n1.0\n" + float_bytes({1, 2, 3}, true));
    EXPECT_EQ(read_pfm(path).at(0, 0), Rgb(1, 2, 3));
}

TEST_F(PfmIoTest, ScaleMagnitudeMultipliesTheValues) {
    const std::string path = write_bytes("s.pfm", "PF 1 1 -2.5\n" + float_bytes({1, 2, 4}));
    EXPECT_EQ(read_pfm(path).at(0, 0), Rgb(2.5f, 5, 10));
}

TEST_F(PfmIoTest, ReadsASharedReference) {
    const std::string path =
        std::string(LUMIS_SHARED_DIR) + "/refs/veach-mis-640-direct-pbrt3-1024.pfm";
    if (!fs::exists(path)) GTEST_SKIP() << path << " is missing";
    const Image image = read_pfm(path);
    ASSERT_EQ(image.width(), 640);
    ASSERT_EQ(image.height(), 360);
    double sum = 0;
    for (const Rgb& p : image.pixels()) {
        ASSERT_TRUE(p.is_finite());
        sum += p.average();
    }
    EXPECT_GT(sum / image.pixels().size(), 0.0);
}

TEST_F(PfmIoTest, TruncatedDataIsAnError) {
    write_pfm(file("t.pfm"), numbered_image(4, 4));
    fs::resize_file(file("t.pfm"), fs::file_size(file("t.pfm")) - 4);
    const std::string what = error_of([&] { read_pfm(file("t.pfm")); });
    EXPECT_NE(what.find("truncated"), std::string::npos) << what;
    EXPECT_NE(what.find(file("t.pfm")), std::string::npos) << what;
    EXPECT_NE(what.find("expected 192 bytes"), std::string::npos) << what;
}

TEST_F(PfmIoTest, BadHeadersAreErrorsSayingWhatWasExpected) {
    const std::string pixels = float_bytes({1, 2, 3});
    const struct {
        std::string bytes, expected;
    } cases[] = {
        {"", "magic"},
        {"P6\n1 1\n255\n" + pixels, "magic"},
        {"PF\nx 1\n-1\n" + pixels, "width"},
        {"PF\n1\n", "height"},
        {"PF\n0 1\n-1\n" + pixels, "width"},
        {"PF\n1 -1\n-1\n" + pixels, "height"},
        {"PF\n1 1\nabc\n" + pixels, "scale"},
        {"PF\n1 1\n0\n" + pixels, "scale"},
        {"PF\n1 1\n-1", "whitespace after the scale"},
        {"PF3\n1 1\n-1\n" + pixels, "whitespace"},
        {"PF\n99999999999 1\n-1\n" + pixels, "width"},
    };
    for (const auto& c : cases) {
        const std::string path = write_bytes("bad.pfm", c.bytes);
        const std::string what = error_of([&] { read_pfm(path); });
        EXPECT_NE(what.find(path + ": invalid PFM file"), std::string::npos)
            << "header " << testing::PrintToString(c.bytes) << ": " << what;
        EXPECT_NE(what.find(c.expected), std::string::npos)
            << "header " << testing::PrintToString(c.bytes) << ": " << what;
    }
}

TEST_F(PfmIoTest, AbsurdSizeIsRejectedWithoutAllocating) {
    // 10^6 x 10^6 RGB would be 12 TB: the size check against the file must come first.
    const std::string path =
        write_bytes("huge.pfm", "PF\n1000000 1000000\n-1\n" + float_bytes({1}));
    const std::string what = error_of([&] { read_pfm(path); });
    EXPECT_NE(what.find("truncated"), std::string::npos) << what;
}

TEST_F(PfmIoTest, MissingFileIsAnError) {
    const std::string what = error_of([&] { read_pfm(file("none.pfm")); });
    EXPECT_NE(what.find(file("none.pfm")), std::string::npos) << what;
}

} // namespace
} // namespace lumis
