// Image8: an 8-bit sRGB-encoded RGB image, the output of tone mapping (PNG files, montages).
// Unlike Image it holds display values, not radiance: never average or compare these.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lumis {

struct Image8 {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb; // width * height * 3 bytes, rows top to bottom, R G B per pixel

    Image8() = default;
    Image8(int w, int h) : width(w), height(h), rgb(size_t(w) * h * 3) {}

    uint8_t* at(int x, int y) { return &rgb[(size_t(y) * width + x) * 3]; }
    const uint8_t* at(int x, int y) const { return &rgb[(size_t(y) * width + x) * 3]; }

    void set(int x, int y, uint8_t r, uint8_t g, uint8_t b) {
        uint8_t* p = at(x, y);
        p[0] = r, p[1] = g, p[2] = b;
    }
};

} // namespace lumis
