// Tone mapping: from linear radiance to the 8-bit sRGB values a screen shows, and back.
// lumis's tone mapping is deliberately the simplest honest one: scale by 2^exposure, clip to
// [0, 1], apply the sRGB transfer curve. No filmic curve hides noise or fireflies.
#pragma once

#include <cstdint>

#include "lumis/image/image.h"
#include "lumis/image/image8.h"

namespace lumis {

// The sRGB OETF (IEC 61966-2-1): a linear segment near black, then a 1/2.4 power curve,
//   v <= 0.0031308:  12.92 v          otherwise:  1.055 v^(1/2.4) - 0.055
// Input and output in [0, 1].
float srgb_encode(float linear);

// The exact inverse of srgb_encode:
//   e <= 0.04045:  e / 12.92          otherwise:  ((e + 0.055) / 1.055)^2.4
float srgb_decode(float encoded);

// Linear value -> 8-bit sRGB code: clip to [0, 1], encode, round to nearest. NaN maps to 0.
uint8_t linear_to_srgb8(float linear);

// 8-bit sRGB code -> linear value in [0, 1].
float srgb8_to_linear(uint8_t code);

// Exposure in photographic stops: +1 doubles the radiance, -1 halves it.
float exposure_factor(float stops);

// Scales `linear` by 2^exposure_stops and encodes every pixel with linear_to_srgb8.
Image8 tonemap_srgb8(const Image& linear, float exposure_stops = 0);

} // namespace lumis
