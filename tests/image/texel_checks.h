// The image the MIP-map tests read (of the image layer: tests above it include it): n × n texels
// alternating 0 and 255 (a checkerboard of single texels, (0, 0) black), whose every level above
// the finest averages to ½.
#pragma once

#include <cstdint>

#include "lumis/image/image8.h"

namespace lumis::testing_support {

inline Image8 texel_checks(int n) {
    Image8 im(n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const uint8_t v = (x + y) % 2 ? 255 : 0;
            im.set(x, y, v, v, v);
        }
    return im;
}

} // namespace lumis::testing_support
