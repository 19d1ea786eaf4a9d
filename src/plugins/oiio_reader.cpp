#include "oiio_reader.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include <OpenImageIO/imageio.h>

namespace {

bool fail(LumisOiioImage* out, std::string what) {
    if (what.empty()) what = "cannot read this image";
    for (char& c : what)
        if (c == '\n') c = ' ';
    std::strncpy(out->error, what.c_str(), sizeof(out->error) - 1);
    return false;
}

// Float data is linear; integer data is sRGB unless the reader reports a linear colour space
// (pbrt-v4 treats 8-bit images the same way).
bool is_srgb_encoded(const OIIO::ImageSpec& spec) {
    if (spec.format.is_floating_point()) return false;
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    return space != "Linear" && space != "linear";
}

} // namespace

extern "C" bool lumis_oiio_read(const char* path, LumisOiioImage* out) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return fail(out, OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return fail(out, "the image has no pixels");
    if (spec.depth > 1) return fail(out, "volume images are not supported");
    const size_t count = size_t(spec.width) * spec.height * spec.nchannels;
    float* pixels = static_cast<float*>(std::malloc(count * sizeof(float)));
    if (!pixels) return fail(out, "out of memory");
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels)) {
        std::free(pixels);
        return fail(out, in->geterror());
    }
    in->close();
    out->width = spec.width;
    out->height = spec.height;
    out->channels = spec.nchannels;
    out->pixels = pixels;
    out->srgb = is_srgb_encoded(spec);
    return true;
}
