#include "lumis/image/tonemap.h"

#include <cmath>

namespace lumis {

float srgb_encode(float linear) {
    if (linear <= 0.0031308f) return 12.92f * linear;
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
    if (encoded <= 0.04045f) return encoded / 12.92f;
    return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

uint8_t linear_to_srgb8(float linear) {
    // Written as !(v > 0) so that NaN, which fails every comparison, also lands on black.
    if (!(linear > 0)) return 0;
    if (linear >= 1) return 255;
    return uint8_t(std::lround(255.0f * srgb_encode(linear)));
}

float srgb8_to_linear(uint8_t code) { return srgb_decode(code / 255.0f); }

float exposure_factor(float stops) { return std::exp2(stops); }

Image8 tonemap_srgb8(const Image& linear, float exposure_stops) {
    const float k = exposure_factor(exposure_stops);
    Image8 out(linear.width(), linear.height());
    for (int y = 0; y < linear.height(); ++y)
        for (int x = 0; x < linear.width(); ++x) {
            const Rgb p = linear.at(x, y) * k;
            out.set(x, y, linear_to_srgb8(p.r), linear_to_srgb8(p.g), linear_to_srgb8(p.b));
        }
    return out;
}

} // namespace lumis
