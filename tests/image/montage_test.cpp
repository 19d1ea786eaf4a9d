#include "lumis/image/montage.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "lumis/image/bitmap_font.h"
#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

Image flat(int w, int h, float value) {
    Image image(w, h);
    for (Rgb& p : image.pixels()) p = Rgb(value);
    return image;
}

bool is_white(const Image8& image, int x, int y) {
    const uint8_t* p = image.at(x, y);
    return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

// The bounding box of the white pixels inside [x0, x1) x [y0, y1); empty if there are none.
struct Box {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
    int count = 0;
    int width() const { return x1 - x0 + 1; }
    int height() const { return y1 - y0 + 1; }
};

Box white_box(const Image8& image, int x0, int y0, int x1, int y1) {
    Box box;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            if (is_white(image, x, y)) {
                box.x0 = std::min(box.x0, x), box.x1 = std::max(box.x1, x);
                box.y0 = std::min(box.y0, y), box.y1 = std::max(box.y1, y);
                ++box.count;
            }
    return box;
}

TEST(BitmapFont, TextWidthCountsGlyphsAndSpacing) {
    EXPECT_EQ(text_width("", 2), 0);
    EXPECT_EQ(text_width("A", 1), 5);
    EXPECT_EQ(text_width("abc", 2), (3 * 6 - 1) * 2);
    EXPECT_EQ(text_height(3), 21);
}

TEST(BitmapFont, DrawnTextSpansItsMeasuredSize) {
    // H has ink in its left column and M in its right one, so the ink spans the full width.
    Image8 image(100, 30);
    draw_text(image, 4, 5, "HiM", 2, 255, 255, 255);
    const Box box = white_box(image, 0, 0, 100, 30);
    EXPECT_EQ(box.x0, 4);
    EXPECT_EQ(box.y0, 5);
    EXPECT_EQ(box.width(), text_width("HiM", 2));
    EXPECT_EQ(box.height(), text_height(2));
}

TEST(BitmapFont, DescendersHangBelowTheBaseline) {
    Image8 x(5, 8), p(5, 8);
    draw_text(x, 0, 0, "x", 1, 255, 255, 255);
    draw_text(p, 0, 0, "p", 1, 255, 255, 255);
    EXPECT_EQ(white_box(x, 0, 0, 5, 8).y1, 6); // x ends on the baseline, row 6
    EXPECT_EQ(white_box(p, 0, 0, 5, 8).y1, 7); // the tail of p reaches row 7
}

TEST(BitmapFont, EveryPrintableGlyphIsDistinctAndVisible) {
    std::vector<std::vector<uint8_t>> seen;
    for (char c = 33; c <= 126; ++c) {
        Image8 image(5, 8); // 7 rows and one for the descenders of g, p, q
        draw_text(image, 0, 0, std::string(1, c), 1, 255, 255, 255);
        EXPECT_GT(white_box(image, 0, 0, 5, 8).count, 0) << c;
        EXPECT_EQ(std::count(seen.begin(), seen.end(), image.rgb), 0) << c << " repeats a glyph";
        seen.push_back(image.rgb);
    }
    Image8 space(5, 7);
    draw_text(space, 0, 0, " ", 1, 255, 255, 255);
    EXPECT_EQ(white_box(space, 0, 0, 5, 7).count, 0);
}

TEST(BitmapFont, UnknownCharactersDrawAHollowBox) {
    Image8 image(5, 7);
    draw_text(image, 0, 0, "\x01", 1, 255, 255, 255);
    const Box box = white_box(image, 0, 0, 5, 7);
    EXPECT_EQ(box.count, 2 * 5 + 2 * 5); // the outline of a 5x7 rectangle
    EXPECT_FALSE(is_white(image, 2, 3));
}

TEST(BitmapFont, TextIsClippedAtTheImageEdges) {
    Image8 image(6, 6);
    draw_text(image, -3, -4, "WW", 3, 255, 255, 255); // would overrun on every side
    EXPECT_GT(white_box(image, 0, 0, 6, 6).count, 0);
}

TEST(Montage, SizeIsCellsPlusPaddingPlusLabelStrips) {
    const Image a = flat(4, 3, 0.5f), b = flat(5, 2, 0.5f), c = flat(6, 4, 0.5f);
    const int p = 8, s = label_strip_height();
    EXPECT_EQ(s, 7 * montage_label_scale + 2 * montage_label_margin);
    const Image8 m = make_montage({{{&a, "a"}, {&b, "b"}}, {{&c, "c"}}}, p);
    EXPECT_EQ(m.width, p + 4 + p + 5 + p); // the wider row
    EXPECT_EQ(m.height, p + (s + 3) + p + (s + 4) + p);
}

TEST(Montage, CellsAreToneMappedAndPlacedTopLeft) {
    const Image a = flat(4, 3, 0.25f), b = flat(5, 2, 0.25f);
    const int p = 2, s = label_strip_height();
    const Image8 m = make_montage({{{&a, "", 0}, {&b, "", 1}}}, p);
    EXPECT_EQ(m.at(p, p + s)[0], linear_to_srgb8(0.25f));
    EXPECT_EQ(m.at(p + 4 + p, p + s)[1], linear_to_srgb8(0.5f)); // exposure +1
    // Below the shorter image b, its cell shows the background, not image pixels.
    EXPECT_NE(m.at(p + 4 + p, p + s + 2)[0], linear_to_srgb8(0.5f));
    EXPECT_EQ(m.at(0, 0)[0], m.at(p + 4 + p, p + s + 2)[0]);
}

TEST(Montage, LabelsAreWhiteTextInsideTheirStrip) {
    const Image a = flat(80, 10, 0), b = flat(80, 10, 0);
    const int p = 8, s = label_strip_height();
    const Image8 m = make_montage({{{&a, "MIS"}, {&b, ""}}}, p);
    const Box first = white_box(m, p, p, p + 80, p + s);
    EXPECT_EQ(first.width(), text_width("MIS", montage_label_scale));
    EXPECT_EQ(first.height(), text_height(montage_label_scale));
    EXPECT_EQ(first.x0, p + montage_label_margin);
    EXPECT_EQ(white_box(m, 0, 0, m.width, m.height).count, first.count); // nowhere else
    // The strip itself is grey, darker than the text and lighter than the background.
    const uint8_t strip = m.at(p + 80 + p, p)[0];
    EXPECT_GT(strip, m.at(0, 0)[0]);
    EXPECT_LT(strip, 255);
}

TEST(Montage, LongLabelsAreClippedToTheirCell) {
    const Image a = flat(10, 4, 0), b = flat(10, 4, 0);
    const int p = 8;
    const Image8 m = make_montage({{{&a, "a very long label"}, {&b, ""}}}, p);
    EXPECT_GT(white_box(m, p, 0, p + 10, m.height).count, 0);
    EXPECT_EQ(white_box(m, p + 10, 0, m.width, m.height).count, 0);
}

// A label that does not fit at the usual scale but fits at half of it is drawn whole, smaller.
TEST(Montage, LabelsTooLongForTheirCellAreDrawnSmaller) {
    const std::string label = "MIS MIS MIS MIS MIS"; // no descenders: the box is the text's
    const int w = text_width(label, 1) + 2 * montage_label_margin;
    ASSERT_GT(text_width(label, montage_label_scale), w);
    const Image a = flat(w, 4, 0);
    const Image8 m = make_montage({{{&a, label}}}, 0);
    const Box box = white_box(m, 0, 0, m.width, label_strip_height());
    EXPECT_EQ(box.width(), text_width(label, 1));
    EXPECT_EQ(box.height(), text_height(1));
}

TEST(Montage, MissingImagesAreErrors) {
    const Image a = flat(2, 2, 0);
    EXPECT_THROW(make_montage({}), Error);
    EXPECT_THROW(make_montage({{}}), Error);
    EXPECT_THROW(make_montage({{{nullptr, "x"}}}), Error);
    EXPECT_THROW(make_montage({{{&a, "x"}}}, -1), Error);
}

} // namespace
} // namespace lumis
