#include "lumis/image/oiio_io.h"

#include <cmath>
#include <cstdlib>
#include <memory>

#include "lumis/image/oiio_plugin.h"
#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"
#include "plugins/oiio_reader.h"

namespace lumis {

namespace {
using ReadFunction = bool (*)(const char*, LumisOiioImage*);
} // namespace

Image read_image_oiio(const std::string& path) {
    LumisOiioImage raw;
    if (!reinterpret_cast<ReadFunction>(oiio_plugin_symbol(kLumisOiioReadSymbol))(path.c_str(),
                                                                                  &raw))
        throw Error(path + ": " + raw.error);
    const std::unique_ptr<float, decltype(&std::free)> owned(raw.pixels, &std::free);
    const int channels = raw.channels;
    Image image(raw.width, raw.height);
    for (int y = 0; y < raw.height; ++y)
        for (int x = 0; x < raw.width; ++x) {
            const float* p = raw.pixels + (size_t(y) * raw.width + x) * channels;
            // One or two channels are grey; a fourth (alpha) is left out.
            float c[3] = {p[0], channels >= 3 ? p[1] : p[0], channels >= 3 ? p[2] : p[0]};
            for (float& v : c) {
                if (!std::isfinite(v))
                    throw Error(path + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                ") is not finite");
                if (raw.srgb) v = srgb_decode(v);
            }
            image.at(x, y) = Rgb(c[0], c[1], c[2]);
        }
    return image;
}

} // namespace lumis
