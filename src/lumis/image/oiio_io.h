// Reading any image format OpenImageIO knows (Radiance HDR, JPEG, TGA, TIFF, …) into a linear
// RGB Image. lumis reads EXR (OpenEXR, with its layers), PFM (pbrt's scale convention) and PNG
// (libpng) itself, and everything else through OpenImageIO (Debian's libopenimageio-dev).
#pragma once

#include <string>

#include "lumis/image/image.h"

namespace lumis {

// The first subimage's first three channels as linear RGB (a one- or two-channel image is grey:
// its first channel goes to all three). Integer formats are taken as sRGB-encoded unless the file
// says it is linear, as pbrt-v4 does for 8-bit images; float formats are linear already.
// Throws lumis::Error "PATH: what is wrong" for a missing, unknown, truncated or empty file, or
// for non-finite pixels.
Image read_image_oiio(const std::string& path);

} // namespace lumis
