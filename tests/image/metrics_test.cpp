#include "lumis/image/metrics.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "lumis/math/error.h"

namespace lumis {
namespace {

Image two_pixels(Rgb a, Rgb b) {
    Image image(2, 1);
    image.at(0, 0) = a;
    image.at(1, 0) = b;
    return image;
}

void expect_metrics(const ChannelMetrics& m, double mse, double rel_mse, double mae) {
    EXPECT_NEAR(m.mse, mse, 1e-12);
    EXPECT_NEAR(m.rel_mse, rel_mse, 1e-9);
    EXPECT_NEAR(m.rmse, std::sqrt(mse), 1e-12);
    EXPECT_NEAR(m.mae, mae, 1e-12);
}

TEST(Metrics, HandComputedTwoPixelImage) {
    const Image test = two_pixels({1, 2, 0}, {0.5f, 0.5f, 0.5f});
    const Image ref = two_pixels({0, 2, 1}, {1, 0.5f, 0.5f});
    const ImageMetrics m = compare_images(test, ref);
    EXPECT_EQ(m.width, 2);
    EXPECT_EQ(m.height, 1);
    EXPECT_EQ(m.nonfinite_pixels, 0);
    // R: differences 1 and -0.5 against references 0 and 1.
    expect_metrics(m.channel[0], (1 + 0.25) / 2, (1 / 0.01 + 0.25 / 1.01) / 2, (1 + 0.5) / 2);
    // G: identical.
    expect_metrics(m.channel[1], 0, 0, 0);
    // B: differences -1 and 0 against references 1 and 0.5.
    expect_metrics(m.channel[2], 1.0 / 2, (1 / 1.01) / 2, 1.0 / 2);
    // All six values together.
    expect_metrics(m.overall, 2.25 / 6, (100 + 0.25 / 1.01 + 1 / 1.01) / 6, 2.5 / 6);
}

TEST(Metrics, RelativeMseUsesTheReferenceNotTheTest) {
    const ImageMetrics ab = compare_images(two_pixels({2, 2, 2}, {2, 2, 2}), two_pixels({}, {}));
    const ImageMetrics ba = compare_images(two_pixels({}, {}), two_pixels({2, 2, 2}, {2, 2, 2}));
    EXPECT_NEAR(ab.overall.rel_mse, 4 / 0.01, 1e-9);
    EXPECT_NEAR(ba.overall.rel_mse, 4 / 4.01, 1e-9);
}

TEST(Metrics, IdenticalImagesHaveZeroError) {
    const Image image = two_pixels({0.3f, 7, 1e-5f}, {100, 0, 0.5f});
    const ImageMetrics m = compare_images(image, image);
    for (const ChannelMetrics& c : {m.channel[0], m.channel[1], m.channel[2], m.overall})
        expect_metrics(c, 0, 0, 0);
}

TEST(Metrics, SizeMismatchIsAnErrorNamingBothSizes) {
    try {
        compare_images(Image(2, 1), Image(1, 2));
        FAIL() << "expected lumis::Error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("test is 2x1"), std::string::npos) << what;
        EXPECT_NE(what.find("reference is 1x2"), std::string::npos) << what;
    }
}

TEST(Metrics, NonFinitePixelsAreCountedAndLeftOut) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    Image test(3, 1), ref(3, 1);
    test.at(0, 0) = {nan, 0, 0};
    ref.at(1, 0) = {0, inf, 0};
    test.at(2, 0) = {1, 1, 1}; // the only pixel measured
    const ImageMetrics m = compare_images(test, ref);
    EXPECT_EQ(m.nonfinite_pixels, 2);
    expect_metrics(m.overall, 1, 100, 1);
    EXPECT_EQ(metrics_json(m)["nonfinite_pixels"], 2);
    EXPECT_NE(format_metrics_table(m).find("2 non-finite pixels"), std::string::npos);
}

TEST(Metrics, NoFinitePixelsGiveNaN) {
    Image test(1, 1);
    test.at(0, 0) = Rgb(std::numeric_limits<float>::quiet_NaN());
    EXPECT_TRUE(std::isnan(compare_images(test, Image(1, 1)).overall.mse));
}

TEST(Metrics, JsonHasEveryField) {
    const ImageMetrics m = compare_images(two_pixels({1, 2, 0}, {0.5f, 0.5f, 0.5f}),
                                          two_pixels({0, 2, 1}, {1, 0.5f, 0.5f}));
    const nlohmann::json j = metrics_json(m);
    EXPECT_EQ(j["width"], 2);
    EXPECT_EQ(j["height"], 1);
    EXPECT_DOUBLE_EQ(j["channels"]["R"]["mse"].get<double>(), m.channel[0].mse);
    EXPECT_DOUBLE_EQ(j["channels"]["G"]["mae"].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(j["channels"]["B"]["rel_mse"].get<double>(), m.channel[2].rel_mse);
    EXPECT_DOUBLE_EQ(j["overall"]["rmse"].get<double>(), m.overall.rmse);
    EXPECT_EQ(j["channels"].size(), 3u);
    EXPECT_EQ(j["overall"].size(), 6u);
    // R: test 1, 0.5 against 0, 1 (neither within 5%); G: identical.
    EXPECT_DOUBLE_EQ(j["channels"]["R"]["mean_ratio"].get<double>(), 1.5);
    EXPECT_DOUBLE_EQ(j["channels"]["R"]["within_5_percent"].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(j["channels"]["G"]["mean_ratio"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j["channels"]["G"]["within_5_percent"].get<double>(), 1.0);
}

// Within 5% is measured against the reference's own value, and in luminance for `all`.
TEST(Metrics, AgreementCountsPixelsWithinFivePercent) {
    const ImageMetrics m = compare_images(two_pixels({1.04f, 1, 1}, {1.06f, 1.06f, 1.06f}),
                                          two_pixels({1, 1, 1}, {1, 1, 1}));
    EXPECT_DOUBLE_EQ(m.channel[0].within_5, 0.5);
    EXPECT_DOUBLE_EQ(m.channel[1].within_5, 0.5);
    EXPECT_DOUBLE_EQ(m.overall.within_5, 0.5);
    EXPECT_NEAR(m.channel[0].mean_ratio, 1.05, 1e-6);
}

TEST(Metrics, TableHasOneAlignedRowPerChannel) {
    const ImageMetrics m = compare_images(two_pixels({1, 2, 0}, {0.5f, 0.5f, 0.5f}),
                                          two_pixels({0, 2, 1}, {1, 0.5f, 0.5f}));
    const std::string table = format_metrics_table(m);
    std::vector<std::string> lines;
    for (size_t start = 0, end; (end = table.find('\n', start)) != std::string::npos;
         start = end + 1)
        lines.push_back(table.substr(start, end - start));
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_NE(lines[0].find("relMSE"), std::string::npos);
    EXPECT_EQ(lines[1].substr(0, 2), "R ");
    EXPECT_EQ(lines[4].substr(0, 4), "all ");
    EXPECT_NE(lines[1].find("6.250000e-01"), std::string::npos) << lines[1]; // R's MSE
    for (const std::string& line : lines) EXPECT_EQ(line.size(), lines[0].size()) << line;
}

TEST(Metrics, BoxDownsampleAveragesBlocksAndDropsPartialOnes) {
    Image image(5, 3); // 2x2 blocks: 2 across (column 4 dropped), 1 down (row 2 dropped)
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) image.at(x, y) = {float(x + 10 * y), 1, float(x == 4)};
    const Image small = box_downsample(image, 2);
    ASSERT_EQ(small.width(), 2);
    ASSERT_EQ(small.height(), 1);
    EXPECT_EQ(small.at(0, 0), Rgb((0 + 1 + 10 + 11) / 4.0f, 1, 0));
    EXPECT_EQ(small.at(1, 0), Rgb((2 + 3 + 12 + 13) / 4.0f, 1, 0));
    EXPECT_EQ(box_downsample(image, 1).pixels(), image.pixels());
    EXPECT_THROW(box_downsample(image, 0), Error);
}

} // namespace
} // namespace lumis
