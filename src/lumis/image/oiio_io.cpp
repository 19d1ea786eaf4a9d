#include "lumis/image/oiio_io.h"

#include <cmath>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"

namespace lumis {

namespace {

[[noreturn]] void fail(const std::string& path, std::string what) {
    // OpenImageIO's messages often repeat the path; keep them on one line.
    for (char& c : what)
        if (c == '\n') c = ' ';
    throw Error(path + ": " + (what.empty() ? "cannot read this image" : what));
}

// Does the file store sRGB-encoded values? Float data is linear; integer data is sRGB unless the
// reader reports a linear colour space.
bool is_srgb_encoded(const OIIO::ImageSpec& spec) {
    if (spec.format.is_floating_point()) return false;
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    return space != "Linear" && space != "linear";
}

} // namespace

Image read_image_oiio(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) fail(path, OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        fail(path, "the image has no pixels");
    if (spec.depth > 1) fail(path, "volume images are not supported");
    const int channels = spec.nchannels;
    std::vector<float> data(size_t(spec.width) * spec.height * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()))
        fail(path, in->geterror());
    in->close();

    const bool srgb = is_srgb_encoded(spec);
    Image image(spec.width, spec.height);
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x) {
            const float* p = &data[(size_t(y) * spec.width + x) * channels];
            float c[3] = {p[0], channels >= 3 ? p[1] : p[0], channels >= 3 ? p[2] : p[0]};
            for (float& v : c) {
                if (!std::isfinite(v))
                    fail(path, "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                   ") is not finite");
                if (srgb) v = srgb_decode(v);
            }
            image.at(x, y) = Rgb(c[0], c[1], c[2]);
        }
    return image;
}

} // namespace lumis
