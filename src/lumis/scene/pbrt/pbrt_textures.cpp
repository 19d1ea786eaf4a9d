// pbrt-v4's Texture directive. Until lumis evaluates textures at each shading point (with uv
// mappings and filtering through OpenImageIO), a texture stands for its mean value: exact for
// "constant" and for "scale" and "mix" of constants, an approximation (with a warning where it
// is used) for images, checkerboards and the procedural ones.
#include <fmt/format.h>

#include "lumis/image/image_io.h"
#include "lumis/math/error.h"
#include "lumis/scene/pbrt/scene_builder.h"

namespace lumis::pbrt {

namespace {

Error error_at(const FileLocation& loc, const std::string& message) {
    return Error(loc.file, loc.line, loc.column, message);
}

Rgb mean_colour(const Image& image) {
    double r = 0, g = 0, b = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            r += image.at(x, y).r;
            g += image.at(x, y).g;
            b += image.at(x, y).b;
        }
    const double n = double(image.width()) * double(image.height());
    return Rgb(float(r / n), float(g / n), float(b / n));
}

} // namespace

TextureApproximation SceneBuilder::texture_input(const ParamList& params, const std::string& name,
                                                 bool spectrum, Rgb fallback,
                                                 const FileLocation& loc) {
    const Param* p = params.find(name);
    if (!p) return {fallback, true};
    if (p->type == ParamType::texture) {
        auto& table = spectrum ? spectrum_textures_ : float_textures_;
        const auto it = table.find(p->strings[0]);
        if (it == table.end())
            throw error_at(p->location,
                           fmt::format("texture '{}' is not defined (as a {} "
                                       "texture)",
                                       p->strings[0], spectrum ? "spectrum" : "float"));
        return it->second;
    }
    if (p->type == ParamType::real && p->numbers.size() == 1)
        return {Rgb(float(p->numbers[0])), true};
    if (spectrum) return {*spectrum_param(params, name, true, loc), true};
    throw error_at(p->location, fmt::format("\"{} {}\": expected a float or a texture",
                                            param_type_name(p->type), name));
}

void SceneBuilder::texture(const std::string& name, const std::string& value_type,
                           const std::string& texture_class, const ParamList& params,
                           const FileLocation& loc) {
    require_world("Texture", loc);
    if (value_type != "float" && value_type != "spectrum")
        throw error_at(loc, fmt::format("Texture \"{}\": type must be \"float\" or \"spectrum\", "
                                        "got \"{}\"",
                                        name, value_type));
    const bool spectrum = value_type == "spectrum";
    const auto input = [&](const char* n, Rgb fallback) {
        return texture_input(params, n, spectrum, fallback, loc);
    };
    TextureApproximation t;
    const std::string& c = texture_class;
    if (c == "constant") {
        t = input("value", Rgb(1.0f));
    } else if (c == "scale") {
        const TextureApproximation a = input("tex", Rgb(1.0f));
        const TextureApproximation s = texture_input(params, "scale", false, Rgb(1.0f), loc);
        t = {a.value * s.value.r, a.exact && s.exact};
    } else if (c == "mix" || c == "directionmix") {
        const TextureApproximation a = input("tex1", Rgb(0.0f)), b = input("tex2", Rgb(1.0f));
        const TextureApproximation amount =
            c == "mix" ? texture_input(params, "amount", false, Rgb(0.5f), loc)
                       : TextureApproximation{Rgb(0.5f), false};
        params.find("dir");
        const float m = amount.value.r;
        t = {a.value * (1 - m) + b.value * m, a.exact && b.exact && amount.exact};
    } else if (c == "checkerboard") {
        const TextureApproximation a = input("tex1", Rgb(1.0f)), b = input("tex2", Rgb(0.0f));
        t = {(a.value + b.value) * 0.5f, false};
    } else if (c == "bilerp") {
        const Rgb v = input("v00", Rgb(0.0f)).value + input("v01", Rgb(1.0f)).value +
                      input("v10", Rgb(0.0f)).value + input("v11", Rgb(1.0f)).value;
        t = {v * 0.25f, false};
    } else if (c == "imagemap") {
        std::string file = params.get_string("filename", "");
        if (file.empty()) throw error_at(loc, "imagemap: no \"string filename\"");
        if (file[0] != '/') file = directory_ + "/" + file;
        Rgb mean = mean_colour(read_image(file));
        mean = mean * float(params.get_float("scale", 1));
        if (params.get_bool("invert", false)) mean = Rgb(1.0f) - mean;
        if (!spectrum) mean = Rgb(0.2126f * mean.r + 0.7152f * mean.g + 0.0722f * mean.b);
        t = {mean, false};
    } else {
        warnings_.warn(loc, fmt::format("Texture class \"{}\" is not supported yet; it stands for "
                                        "0.5",
                                        c));
        (spectrum ? spectrum_textures_ : float_textures_)[name] = {Rgb(0.5f), false};
        return;
    }
    // Mapping, filtering and encoding matter once textures are evaluated per point.
    for (const char* later : {"mapping", "uscale", "vscale", "udelta", "vdelta", "v1", "v2",
                              "filter", "maxanisotropy", "encoding", "wrap"})
        params.find(later);
    (spectrum ? spectrum_textures_ : float_textures_)[name] = t;
    warnings_.report_unused(params, fmt::format("Texture \"{}\" \"{}\"", name, c));
}

} // namespace lumis::pbrt
