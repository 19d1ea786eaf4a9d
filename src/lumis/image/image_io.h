// Image files by extension: .exr, .pfm or .png (any letter case), and for reading anything
// OpenImageIO reads. This is the entry point the
// renderer and the command line use; the format-specific files do the work.
#pragma once

#include <string>
#include <vector>

#include "lumis/image/image.h"

namespace lumis {

// Writes `image` in the format named by the extension of `path`. `layers` are written only to
// EXR (the other formats have no room for them); `exposure_stops` applies only to PNG.
// Any other extension throws lumis::Error.
void write_image(const std::string& path, const Image& image,
                 const std::vector<NamedLayer>& layers = {}, float exposure_stops = 0);

// Reads the R, G, B image of an .exr, .pfm or .png file (PNG is decoded to linear), or of any
// other format OpenImageIO reads (.hdr, .jpg, .tga, .tif, …: oiio_io.h). Throws lumis::Error
// naming the file for a missing, unknown, truncated or empty file.
Image read_image(const std::string& path);

} // namespace lumis
