#include "lumis/image/oiio_io.h"

#include <dlfcn.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>

#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"
#include "plugins/oiio_reader.h"

namespace lumis {

namespace {

using ReadFunction = bool (*)(const char*, LumisOiioImage*);

// The plugin's reader, loaded on first use: from the build tree where CMake put it, or else
// beside the running executable.
ReadFunction load_reader() {
    static std::once_flag once;
    static ReadFunction read = nullptr;
    static std::string error;
    std::call_once(once, [] {
        std::vector<std::string> candidates = {LUMIS_OIIO_PLUGIN_PATH};
        std::error_code ec;
        const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
        if (!ec) candidates.push_back((exe.parent_path() / LUMIS_OIIO_PLUGIN_NAME).string());
        for (const std::string& path : candidates)
            if (void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
                read = reinterpret_cast<ReadFunction>(dlsym(module, kLumisOiioReadSymbol));
                if (read) return;
            }
        const char* why = dlerror();
        error = why ? why : "not found";
    });
    if (!read)
        throw Error(std::string("the OpenImageIO plugin (") + LUMIS_OIIO_PLUGIN_NAME +
                    ") cannot be loaded: " + error);
    return read;
}

} // namespace

Image read_image_oiio(const std::string& path) {
    LumisOiioImage raw;
    if (!load_reader()(path.c_str(), &raw)) throw Error(path + ": " + raw.error);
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
