// pbrt-v4's lights: LightSource point, spot, distant and infinite, and AreaLightSource "diffuse".
// Colours are normalised as pbrt-v4 normalises them (lights.cpp, `scale /= SpectrumToPhotometric`):
// an RGB colour is taken as written, a blackbody or a spectrum is scaled to luminance 1 before
// `scale`; `power` and `illuminance` then set the scale as pbrt-v4 defines them.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lumis/image/image_io.h"
#include "lumis/lights/constant_environment.h"
#include "lumis/lights/distant_light.h"
#include "lumis/lights/image_environment.h"
#include "lumis/lights/point_light.h"
#include "lumis/lights/spot_light.h"
#include "lumis/math/blackbody.h"
#include "lumis/math/error.h"
#include "lumis/math/named_spectra.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/sampling/equal_area.h"
#include "lumis/scene/pbrt/scene_builder.h"

namespace lumis::pbrt {

namespace {

Error error_at(const FileLocation& loc, const std::string& message) {
    return Error(loc.file, loc.line, loc.column, message);
}

// A spectral colour outside the sRGB gamut (a narrow band, a very low temperature) has negative
// channels, which no light may emit: RGB mode clips them to 0 (--spectral keeps the spectrum).
Rgb clipped_to_gamut(Rgb c) {
    return {std::max(0.0f, c.r), std::max(0.0f, c.g), std::max(0.0f, c.b)};
}

// An emission colour: rgb as written; blackbody and spectra at luminance 1. None when absent.
std::optional<Rgb> illuminant(const ParamList& params, const std::string& name) {
    const Param* p = params.find(name);
    if (!p) return std::nullopt;
    switch (p->type) {
    case ParamType::rgb: {
        const Rgb c(float(p->numbers[0]), float(p->numbers[1]), float(p->numbers[2]));
        if (c.r < 0 || c.g < 0 || c.b < 0)
            throw error_at(p->location, fmt::format("\"rgb {}\" must not be negative", name));
        return c;
    }
    case ParamType::blackbody:
        return clipped_to_gamut(blackbody_rgb(p->numbers[0]));
    case ParamType::spectrum:
        if (!p->numbers.empty())
            return clipped_to_gamut(illuminant_to_rgb(
                PiecewiseLinearSpectrum::from_pairs(p->numbers, p->location.str())));
        if (const PiecewiseLinearSpectrum* s = named_spectrum(p->strings[0]))
            return clipped_to_gamut(illuminant_to_rgb(*s));
        throw error_at(p->location, fmt::format("unknown named spectrum '{}' (known: {})",
                                                p->strings[0], named_spectrum_list()));
    default:
        throw error_at(p->location, fmt::format("\"{} {}\": expected an rgb, blackbody or "
                                                "spectrum value",
                                                param_type_name(p->type), name));
    }
}

Vec3 point_param(const ParamList& params, const std::string& name, Vec3 fallback) {
    return params.get_point3(name).value_or(fallback);
}

} // namespace

std::optional<SceneSpectrum> SceneBuilder::light_spectrum(const ParamList& params,
                                                          const std::string& name) {
    const auto table = spectrum_table(params, name);
    const double y = table ? photometric(table->table()) : 0;
    if (!(y > 0)) return std::nullopt;
    return table->scaled(float(1 / y));
}

AreaEmission SceneBuilder::area_emission(const ParamList& params, const FileLocation& loc) {
    AreaEmission e;
    if (params.has("filename"))
        warnings_.warn(params.find("filename")->location,
                       "image area lights are not supported yet; the light emits its \"L\"");
    e.radiance = illuminant(params, "L").value_or(Rgb(1.0f));
    // A spectrum or blackbody stays one for --spectral.
    e.spectrum = light_spectrum(params, "L");
    e.scale = float(params.get_float("scale", 1));
    e.two_sided = params.get_bool("twosided", false);
    e.sampling = options_.light_sampling;
    params.get_float("power", -1); // applied per shape, which knows its area (add_shape)
    warnings_.report_unused(params, "AreaLightSource \"diffuse\"");
    (void)loc;
    return e;
}

void SceneBuilder::add_light(const std::string& type, const ParamList& params,
                             const FileLocation& loc) {
    const Transform& ctm = state_.ctm;
    float sc = float(params.get_float("scale", 1));
    const float power = float(params.get_float("power", -1));
    const std::string where = fmt::format("LightSource \"{}\"", type);
    // A spectrum or blackbody I or L stays one for --spectral, scaled as its RGB.
    const auto spectrum = [&](const char* name) -> std::optional<SceneSpectrum> {
        const auto table = light_spectrum(params, name);
        return table ? std::optional(table->scaled(sc)) : std::nullopt;
    };
    try {
        if (type == "point") {
            const Rgb I = illuminant(params, "I").value_or(Rgb(1.0f));
            if (power > 0) sc *= power / (4 * kPi);
            const Vec3 p = ctm.point(point_param(params, "from", {0, 0, 0}));
            scene_->add_light(
                std::make_shared<PointLight>(scene_->to_render(p), I * sc, spectrum("I")));
        } else if (type == "spot") {
            const Rgb I = illuminant(params, "I").value_or(Rgb(1.0f));
            const float cone = float(params.get_float("coneangle", 30));
            const float delta = float(params.get_float("conedeltaangle", 5));
            if (power > 0) {
                const float cos_end = std::cos(cone * kPi / 180);
                const float cos_start = std::cos((cone - delta) * kPi / 180);
                sc *= power / (2 * kPi * ((1 - cos_start) + (cos_start - cos_end) / 2));
            }
            const Vec3 from = point_param(params, "from", {0, 0, 0});
            const Vec3 to = point_param(params, "to", {0, 0, 1});
            scene_->add_light(std::make_shared<SpotLight>(scene_->to_render(ctm.point(from)),
                                                          ctm.vector(to - from), I * sc, cone,
                                                          delta, spectrum("I")));
        } else if (type == "distant") {
            const Rgb L = illuminant(params, "L").value_or(Rgb(1.0f));
            const float E = float(params.get_float("illuminance", -1));
            if (E > 0) sc *= E;
            const Vec3 from = point_param(params, "from", {0, 0, 0});
            const Vec3 to = point_param(params, "to", {0, 0, 1});
            scene_->add_light(
                std::make_shared<DistantLight>(ctm.vector(to - from), L * sc, spectrum("L")));
        } else if (type == "infinite") {
            add_infinite_light(params, sc, loc);
        } else {
            warnings_.warn(loc,
                           fmt::format("{} is not supported yet; the light is left out", where));
            return;
        }
    } catch (const Error& e) {
        const std::string what = e.what();
        if (what.rfind(loc.file, 0) == 0) throw;
        throw error_at(loc, fmt::format("{}: {}", where, what));
    }
    warnings_.report_unused(params, where);
}

namespace {

// pbrt-v4's illuminance of an equal-area map on an upward-facing (+z in the light's space)
// surface, which "illuminance" sets: the sum of luminance · cos θ over the texels of the upper
// hemisphere, times 2π / (texel count). (Each texel spans 4π / count sr, so this is half the
// illuminance proper; pbrt-v4's scale is E / this, and so is lumis', to render its picture.)
double pbrt_map_illuminance(const Image& image) {
    double sum = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const Vec3 w = equal_area_square_to_sphere(
                Vec2((x + 0.5f) / image.width(), (y + 0.5f) / image.height()));
            if (w.z <= 0) continue;
            const Rgb c = image.at(x, y);
            sum += (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) * w.z;
        }
    return sum * 2 * kPi / (double(image.width()) * image.height());
}

} // namespace

