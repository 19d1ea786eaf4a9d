#include "lumis/math/cie.h"

#include <cstdlib>
#include <filesystem>

#include "lumis/math/cgats.h"
#include "lumis/math/error.h"

namespace lumis::cie {
namespace {

// The sets of a colord file, or an Error that says where the file comes from.
std::vector<PiecewiseLinearSpectrum> read_colord(const std::string& path, size_t sets) {
    if (!std::filesystem::exists(path))
        throw Error(path + ": not found; it is part of Debian's colord-data package "
                           "(apt-get install colord-data), or set LUMIS_COLORD_DIR to its "
                           "directory (default /usr/share/colord)");
    auto spectra = read_cgats_spectra(path);
    if (spectra.size() != sets)
        throw Error(path + ": expected " + std::to_string(sets) + " data sets, read " +
                    std::to_string(spectra.size()));
    return spectra;
}

} // namespace

std::string colord_dir() {
    const char* env = std::getenv("LUMIS_COLORD_DIR");
    return env && *env ? env : "/usr/share/colord";
}

Tables load_tables(const std::string& dir) {
    auto cmf = read_colord(dir + "/cmf/CIE1931-2deg-XYZ.cmf", 3);
    auto d65 = read_colord(dir + "/illuminant/CIE-D65.sp", 1);
    return {std::move(cmf[0]), std::move(cmf[1]), std::move(cmf[2]), std::move(d65[0])};
}

const Tables& tables() {
    static const Tables t = load_tables(colord_dir());
    return t;
}

PiecewiseLinearSpectrum read_illuminant(const std::string& name) {
    return std::move(read_colord(colord_dir() + "/illuminant/" + name + ".sp", 1)[0]);
}

std::array<double, 3> xyz_to_linear_srgb(const Xyz& xyz) {
    std::array<double, 3> rgb{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) rgb[i] += kXyzToLinearSrgb[i][j] * xyz[j];
    return rgb;
}

} // namespace lumis::cie
