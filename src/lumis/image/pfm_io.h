// PFM (portable float map), the simplest float image format, used by the reference renders in
// shared/refs. A PFM file is a text header followed by raw 32-bit floats:
//   "PF" (RGB) or "Pf" (grey)  whitespace  width  whitespace  height  whitespace  scale  one
//   whitespace character, then width * height * channels floats, rows from BOTTOM to TOP.
// The sign of `scale` gives the byte order of the floats (negative = little endian); its
// magnitude is a factor the values are multiplied by, which is how pbrt reads it too.
#pragma once

#include <string>

#include "lumis/image/image.h"

namespace lumis {

// Writes a "PF" file in this machine's byte order with |scale| = 1 (atomically).
void write_pfm(const std::string& path, const Image& image);

// Reads "PF" and "Pf" files (grey is replicated to R, G, B) and flips the rows to lumis's
// top-to-bottom order. A bad header, an absurd size or truncated pixel data throws lumis::Error.
Image read_pfm(const std::string& path);

} // namespace lumis