void SceneBuilder::add_infinite_light(const ParamList& params, float sc, const FileLocation& loc) {
    if (const Param* p = params.find("portal"))
        warnings_.warn(p->location, "portals are not supported yet; the map is sampled without");
    const float E = float(params.get_float("illuminance", -1));
    std::string file = params.get_string("filename", "");
    if (file.empty()) {
        const Rgb L = illuminant(params, "L").value_or(Rgb(1.0f));
        if (E > 0) sc *= E / kPi; // a uniform sky of radiance 1 gives illuminance π
        scene_->add_light(std::make_shared<ConstantEnvironment>(L * sc));
        return;
    }
    if (params.has("L"))
        throw error_at(loc, "infinite light: give \"L\" or \"filename\", not both");
    if (file[0] != '/') file = directory_ + "/" + file;
    Image image = read_image(file);
    const EnvLayout layout =
        image.width() == image.height() ? EnvLayout::equal_area : EnvLayout::latlong;
    if (layout == EnvLayout::latlong)
        warnings_.warn(loc, fmt::format("'{}' is not square: read as a lat-long map (+z up), "
                                        "which pbrt-v4 does not accept",
                                        file));
    if (E > 0) {
        if (layout != EnvLayout::equal_area)
            throw error_at(params.find("illuminance")->location,
                           "\"illuminance\" needs an equal-area (square) map");
        const double k_e = pbrt_map_illuminance(image);
        if (!(k_e > 0))
            throw error_at(params.find("illuminance")->location,
                           fmt::format("\"illuminance\": '{}' sends no light to the upper "
                                       "hemisphere",
                                       file));
        sc *= float(E / k_e);
    }
    scene_->add_light(std::make_shared<ImageEnvironment>(std::move(image), layout, state_.ctm, sc,
                                                         options_.environment_map.sampling));
}

} // namespace lumis::pbrt
