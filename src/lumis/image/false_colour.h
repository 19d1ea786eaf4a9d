// False colour: a scalar per pixel (an error, a variance) shown through a perceptually uniform
// colour map, viridis (van der Walt & Smith, matplotlib 2015): lightness rises monotonically
// from dark blue to yellow, so equal steps of the value look like equal steps, also in grey.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "lumis/image/image8.h"

namespace lumis {

// The viridis colour of t in [0, 1] (clamped; NaN as 0), as 8-bit sRGB codes. The map is
// interpolated linearly between nine of matplotlib's viridis entries, t = 0, 1/8, …, 1.
std::array<uint8_t, 3> viridis(float t);

// values (width × height, rows top to bottom) mapped linearly from [lo, hi] to viridis.
Image8 false_colour(const std::vector<float>& values, int width, int height, float lo, float hi);

// The q-quantile (0 ≤ q ≤ 1) of the finite values (0 if none): a colour range that one
// firefly does not stretch.
float quantile(std::vector<float> values, float q);

} // namespace lumis
