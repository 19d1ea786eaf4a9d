#include "lumis/scene/pbrt/pbrt_procedural_textures.h"

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/textures/dots_texture.h"
#include "lumis/textures/marble_texture.h"
#include "lumis/textures/noise_textures.h"

namespace lumis::pbrt {

namespace {

// "octaves" (default 8): a count, so not negative.
int octaves_param(const ParamList& params) {
    const int octaves = params.get_int("octaves", 8);
    if (octaves < 0) {
        const FileLocation& at = params.find("octaves")->location;
        throw Error(at.file, at.line, at.column,
                    fmt::format("\"octaves\" must not be negative, got {}", octaves));
    }
    return octaves;
}

float roughness_param(const ParamList& params) { return float(params.get_float("roughness", 0.5)); }

// Parameters are read into locals, in pbrt-v4's order, so that of two bad ones the same is
// reported whatever order a compiler evaluates arguments in.
std::shared_ptr<const FloatTexture> float_procedural(const std::string& c, const ParamList& params,
                                                     const TextureMapping3D& mapping) {
    if (c == "windy") return std::make_shared<WindyTexture>(mapping);
    const int octaves = octaves_param(params);
    const float omega = roughness_param(params);
    if (c == "fbm") return std::make_shared<FBmTexture>(mapping, octaves, omega);
    return std::make_shared<WrinkledTexture>(mapping, octaves, omega);
}

std::shared_ptr<const SpectrumTexture> marble(const ParamList& params,
                                              const TextureMapping3D& mapping) {
    const int octaves = octaves_param(params);
    const float omega = roughness_param(params);
    const float scale = float(params.get_float("scale", 1));
    const float variation = float(params.get_float("variation", 0.2));
    return std::make_shared<MarbleTexture>(mapping, octaves, omega, scale, variation);
}

} // namespace

template <typename T>
std::shared_ptr<const Texture<T>> procedural_texture(const std::string& c, const ParamList& params,
                                                     const Transform& render_from_texture,
                                                     const FileLocation& loc,
                                                     const TextureInputs<T>& inputs) {
    constexpr bool spectrum = std::is_same_v<T, Rgb>;
    if (c == "dots") {
        // The mapping first, as pbrt-v4 reads it (the order its errors come in).
        const TextureMapping2D mapping = inputs.mapping_2d();
        return std::make_shared<DotsTexture<T>>(mapping, inputs.input("inside", 1),
                                                inputs.input("outside", 0));
    }
    const bool float_class = c == "fbm" || c == "wrinkled" || c == "windy";
    if (!float_class && c != "marble") return nullptr;
    if (float_class == spectrum)
        throw Error(loc.file, loc.line, loc.column,
                    fmt::format("\"{}\" is a {} texture in pbrt-v4, not a {} one", c,
                                spectrum ? "float" : "spectrum", spectrum ? "spectrum" : "float"));
    const TextureMapping3D mapping(render_from_texture.inverse());
    if constexpr (spectrum)
        return marble(params, mapping);
    else
        return float_procedural(c, params, mapping);
}

template std::shared_ptr<const FloatTexture>
procedural_texture<float>(const std::string&, const ParamList&, const Transform&,
                          const FileLocation&, const TextureInputs<float>&);
template std::shared_ptr<const SpectrumTexture>
procedural_texture<Rgb>(const std::string&, const ParamList&, const Transform&, const FileLocation&,
                        const TextureInputs<Rgb>&);

} // namespace lumis::pbrt
