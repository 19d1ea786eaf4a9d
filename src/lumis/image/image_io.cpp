#include "lumis/image/image_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "lumis/image/exr_io.h"
#include "lumis/image/oiio_io.h"
#include "lumis/image/pfm_io.h"
#include "lumis/image/png_io.h"
#include "lumis/math/error.h"

namespace lumis {

namespace {

// The extension with its dot, in lower case: "out.EXR" -> ".exr", "out" -> "".
std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

[[noreturn]] void unsupported_output(const std::string& path) {
    throw Error("unsupported output format '" + lower_extension(path) + "' for '" + path +
                "' (expected .exr, .pfm or .png)");
}

} // namespace

void write_image(const std::string& path, const Image& image, const std::vector<NamedLayer>& layers,
                 float exposure_stops) {
    const std::string ext = lower_extension(path);
    if (ext == ".exr") return write_exr(path, image, layers);
    if (ext == ".pfm") return write_pfm(path, image);
    if (ext == ".png") return write_png(path, image, exposure_stops);
    unsupported_output(path);
}

Image read_image(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".exr") return read_exr(path);
    if (ext == ".pfm") return read_pfm(path);
    if (ext == ".png") return read_png(path);
    return read_image_oiio(path);
}

} // namespace lumis
