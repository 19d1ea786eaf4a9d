// A montage: a grid of tone-mapped images, each with a label, in one picture. The demo uses it
// to show every sampling strategy side by side, so that the noise of each can be seen at once.
//
// Layout, in pixels (P = padding, S = label_strip_height()):
//   P | cell | P | cell | P ...        across a row
//   P | S + tallest image of row 1 | P | S + tallest image of row 2 | P ...   down the rows
// Each cell is its image's width; its label is drawn on a dark grey strip of height S above the
// image and clipped to the cell. Smaller images sit at the top left of their cell.
#pragma once

#include <string>
#include <vector>

#include "lumis/image/image.h"
#include "lumis/image/image8.h"

namespace lumis {

struct MontageCell {
    const Image* image; // not owned; must outlive the make_montage call
    std::string label;
    float exposure = 0; // stops, see tonemap.h
};

// Labels are drawn at this scale of the 5x7 bitmap font, with this margin around them.
constexpr int montage_label_scale = 2;
constexpr int montage_label_margin = 3;

// Height of the label strip above every image.
int label_strip_height();

// Every row must have at least one cell, every cell a non-empty image, and padding must be
// >= 0; else throws lumis::Error.
Image8 make_montage(const std::vector<std::vector<MontageCell>>& rows, int padding = 8);

} // namespace lumis
