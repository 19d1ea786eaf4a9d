#include "lumis/math/named_spectra.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>

#include "lumis/math/cie.h"

#ifndef LUMIS_DEFAULT_SPECTRA_DIR
#error "the build defines LUMIS_DEFAULT_SPECTRA_DIR (root CMakeLists.txt)"
#endif

namespace lumis {
namespace {

constexpr const char* kIlluminantPrefix = "stdillum-";

std::vector<std::string> make_names() {
    std::vector<std::string> names;
    for (const char* metal : {"Ag", "Al", "Au", "Cu", "CuZn", "MgO", "TiO2"})
        for (const char* part : {"eta", "k"})
            names.push_back(std::string("metal-") + metal + "-" + part);
    for (const char* glass : {"BK7", "BAF10", "FK51A", "LASF9", "F5", "F10", "F11"})
        names.push_back(std::string("glass-") + glass);
    for (const char* illum : {"A", "D50", "D65", "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8",
                              "F9", "F10", "F11", "F12"})
        names.push_back(std::string(kIlluminantPrefix) + illum);
    return names;
}

bool is_illuminant(const std::string& name) { return name.rfind(kIlluminantPrefix, 0) == 0; }

// colord's name of the illuminant stdillum-<X>: CIE-<X>.
std::string colord_name(const std::string& name) {
    return "CIE-" + name.substr(std::char_traits<char>::length(kIlluminantPrefix));
}

// The file a known name is read from.
std::string file_of(const std::string& name) {
    if (is_illuminant(name)) return cie::colord_dir() + "/illuminant/" + colord_name(name) + ".sp";
    return spectra_dir() + "/" + name + ".csv";
}

PiecewiseLinearSpectrum load(const std::string& name) {
    if (is_illuminant(name)) return cie::read_illuminant(colord_name(name));
    return PiecewiseLinearSpectrum::read_csv(file_of(name));
}

} // namespace

const std::vector<std::string>& named_spectrum_names() {
    static const std::vector<std::string> names = make_names();
    return names;
}

std::string named_spectrum_list() {
    std::string list;
    for (const std::string& n : named_spectrum_names()) list += (list.empty() ? "" : ", ") + n;
    return list;
}

std::string spectra_dir() {
    const char* env = std::getenv("LUMIS_SPECTRA_DIR");
    return env && *env ? env : LUMIS_DEFAULT_SPECTRA_DIR;
}

const PiecewiseLinearSpectrum* named_spectrum(const std::string& name) {
    const auto& names = named_spectrum_names();
    if (std::find(names.begin(), names.end(), name) == names.end()) return nullptr;
    // Keyed by the file's path, so a changed LUMIS_SPECTRA_DIR reads the other file; the
    // pointers stay valid because entries are never removed.
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<const PiecewiseLinearSpectrum>> loaded;
    const std::lock_guard lock(mutex);
    auto& slot = loaded[file_of(name)];
    if (!slot) slot = std::make_unique<const PiecewiseLinearSpectrum>(load(name));
    return slot.get();
}

} // namespace lumis
