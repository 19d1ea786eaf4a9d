// PNG input and output: 8-bit sRGB, for looking at renders, not for measuring them (use EXR or
// PFM for that). Writing tone-maps linear radiance with tonemap.h; reading decodes back to
// linear, which is lossy (8 bits per channel) but handy for tests and for textures.
#pragma once

#include <string>

#include "lumis/image/image.h"
#include "lumis/image/image8.h"

namespace lumis {

// Tone-maps `linear` (2^exposure_stops, clip, sRGB curve) and writes it as 8-bit RGB.
void write_png(const std::string& path, const Image& linear, float exposure_stops = 0);

// Writes already tone-mapped 8-bit sRGB values as they are (atomically).
void write_png8(const std::string& path, const Image8& image);

// Reads any PNG (grey, RGB, RGBA, palette; 8 or 16 bit) as 8-bit sRGB RGB; alpha is dropped.
Image8 read_png8(const std::string& path);

// read_png8, then decodes every value from sRGB to linear.
Image read_png(const std::string& path);

} // namespace lumis
