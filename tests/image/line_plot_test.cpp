// The line plot (image/line_plot.h): series land where their axes put them, in their colour;
// log axes skip values ≤ 0; nothing to plot or too small an image is an error.
#include <gtest/gtest.h>

#include "lumis/image/line_plot.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

bool has_colour(const Image8& im, int x, int y, Colour8 c, int reach = 2) {
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            const uint8_t* p = im.at(x + dx, y + dy);
            if (p[0] == c[0] && p[1] == c[1] && p[2] == c[2]) return true;
        }
    return false;
}

int count_colour(const Image8& im, Colour8 c) {
    int n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) n += has_colour(im, x, y, c, 0);
    return n;
}

TEST(LinePlot, SeriesLandWhereTheAxesPutThem) {
    PlotAxes axes;
    axes.x_min = 0, axes.x_max = 10, axes.y_min = 0, axes.y_max = 10;
    const Colour8 red{214, 39, 40};
    const Image8 im = draw_line_plot({{"a", {0, 10}, {0, 10}, red, true}}, axes);
    ASSERT_EQ(im.width, 640);
    // The plot area is [70, 624] × [34, 376] (line_plot.cpp's margins): (5, 5) is its centre.
    EXPECT_TRUE(has_colour(im, (70 + 624) / 2, (34 + 376) / 2, red));
    EXPECT_TRUE(has_colour(im, 70, 376, red));
    EXPECT_FALSE(has_colour(im, 70, 34, red));
    EXPECT_FALSE(has_colour(im, 624, 376, red));
}

TEST(LinePlot, LogAxesPlaceDecadesEvenlyAndSkipNonPositiveValues) {
    PlotAxes axes;
    axes.log_x = axes.log_y = true;
    axes.x_min = 1, axes.x_max = 100, axes.y_min = 1, axes.y_max = 100;
    const Colour8 blue{31, 119, 180};
    const Image8 im = draw_line_plot({{"", {1, 10, 100, 50}, {1, 10, 100, -1}, blue, true}}, axes);
    EXPECT_TRUE(has_colour(im, (70 + 624) / 2, (34 + 376) / 2, blue)); // (10, 10): the middle
    // Without the point at y = −1 the plot is the same as with only the first three.
    const Image8 three = draw_line_plot({{"", {1, 10, 100}, {1, 10, 100}, blue, true}}, axes);
    EXPECT_EQ(count_colour(im, blue), count_colour(three, blue));
}

TEST(LinePlot, NothingToPlotIsAnError) {
    EXPECT_THROW(draw_line_plot({{"", {}, {}, {0, 0, 0}, true}}, {}), Error);
    PlotAxes log;
    log.log_y = true;
    EXPECT_THROW(draw_line_plot({{"", {1, 2}, {0, -1}, {0, 0, 0}, true}}, log), Error);
    PlotAxes tiny;
    tiny.width = 50;
    EXPECT_THROW(draw_line_plot({{"", {1, 2}, {1, 2}, {0, 0, 0}, true}}, tiny), Error);
}

TEST(LinePlot, StackingKeepsEveryImage) {
    Image8 a(3, 2), b(5, 1);
    a.set(2, 1, 9, 9, 9);
    b.set(4, 0, 7, 7, 7);
    const Image8 s = stack_vertically({a, b});
    EXPECT_EQ(s.width, 5);
    EXPECT_EQ(s.height, 3);
    EXPECT_EQ(s.at(2, 1)[0], 9);
    EXPECT_EQ(s.at(4, 2)[0], 7);
    EXPECT_EQ(s.at(4, 0)[0], 255); // background
}

} // namespace
} // namespace lumis
