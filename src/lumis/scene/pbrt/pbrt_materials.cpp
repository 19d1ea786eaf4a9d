// pbrt-v4's materials and the spectrum- and float-valued parameters they take, as lumis
// materials. Constant parameters become one BSDF shared by every shading point
// (materials/bsdf_material.h); a material with a parameter that varies over the surface (a
// texture, textures/) builds its BSDF at each shading point in the scratch buffer. "displacement"
// and "normalmap" bump-map any material (materials/bump_map.h).
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/coated_diffuse.h"
#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/dielectric.h"
#include "lumis/bsdfs/thin_dielectric.h"
#include "lumis/materials/bsdf_material.h"
#include "lumis/materials/bump_map.h"
#include "lumis/materials/coated_material.h"
#include "lumis/materials/conductor_material.h"
#include "lumis/materials/dielectric_material.h"
#include "lumis/materials/diffuse_material.h"
#include "lumis/materials/diffuse_transmission_material.h"
#include "lumis/materials/mix_material.h"
#include "lumis/math/blackbody.h"
#include "lumis/math/error.h"
#include "lumis/math/named_spectra.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/scene/pbrt/scene_builder.h"
#include "lumis/textures/scene_spectrum_texture.h"

namespace lumis::pbrt {

namespace {

Error error_at(const FileLocation& loc, const std::string& message) {
    return Error(loc.file, loc.line, loc.column, message);
}

float luminance(Rgb c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// A spectrum file as pbrt-v4 reads it: wavelength–value pairs separated by blanks or commas,
// `#` comments.
PiecewiseLinearSpectrum read_spectrum_file(const std::string& path, const FileLocation& loc) {
    std::ifstream in(path);
    if (!in)
        throw error_at(loc, fmt::format("cannot open spectrum file '{}' (not a named spectrum "
                                        "either: {})",
                                        path, named_spectrum_list()));
    std::vector<double> pairs;
    std::string line;
    while (std::getline(in, line)) {
        line = line.substr(0, line.find('#'));
        for (char& c : line)
            if (c == ',') c = ' ';
        std::istringstream words(line);
        std::string w;
        while (words >> w) {
            char* end = nullptr;
            const double v = std::strtod(w.c_str(), &end);
            if (end == w.c_str() || *end != 0)
                throw error_at(loc,
                               fmt::format("spectrum file '{}': '{}' is not a number", path, w));
            pairs.push_back(v);
        }
    }
    return PiecewiseLinearSpectrum::from_pairs(pairs, path);
}

// pbrt-v4's `remaproughness`: α = √roughness when true (its default).
MicrofacetDistribution distribution(float u_roughness, float v_roughness, bool remap,
                                    VndfMethod method) {
    const float ax = remap ? roughness_to_alpha(u_roughness) : u_roughness;
    const float ay = remap ? roughness_to_alpha(v_roughness) : v_roughness;
    return MicrofacetDistribution(MicrofacetType::ggx, ax, ay,
                                  method == VndfMethod::bounded ? VndfMethod::heitz : method);
}

// The value of the texture a parameter names where only a constant will do.
template <typename TexturePtr>
auto constant_value(const TexturePtr& texture, const Param& p, const std::string& name) {
    if (!texture->is_constant())
        throw error_at(p.location, fmt::format("\"{}\" takes a constant here, not the varying "
                                               "texture '{}'",
                                               name, p.strings[0]));
    return texture->evaluate({});
}

} // namespace

bool SceneBuilder::textured(const ParamList& params,
                            std::initializer_list<const char*> names) const {
    for (const char* name : names) {
        const Param* p = params.find(name);
        if (!p || p->type != ParamType::texture) continue;
        const auto f = float_textures_.find(p->strings[0]);
        if (f != float_textures_.end() && !f->second->is_constant()) return true;
        const auto s = spectrum_textures_.find(p->strings[0]);
        if (s != spectrum_textures_.end() && !s->second->is_constant()) return true;
    }
    return false;
}

bool SceneBuilder::holds_spectrum(const ParamList& params, std::initializer_list<const char*> names,
                                  bool values) const {
    for (const char* name : names) {
        const Param* p = params.find(name);
        if (!p) continue;
        if (values && (p->type == ParamType::spectrum || p->type == ParamType::blackbody))
            return true;
        if (p->type != ParamType::texture) continue;
        const auto s = spectrum_textures_.find(p->strings[0]);
        if (s != spectrum_textures_.end() && s->second->has_spectrum()) return true;
    }
    return false;
}

std::shared_ptr<const SpectrumTexture> SceneBuilder::copper_texture(const char* name) {
    const PiecewiseLinearSpectrum& table = *named_spectrum(name);
    return std::make_shared<SceneSpectrumTexture>(SceneSpectrum::named(table),
                                                  reflectance_to_rgb(table));
}

std::shared_ptr<const Material> SceneBuilder::bump_mapped(std::shared_ptr<const Material> material,
                                                          const ParamList& params,
                                                          const FileLocation& loc) {
    std::shared_ptr<const TextureFile> normal_map;
    if (const Param* p = params.find("normalmap")) {
        // pbrt-v4 reads normal maps as linear RGB (if PNG), bilinearly filtered and repeating.
        const std::string file = params.get_string("normalmap", "");
        TextureFileOptions options;
        options.encoding = image_encoding(file, "linear");
        normal_map = texture_file(file, options, p->location);
        if (normal_map->channels() < 3)
            throw error_at(p->location, fmt::format("normal map '{}' has {} channel(s); it needs "
                                                    "R, G and B",
                                                    normal_map->path(), normal_map->channels()));
    }
    std::shared_ptr<const FloatTexture> displacement =
        float_texture_param(params, "displacement", loc);
    // A constant displacement moves the surface without tilting it: nothing to shade.
    if (displacement && displacement->is_constant()) displacement = nullptr;
    if (!normal_map && !displacement) return material;
    return std::make_shared<BumpMappedMaterial>(std::move(material), std::move(displacement),
                                                std::move(normal_map));
}

std::optional<SceneSpectrum> SceneBuilder::spectrum_table(const Param& p) {
    const auto owned = [](PiecewiseLinearSpectrum s) {
        return SceneSpectrum(std::make_shared<const PiecewiseLinearSpectrum>(std::move(s)));
    };
    if (p.type == ParamType::blackbody) return owned(blackbody_spectrum(p.numbers[0]));
    if (p.type != ParamType::spectrum) return std::nullopt;
    if (!p.numbers.empty())
        return owned(PiecewiseLinearSpectrum::from_pairs(p.numbers, p.location.str()));
    if (const PiecewiseLinearSpectrum* s = named_spectrum(p.strings[0]))
        return SceneSpectrum::named(*s);
    std::string file = p.strings[0];
    if (!file.empty() && file[0] != '/') file = directory_ + "/" + file;
    return owned(read_spectrum_file(file, p.location));
}

std::optional<SceneSpectrum> SceneBuilder::spectrum_table(const ParamList& params,
                                                          const std::string& name) {
    const Param* p = params.find(name);
    return p ? spectrum_table(*p) : std::nullopt;
}

std::optional<SceneSpectrum> SceneBuilder::conductor_table(const ParamList& params,
                                                           const std::string& name,
                                                           const char* copper, float scale) {
    const Param* p = params.find(name);
    const auto t = p ? spectrum_table(*p) : SceneSpectrum::named(*named_spectrum(copper));
    return t ? std::optional(t->scaled(scale)) : std::nullopt;
}

std::optional<Rgb> SceneBuilder::spectrum_param(const ParamList& params, const std::string& name,
                                                bool unbounded, const FileLocation& loc) {
    const Param* p = params.find(name);
    if (!p) return std::nullopt;
    switch (p->type) {
    case ParamType::rgb: {
        const Rgb c(float(p->numbers[0]), float(p->numbers[1]), float(p->numbers[2]));
        if (!unbounded && (c.r < 0 || c.g < 0 || c.b < 0 || c.max_component() > 1))
            warnings_.warn(p->location, fmt::format("\"rgb {}\" is outside [0, 1]; clamped", name));
        return unbounded ? c
                         : Rgb(std::clamp(c.r, 0.f, 1.f), std::clamp(c.g, 0.f, 1.f),
                               std::clamp(c.b, 0.f, 1.f));
    }
    case ParamType::blackbody: // as a reflectance: pbrt-v4's normalisation (peak 1)
    case ParamType::spectrum:
        return reflectance_to_rgb(spectrum_table(*p)->table());
    case ParamType::texture: {
        return constant_value(named_spectrum_texture(*p), *p, name);
    }
    case ParamType::real:
        // A float where a spectrum is expected: pbrt-v4 takes it as a constant spectrum.
        return Rgb(float(p->numbers[0]));
    default:
        throw error_at(p->location, fmt::format("\"{} {}\": expected an rgb, spectrum, "
                                                "blackbody or texture value",
                                                param_type_name(p->type), name));
    }
    (void)loc;
}

std::optional<float> SceneBuilder::float_param(const ParamList& params, const std::string& name,
                                               const FileLocation&) {
    const Param* p = params.find(name);
    if (!p) return std::nullopt;
    if (p->type == ParamType::real) {
        if (p->numbers.size() != 1)
            throw error_at(p->location, fmt::format("\"float {}\" expects one value, got {}", name,
                                                    p->numbers.size()));
        return float(p->numbers[0]);
    }
    if (p->type == ParamType::texture) {
        return constant_value(named_float_texture(*p), *p, name);
    }
    if (p->type == ParamType::spectrum || p->type == ParamType::rgb ||
        p->type == ParamType::blackbody) {
        // pbrt-v4 takes a spectrum for η (dispersion); RGB mode uses its mean, and --spectral
        // the spectrum where the material keeps it (spectrum_table: smooth dielectrics).
        const Rgb c = *spectrum_param(params, name, true, p->location);
        warnings_.warn(p->location, fmt::format("\"{} {}\": RGB mode renders without "
                                                "dispersion; the spectrum's mean ({:.4g}) is used",
                                                param_type_name(p->type), name, luminance(c)));
        return luminance(c);
    }
    throw error_at(p->location, fmt::format("\"{} {}\": expected a float or a float texture",
                                            param_type_name(p->type), name));
}

MicrofacetDistribution SceneBuilder::constant_roughness(const ParamList& params,
                                                        const std::string& prefix,
                                                        const FileLocation& loc) {
    const bool remap = params.get_bool("remaproughness", true);
    const float r = float_param(params, prefix + "roughness", loc).value_or(0);
    const float u = float_param(params, prefix + "uroughness", loc).value_or(r);
    const float v = float_param(params, prefix + "vroughness", loc).value_or(r);
    return distribution(u, v, remap, options_.vndf);
}

// pbrt-v4's coated materials: a dielectric coat (η default 1.5) over a Lambertian or a conductor
// base, with the slab's thickness (0.01), albedo (0), g (0), maxdepth (10) and nsamples (1). The
// conductor's η and k are relative to the coat, so pbrt-v4 divides them by the coat's η; a
// conductor given by its reflectance r gets η = 1 and k = 2√r / √(1 − r) first (r clamped below
// 1), as pbrt-v4's CoatedConductorMaterial does.
std::shared_ptr<const Material> SceneBuilder::make_coated_material(const std::string& type,
                                                                   const ParamList& params,
                                                                   const FileLocation& loc) {
    if (textured(params, {"roughness", "uroughness", "vroughness", "thickness", "g", "albedo",
                          "reflectance", "interface.roughness", "interface.uroughness",
                          "interface.vroughness", "conductor.eta", "conductor.k",
                          "conductor.roughness", "conductor.uroughness", "conductor.vroughness"}) ||
        holds_spectrum(params, {"albedo", "reflectance"}) ||
        holds_spectrum(params, {"conductor.eta", "conductor.k"}, false))
        return make_textured_coated_material(type, params, loc);
    LayerParams layer;
    layer.thickness = float_param(params, "thickness", loc).value_or(0.01f);
    layer.g = float_param(params, "g", loc).value_or(0);
    layer.max_depth = params.get_int("maxdepth", 10);
    layer.n_samples = params.get_int("nsamples", 1);
    layer.exit_weight = options_.layered_exit;
    if (const auto a = spectrum_param(params, "albedo", false, loc))
        layer.albedo = to_spectrum(*a, {}, ColorRole::reflectance);
    if (type == "coateddiffuse") {
        float eta = float_param(params, "eta", loc).value_or(1.5f);
        if (eta == 0) eta = 1;
        const Rgb r = spectrum_param(params, "reflectance", false, loc).value_or(Rgb(0.5f));
        DielectricBsdf coat(eta, constant_roughness(params, "", loc));
        // η given as a spectrum: --spectral follows λ_0 through the coat, as pbrt-v4 does.
        if (const auto table = spectrum_table(params, "eta")) coat = coat.with_dispersion(*table);
        return std::make_shared<BsdfMaterial>(std::make_shared<CoatedDiffuseBsdf>(
            make_coated_diffuse(coat, to_spectrum(r, {}, ColorRole::reflectance), layer)));
    }
    float eta = float_param(params, "interface.eta", loc).value_or(1.5f);
    if (eta == 0) eta = 1;
    Rgb ce, ck;
    std::optional<SceneSpectrum> se, sk;
    if (const auto r = spectrum_param(params, "reflectance", false, loc)) {
        const auto k_of = [](float x) {
            x = std::min(x, 0.9999f);
            return 2 * std::sqrt(x) / std::sqrt(1 - x);
        };
        ce = Rgb(1.0f);
        ck = Rgb(k_of(r->r), k_of(r->g), k_of(r->b));
    } else {
        ce = spectrum_param(params, "conductor.eta", true, loc)
                 .value_or(reflectance_to_rgb(*named_spectrum("metal-Cu-eta")));
        ck = spectrum_param(params, "conductor.k", true, loc)
                 .value_or(reflectance_to_rgb(*named_spectrum("metal-Cu-k")));
        se = conductor_table(params, "conductor.eta", "metal-Cu-eta", 1 / eta);
        sk = conductor_table(params, "conductor.k", "metal-Cu-k", 1 / eta);
    }
    const ConductorBsdf base = ConductorBsdf(constant_roughness(params, "conductor.", loc),
                                             to_spectrum(ce / eta, {}, ColorRole::unbounded),
                                             to_spectrum(ck / eta, {}, ColorRole::unbounded))
                                   .with_spectra(se, sk);
    DielectricBsdf coat(eta, constant_roughness(params, "interface.", loc));
    if (const auto table = spectrum_table(params, "interface.eta"))
        coat = coat.with_dispersion(*table);
    return std::make_shared<BsdfMaterial>(
        std::make_shared<CoatedConductorBsdf>(make_coated_conductor(coat, base, layer)));
}

RoughnessTextures SceneBuilder::roughness_textures(const ParamList& params,
                                                   const std::string& prefix,
                                                   const FileLocation& loc) {
    RoughnessTextures r;
    const auto both = float_texture_param(params, prefix + "roughness", loc);
    r.u = float_texture_param(params, prefix + "uroughness", loc);
    r.v = float_texture_param(params, prefix + "vroughness", loc);
    if (!r.u) r.u = both ? both : constant_texture(0.0f);
    if (!r.v) r.v = both ? both : constant_texture(0.0f);
    r.remap = params.get_bool("remaproughness", true);
    r.method = options_.vndf;
    return r;
}

// The coated materials with a parameter that varies over the surface (materials/
// coated_material.h), with the defaults of make_coated_material.
std::shared_ptr<const Material>
SceneBuilder::make_textured_coated_material(const std::string& type, const ParamList& params,
                                            const FileLocation& loc) {
    const auto f = [&](const char* name, float fallback) {
        const auto t = float_texture_param(params, name, loc);
        return t ? t : constant_texture(fallback);
    };
    const auto rgb = [&](const char* name, bool unbounded, Rgb fallback) {
        const auto t = spectrum_texture_param(params, name, unbounded, loc);
        return t ? t : constant_texture(fallback);
    };
    CoatInputs coat;
    coat.thickness = f("thickness", 0.01f);
    coat.g = f("g", 0);
    coat.albedo = rgb("albedo", false, Rgb(0.0f));
    coat.max_depth = params.get_int("maxdepth", 10);
    coat.n_samples = params.get_int("nsamples", 1);
    coat.exit_weight = options_.layered_exit;
    if (type == "coateddiffuse") {
        coat.eta = float_param(params, "eta", loc).value_or(1.5f);
        if (coat.eta == 0) coat.eta = 1;
        coat.roughness = roughness_textures(params, "", loc);
        return std::make_shared<CoatedDiffuseMaterial>(coat, rgb("reflectance", false, Rgb(0.5f)));
    }
    coat.eta = float_param(params, "interface.eta", loc).value_or(1.5f);
    if (coat.eta == 0) coat.eta = 1;
    coat.roughness = roughness_textures(params, "interface.", loc);
    ConductorInputs base;
    base.roughness = roughness_textures(params, "conductor.", loc);
    base.reflectance = spectrum_texture_param(params, "reflectance", false, loc);
    if (!base.reflectance) {
        base.eta = spectrum_texture_param(params, "conductor.eta", true, loc);
        base.k = spectrum_texture_param(params, "conductor.k", true, loc);
        if (!base.eta) base.eta = copper_texture("metal-Cu-eta");
        if (!base.k) base.k = copper_texture("metal-Cu-k");
    }
    return std::make_shared<CoatedConductorMaterial>(coat, base);
}

SceneBuilder::MaterialResult SceneBuilder::make_material(const std::string& type,
                                                         const ParamList& params,
                                                         const FileLocation& loc) {
    const std::string where = fmt::format("Material \"{}\"", type);
    MaterialResult result;
    try {
        if (type == "diffuse" &&
            (textured(params, {"reflectance"}) || holds_spectrum(params, {"reflectance"}))) {
            result.material = std::make_shared<DiffuseMaterial>(
                spectrum_texture_param(params, "reflectance", false, loc));
        } else if (type == "diffuse") {
            const Rgb r = spectrum_param(params, "reflectance", false, loc).value_or(Rgb(0.5f));
            result.material = std::make_shared<DiffuseMaterial>(r);
        } else if (type == "conductor" && (textured(params, {"eta", "k", "reflectance", "roughness",
                                                             "uroughness", "vroughness"}) ||
                                           holds_spectrum(params, {"reflectance"}) ||
                                           holds_spectrum(params, {"eta", "k"}, false))) {
            ConductorInputs in;
            in.roughness = roughness_textures(params, "", loc);
            in.reflectance = spectrum_texture_param(params, "reflectance", false, loc);
            in.eta = spectrum_texture_param(params, "eta", true, loc);
            in.k = spectrum_texture_param(params, "k", true, loc);
            if (!in.eta) in.eta = copper_texture("metal-Cu-eta");
            if (!in.k) in.k = copper_texture("metal-Cu-k");
            result.material = std::make_shared<ConductorMaterial>(in);
        } else if (type == "conductor") {
            const MicrofacetDistribution d = constant_roughness(params, "", loc);
            std::shared_ptr<const Bsdf> bsdf;
            if (const auto r = spectrum_param(params, "reflectance", false, loc)) {
                bsdf = std::make_shared<ConductorBsdf>(ConductorBsdf::from_reflectance(
                    d, to_spectrum(*r, {}, ColorRole::reflectance)));
            } else {
                const Rgb eta = spectrum_param(params, "eta", true, loc)
                                    .value_or(reflectance_to_rgb(*named_spectrum("metal-Cu-eta")));
                const Rgb k = spectrum_param(params, "k", true, loc)
                                  .value_or(reflectance_to_rgb(*named_spectrum("metal-Cu-k")));
                bsdf = std::make_shared<ConductorBsdf>(
                    ConductorBsdf(d, to_spectrum(eta, {}, ColorRole::unbounded),
                                  to_spectrum(k, {}, ColorRole::unbounded))
                        .with_spectra(conductor_table(params, "eta", "metal-Cu-eta", 1),
                                      conductor_table(params, "k", "metal-Cu-k", 1)));
            }
            result.material = std::make_shared<BsdfMaterial>(bsdf);
        } else if (type == "dielectric" || type == "thindielectric") {
            const float eta = float_param(params, "eta", loc).value_or(1.5f);
            if (eta == 1) {
                // An index-matched interface refracts nothing: it only bounds media.
                warnings_.warn(loc, "a dielectric of eta 1 is invisible; its shapes only bound "
                                    "media, which lumis does not render yet");
                result.interface = true;
            } else if (type == "dielectric" &&
                       textured(params, {"roughness", "uroughness", "vroughness"})) {
                result.material = std::make_shared<DielectricMaterial>(
                    eta, roughness_textures(params, "", loc), spectrum_table(params, "eta"));
            } else if (type == "thindielectric") {
                ThinDielectricBsdf sheet(eta);
                // η given as a spectrum: --spectral follows λ_0 past the sheet, as pbrt-v4 does.
                if (const auto table = spectrum_table(params, "eta"))
                    sheet = sheet.with_dispersion(*table);
                result.material =
                    std::make_shared<BsdfMaterial>(std::make_shared<ThinDielectricBsdf>(sheet));
            } else {
                DielectricBsdf glass(eta, constant_roughness(params, "", loc));
                // η given as a spectrum (glass-BK7, …): --spectral renders the dispersion.
                if (const auto table = spectrum_table(params, "eta"))
                    glass = glass.with_dispersion(*table);
                result.material =
                    std::make_shared<BsdfMaterial>(std::make_shared<DielectricBsdf>(glass));
            }
        } else if (type == "diffusetransmission") {
            // pbrt-v4's defaults: reflectance and transmittance 0.25, scale 1.
            const auto rgb = [&](const char* name) {
                const auto t = spectrum_texture_param(params, name, false, loc);
                return t ? t : constant_texture(Rgb(0.25f));
            };
            result.material = std::make_shared<DiffuseTransmissionMaterial>(
                rgb("reflectance"), rgb("transmittance"), float(params.get_float("scale", 1)));
        } else if (type == "coateddiffuse" || type == "coatedconductor") {
            result.material = make_coated_material(type, params, loc);
        } else if (type == "mix") {
            const std::vector<std::string> names = params.get_strings("materials");
            if (names.size() != 2)
                throw error_at(loc, "mix expects \"string materials\" with two material names");
            std::shared_ptr<const Material> m[2];
            for (int i = 0; i < 2; ++i) {
                const auto it = named_materials_.find(names[size_t(i)]);
                if (it == named_materials_.end())
                    throw error_at(
                        params.find("materials")->location,
                        fmt::format("mix: material '{}' is not defined", names[size_t(i)]));
                m[i] = it->second;
            }
            if (textured(params, {"amount"})) {
                result.material = std::make_shared<MixMaterial>(
                    m[0], m[1], float_texture_param(params, "amount", loc));
            } else {
                const float amount = float_param(params, "amount", loc).value_or(0.5f);
                result.material = std::make_shared<MixMaterial>(m[0], m[1], amount);
            }
        } else if (type == "interface" || type == "" || type == "none") {
            result.interface = true;
        } else {
            warnings_.warn(loc, fmt::format("Material \"{}\" is not supported yet; using grey "
                                            "diffuse (reflectance 0.5)",
                                            type));
            result.material = std::make_shared<DiffuseMaterial>(Rgb(0.5f));
            return result; // its parameters are not reported as unused
        }
        if (result.material) result.material = bump_mapped(result.material, params, loc);
    } catch (const Error& e) {
        const std::string what = e.what();
        if (what.rfind(loc.file, 0) == 0) throw;
        throw error_at(loc, fmt::format("{}: {}", where, what));
    }
    warnings_.report_unused(params, where);
    return result;
}

} // namespace lumis::pbrt
