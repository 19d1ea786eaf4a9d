// OpenEXR input and output. lumis writes 32-bit float channels (not half: a reference render
// must keep more than three significant digits), ZIP compressed:
//   R, G, B             the image itself, linear sRGB radiance
//   <name>.R/.G/.B      one group per extra layer (variance, per-technique contributions, ...)
// Reading accepts any pixel type (half, float, uint) and converts to float.
#pragma once

#include <string>
#include <vector>

#include "lumis/image/image.h"

namespace lumis {

// Writes `rgb` and `layers` to `path` (atomically). Every layer must have the size of `rgb`
// and a distinct, non-empty name; otherwise throws lumis::Error.
void write_exr(const std::string& path, const Image& rgb,
               const std::vector<NamedLayer>& layers = {});

// Reads the R, G, B channels. A grey image (only Y, or only R) is replicated to all three.
// The result has the size of the display window; pixels outside the file's data window are
// black, and data outside the display window is dropped.
Image read_exr(const std::string& path);

// Reads every layer "<name>.R/.G/.B" (channels grouped by the prefix before the last '.'),
// sorted by name, each with the same size and grey rule as read_exr.
std::vector<NamedLayer> read_exr_layers(const std::string& path);

} // namespace lumis
