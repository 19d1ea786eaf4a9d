#include "lumis/image/montage.h"

#include <algorithm>

#include "lumis/image/bitmap_font.h"
#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"

namespace lumis {

namespace {

constexpr uint8_t background = 24; // between the cells
constexpr uint8_t strip_grey = 64; // behind the labels
constexpr uint8_t text_white = 255;

// Copies `src` into `dst` with its top-left corner at (x0, y0); `dst` must be large enough.
void blit(Image8& dst, const Image8& src, int x0, int y0) {
    for (int y = 0; y < src.height; ++y)
        std::copy_n(src.at(0, y), size_t(src.width) * 3, dst.at(x0, y0 + y));
}

// The label strip of one cell, drawn separately so a long label is clipped at the cell's edge
// instead of running into its neighbour. A label too long for the cell at the usual scale is
// drawn at half of it (vertically centred) before it is clipped.
Image8 label_strip(const std::string& label, int width) {
    Image8 strip(width, label_strip_height());
    std::fill(strip.rgb.begin(), strip.rgb.end(), strip_grey);
    const int room = width - 2 * montage_label_margin;
    const int scale = text_width(label, montage_label_scale) <= room
                          ? montage_label_scale
                          : std::max(1, montage_label_scale / 2);
    const int y = (label_strip_height() - text_height(scale)) / 2;
    draw_text(strip, montage_label_margin, y, label, scale, text_white, text_white, text_white);
    return strip;
}

void check_layout(const std::vector<std::vector<MontageCell>>& rows, int padding) {
    if (padding < 0)
        throw Error("make_montage: padding must be >= 0, got " + std::to_string(padding));
    if (rows.empty()) throw Error("make_montage: no rows");
    for (size_t r = 0; r < rows.size(); ++r) {
        if (rows[r].empty()) throw Error("make_montage: row " + std::to_string(r) + " is empty");
        for (const MontageCell& cell : rows[r])
            if (!cell.image || cell.image->empty())
                throw Error("make_montage: cell '" + cell.label + "' has no image");
    }
}

int row_width(const std::vector<MontageCell>& row, int padding) {
    int width = padding;
    for (const MontageCell& cell : row) width += cell.image->width() + padding;
    return width;
}

int row_height(const std::vector<MontageCell>& row) {
    int height = 0;
    for (const MontageCell& cell : row) height = std::max(height, cell.image->height());
    return label_strip_height() + height;
}

} // namespace

int label_strip_height() { return text_height(montage_label_scale) + 2 * montage_label_margin; }

Image8 make_montage(const std::vector<std::vector<MontageCell>>& rows, int padding) {
    check_layout(rows, padding);
    int width = 0, height = padding;
    for (const auto& row : rows) {
        width = std::max(width, row_width(row, padding));
        height += row_height(row) + padding;
    }
    Image8 montage(width, height);
    std::fill(montage.rgb.begin(), montage.rgb.end(), background);

    int y = padding;
    for (const auto& row : rows) {
        int x = padding;
        for (const MontageCell& cell : row) {
            blit(montage, label_strip(cell.label, cell.image->width()), x, y);
            blit(montage, tonemap_srgb8(*cell.image, cell.exposure), x, y + label_strip_height());
            x += cell.image->width() + padding;
        }
        y += row_height(row) + padding;
    }
    return montage;
}

} // namespace lumis
