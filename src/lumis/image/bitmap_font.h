// A tiny bitmap font for labels in montages: printable ASCII (32..126), each glyph 5 pixels
// wide and 7 tall, drawn at an integer scale so each font pixel becomes a scale x scale block.
// No library, no anti-aliasing: labels are for telling images apart, not for typography.
#pragma once

#include <cstdint>
#include <string>

#include "lumis/image/image8.h"

namespace lumis {

constexpr int glyph_width = 5, glyph_height = 7;
constexpr int glyph_advance = glyph_width + 1; // one blank column between glyphs

// Draws `text` in one line with its top-left corner at (x, y), in colour (r, g, b). Pixels
// outside the image are clipped. Bytes outside 32..126 draw as a hollow box.
void draw_text(Image8& image, int x, int y, const std::string& text, int scale, uint8_t r,
               uint8_t g, uint8_t b);

// Width in pixels of `text` drawn at `scale`, from the left of the first glyph to the right of
// the last (no trailing spacing); 0 for an empty string.
int text_width(const std::string& text, int scale);

// Height in pixels of a line of text drawn at `scale`.
int text_height(int scale);

} // namespace lumis
