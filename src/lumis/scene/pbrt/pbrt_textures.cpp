// pbrt-v4's Texture directive: float and spectrum textures evaluated at each shading point
// (textures/): constant, scale, mix, directionmix, checkerboard (2D and 3D), bilerp and
// imagemap, with pbrt-v4's parameter names and defaults (https://pbrt.org/fileformat-v4,
// "Textures"), and the procedural ones (pbrt_procedural_textures.cpp). A parameter of a
// material or shape that names a texture reads it per point; one given as a value is a constant
// texture. ptex is not supported yet: it stands for a constant, with a warning.
#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include "lumis/image/texture_file.h"
#include "lumis/math/error.h"
#include "lumis/scene/pbrt/pbrt_procedural_textures.h"
#include "lumis/scene/pbrt/scene_builder.h"
#include "lumis/textures/bilerp_texture.h"
#include "lumis/textures/checkerboard_texture.h"
#include "lumis/textures/image_texture.h"
#include "lumis/textures/mix_texture.h"
#include "lumis/textures/scale_texture.h"
#include "lumis/textures/scene_spectrum_texture.h"

namespace lumis::pbrt {

namespace {

Error error_at(const FileLocation& loc, const std::string& message) {
    return Error(loc.file, loc.line, loc.column, message);
}

// pbrt-v4's TextureMapping2D::Create: "mapping" uv (default), spherical, cylindrical, planar.
TextureMapping2D texture_mapping(const ParamList& params, const Transform& render_from_texture) {
    const std::string type = params.get_string("mapping", "uv");
    const auto f = [&](const char* name, float fallback) {
        return float(params.get_float(name, fallback));
    };
    if (type == "uv")
        return TextureMapping2D::uv(f("uscale", 1), f("vscale", 1), f("udelta", 0), f("vdelta", 0));
    if (type == "spherical") return TextureMapping2D::spherical(render_from_texture.inverse());
    if (type == "cylindrical") return TextureMapping2D::cylindrical(render_from_texture.inverse());
    if (type == "planar")
        return TextureMapping2D::planar(
            render_from_texture.inverse(), params.get_vector3("v1").value_or(Vec3(1, 0, 0)),
            params.get_vector3("v2").value_or(Vec3(0, 1, 0)), f("udelta", 0), f("vdelta", 0));
    throw error_at(params.find("mapping")->location,
                   fmt::format("unknown texture mapping \"{}\" (expected uv, spherical, "
                               "cylindrical or planar)",
                               type));
}

template <typename T>
const std::shared_ptr<const T>&
named_texture(const std::map<std::string, std::shared_ptr<const T>>& table, const Param& p,
              const char* kind) {
    const auto it = table.find(p.strings[0]);
    if (it == table.end())
        throw error_at(p.location, fmt::format("texture '{}' is not defined (as a {} texture)",
                                               p.strings[0], kind));
    return it->second;
}

} // namespace

// The encoding of an image's integer texels as pbrt-v4 reads them: a PNG's is the one asked for,
// every other 8-bit format's (JPEG, TGA, BMP, …) is sRGB whatever was asked; float texels are
// linear anyway (image/texture_file.h).
ColorEncoding SceneBuilder::image_encoding(const std::string& file, const std::string& requested) {
    const ColorEncoding asked = color_encoding_from_name(requested); // a typo is an error
    std::string ext = std::filesystem::path(file).extension().string();
    for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return ext == ".png" ? asked : ColorEncoding{ColorEncoding::srgb, 1};
}

const std::shared_ptr<const FloatTexture>& SceneBuilder::named_float_texture(const Param& p) const {
    return named_texture(float_textures_, p, "float");
}

const std::shared_ptr<const SpectrumTexture>&
SceneBuilder::named_spectrum_texture(const Param& p) const {
    return named_texture(spectrum_textures_, p, "spectrum");
}

std::shared_ptr<const FloatTexture> SceneBuilder::float_texture_param(const ParamList& params,
                                                                      const std::string& name,
                                                                      const FileLocation& loc) {
    const Param* p = params.find(name);
    if (!p) return nullptr;
    if (p->type == ParamType::texture) return named_float_texture(*p);
    return constant_texture(*float_param(params, name, loc));
}

std::shared_ptr<const SpectrumTexture>
SceneBuilder::spectrum_texture_param(const ParamList& params, const std::string& name,
                                     bool unbounded, const FileLocation& loc) {
    const Param* p = params.find(name);
    if (!p) return nullptr;
    if (p->type == ParamType::texture) return named_spectrum_texture(*p);
    const Rgb rgb = *spectrum_param(params, name, unbounded, loc);
    // A spectrum stays one for the spectral mode; RGB mode reads its reduction.
    if (auto table = spectrum_table(*p))
        return std::make_shared<SceneSpectrumTexture>(std::move(*table), rgb);
    return constant_texture(rgb);
}

std::shared_ptr<const TextureFile> SceneBuilder::texture_file(const std::string& name,
                                                              const TextureFileOptions& options,
                                                              const FileLocation& loc) {
    std::string file = name;
    if (!file.empty() && file[0] != '/') file = directory_ + "/" + file;
    if (!std::filesystem::exists(file))
        throw error_at(loc, fmt::format("image file '{}' not found", file));
    try {
        return std::make_shared<TextureFile>(file, options);
    } catch (const Error& e) {
        throw error_at(loc, e.what());
    }
}

template <typename T>
std::shared_ptr<const Texture<T>> SceneBuilder::make_texture(const std::string& texture_class,
                                                             const ParamList& params,
                                                             const FileLocation& loc) {
    constexpr bool spectrum = std::is_same_v<T, Rgb>;
    const auto input = [&](const char* n, float fallback) -> std::shared_ptr<const Texture<T>> {
        std::shared_ptr<const Texture<T>> t;
        if constexpr (spectrum)
            t = spectrum_texture_param(params, n, true, loc);
        else
            t = float_texture_param(params, n, loc);
        return t ? t : constant_texture(T(fallback));
    };
    const auto amount = [&](const char* n, float fallback) {
        const auto t = float_texture_param(params, n, loc);
        return t ? t : constant_texture(fallback);
    };
    const Transform render_from_texture = scene_->render_from_world() * state_.ctm;
    const std::string& c = texture_class;
    if (c == "constant") return input("value", 1);
    if (c == "scale") return std::make_shared<ScaleTexture<T>>(input("tex", 1), amount("scale", 1));
    if (c == "mix")
        return std::make_shared<MixTexture<T>>(input("tex1", 0), input("tex2", 1),
                                               amount("amount", 0.5f));
    if (c == "directionmix") {
        const Vec3 dir = params.get_vector3("dir").value_or(Vec3(0, 1, 0));
        return std::make_shared<DirectionMixTexture<T>>(input("tex1", 0), input("tex2", 1),
                                                        normalize(render_from_texture.vector(dir)));
    }
    if (c == "checkerboard") {
        const int dimension = params.get_int("dimension", 2);
        if (dimension == 3)
            return std::make_shared<CheckerboardTexture<T>>(render_from_texture.inverse(),
                                                            input("tex1", 1), input("tex2", 0));
        if (dimension != 2)
            throw error_at(
                params.find("dimension")->location,
                fmt::format("checkerboard: \"dimension\" must be 2 or 3, got {}", dimension));
        return std::make_shared<CheckerboardTexture<T>>(
            texture_mapping(params, render_from_texture), input("tex1", 1), input("tex2", 0));
    }
    if (c == "bilerp") {
        // Constants, as in pbrt-v4 (not textures).
        const auto corner = [&](const char* n, float fallback) {
            if constexpr (spectrum)
                return spectrum_param(params, n, true, loc).value_or(Rgb(fallback));
            else
                return float_param(params, n, loc).value_or(fallback);
        };
        return std::make_shared<BilerpTexture<T>>(texture_mapping(params, render_from_texture),
                                                  corner("v00", 0), corner("v01", 1),
                                                  corner("v10", 0), corner("v11", 1));
    }
    if (c == "imagemap") {
        const std::string name = params.get_string("filename", "");
        if (name.empty()) throw error_at(loc, "imagemap: no \"string filename\"");
        TextureFileOptions options;
        options.filter = texture_filter_from_name(params.get_string("filter", "bilinear"));
        options.wrap = texture_wrap_from_name(params.get_string("wrap", "repeat"));
        options.max_anisotropy = float(params.get_float("maxanisotropy", 8));
        options.encoding = image_encoding(name, params.get_string("encoding", "sRGB"));
        ImageTextureParams p;
        p.mapping = texture_mapping(params, render_from_texture);
        p.scale = float(params.get_float("scale", 1));
        p.invert = params.get_bool("invert", false);
        return std::make_shared<ImageTexture<T>>(texture_file(name, options, loc), p);
    }
    return procedural_texture<T>(
        c, params, render_from_texture, loc,
        {input, [&] { return texture_mapping(params, render_from_texture); }});
}

void SceneBuilder::texture(const std::string& name, const std::string& value_type,
                           const std::string& texture_class, const ParamList& params,
                           const FileLocation& loc) {
    require_world("Texture", loc);
    if (value_type != "float" && value_type != "spectrum")
        throw error_at(loc, fmt::format("Texture \"{}\": type must be \"float\" or \"spectrum\", "
                                        "got \"{}\"",
                                        name, value_type));
    const std::string where = fmt::format("Texture \"{}\" \"{}\"", name, texture_class);
    try {
        const bool made =
            value_type == "spectrum"
                ? bool(spectrum_textures_[name] = make_texture<Rgb>(texture_class, params, loc))
                : bool(float_textures_[name] = make_texture<float>(texture_class, params, loc));
        if (!made) {
            warnings_.warn(loc, fmt::format("Texture class \"{}\" is not supported yet; it stands "
                                            "for 0.5",
                                            texture_class));
            spectrum_textures_[name] = constant_texture(Rgb(0.5f));
            float_textures_[name] = constant_texture(0.5f);
            return; // its parameters are not reported as unused
        }
    } catch (const Error& e) {
        const std::string what = e.what();
        if (what.rfind(loc.file, 0) == 0) throw;
        throw error_at(loc, fmt::format("{}: {}", where, what));
    }
    warnings_.report_unused(params, where);
}

} // namespace lumis::pbrt
