#include "lumis/image/oiio_plugin.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "lumis/math/error.h"

namespace lumis {

namespace {

void* load_module(std::string& error) {
    std::vector<std::string> candidates = {LUMIS_OIIO_PLUGIN_PATH};
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back((exe.parent_path() / LUMIS_OIIO_PLUGIN_NAME).string());
    for (const std::string& path : candidates)
        if (void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) return module;
    const char* why = dlerror();
    error = why ? why : "not found";
    return nullptr;
}

} // namespace

void* oiio_plugin_symbol(const char* name) {
    static std::once_flag once;
    static void* module = nullptr;
    static std::string error;
    std::call_once(once, [] { module = load_module(error); });
    if (!module)
        throw Error(std::string("the OpenImageIO plugin (") + LUMIS_OIIO_PLUGIN_NAME +
                    ") cannot be loaded: " + error);
    void* symbol = dlsym(module, name);
    if (!symbol)
        throw Error(std::string("the OpenImageIO plugin (") + LUMIS_OIIO_PLUGIN_NAME + ") has no " +
                    name);
    return symbol;
}

} // namespace lumis
