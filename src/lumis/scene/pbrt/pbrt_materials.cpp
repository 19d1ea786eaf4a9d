// pbrt-v4's materials and the spectrum- and float-valued parameters they take, as lumis
// materials. Constant parameters become one BSDF shared by every shading point
// (materials/bsdf_material.h); textured ones stand for their mean value until lumis evaluates
// textures per shading point, with a warning.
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
#include "lumis/materials/diffuse_material.h"
#include "lumis/materials/mix_material.h"
#include "lumis/math/blackbody.h"
#include "lumis/math/error.h"
#include "lumis/math/named_spectra.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/scene/pbrt/scene_builder.h"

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

} // namespace

std::optional<Rgb> SceneBuilder::spectrum_param(const ParamList& params, const std::string& name,
                                                bool unbounded, const FileLocation& loc) {
    const Param* p = params.find(name);
    if (!p) return std::nullopt;
    const auto reduce = [&](const PiecewiseLinearSpectrum& s) { return reflectance_to_rgb(s); };
    switch (p->type) {
    case ParamType::rgb: {
        const Rgb c(float(p->numbers[0]), float(p->numbers[1]), float(p->numbers[2]));
        if (!unbounded && (c.r < 0 || c.g < 0 || c.b < 0 || c.max_component() > 1))
            warnings_.warn(p->location, fmt::format("\"rgb {}\" is outside [0, 1]; clamped", name));
        return unbounded ? c
                         : Rgb(std::clamp(c.r, 0.f, 1.f), std::clamp(c.g, 0.f, 1.f),
                               std::clamp(c.b, 0.f, 1.f));
    }
    case ParamType::blackbody:
        // A blackbody as a reflectance: pbrt-v4's normalisation (peak 1).
        return reduce(blackbody_spectrum(p->numbers[0]));
    case ParamType::spectrum:
        if (!p->numbers.empty())
            return reduce(PiecewiseLinearSpectrum::from_pairs(p->numbers, p->location.str()));
        if (const PiecewiseLinearSpectrum* s = named_spectrum(p->strings[0])) return reduce(*s);
        {
            std::string file = p->strings[0];
            if (!file.empty() && file[0] != '/') file = directory_ + "/" + file;
            return reduce(read_spectrum_file(file, p->location));
        }
    case ParamType::texture: {
        const auto it = spectrum_textures_.find(p->strings[0]);
        if (it == spectrum_textures_.end())
            throw error_at(p->location, fmt::format("texture '{}' is not defined (as a spectrum "
                                                    "texture)",
                                                    p->strings[0]));
        if (!it->second.exact)
            warnings_.warn(p->location, "textures are not evaluated per shading point yet: the "
                                        "texture's mean colour is used");
        return it->second.value;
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
        const auto it = float_textures_.find(p->strings[0]);
        if (it == float_textures_.end())
            throw error_at(p->location, fmt::format("texture '{}' is not defined (as a float "
                                                    "texture)",
                                                    p->strings[0]));
        if (!it->second.exact)
            warnings_.warn(p->location, "textures are not evaluated per shading point yet: the "
                                        "texture's mean value is used");
        return it->second.value.r;
    }
    if (p->type == ParamType::spectrum || p->type == ParamType::rgb ||
        p->type == ParamType::blackbody) {
        // pbrt-v4 takes a spectrum for η (dispersion); an RGB renderer uses its mean.
        const Rgb c = *spectrum_param(params, name, true, p->location);
        warnings_.warn(p->location, fmt::format("\"{} {}\": lumis renders without dispersion; "
                                                "the spectrum's mean ({:.4g}) is used",
                                                param_type_name(p->type), name, luminance(c)));
        return luminance(c);
    }
    throw error_at(p->location, fmt::format("\"{} {}\": expected a float or a float texture",
                                            param_type_name(p->type), name));
}

// pbrt-v4's coated materials: a dielectric coat (η default 1.5) over a Lambertian or a conductor
// base, with the slab's thickness (0.01), albedo (0), g (0), maxdepth (10) and nsamples (1). The
// conductor's η and k are relative to the coat, so pbrt-v4 divides them by the coat's η; a
// conductor given by its reflectance r gets η = 1 and k = 2√r / √(1 − r) first (r clamped below
// 1), as pbrt-v4's CoatedConductorMaterial does.
std::shared_ptr<const Material> SceneBuilder::make_coated_material(const std::string& type,
                                                                   const ParamList& params,
                                                                   const FileLocation& loc) {
    const bool remap = params.get_bool("remaproughness", true);
    const auto roughness = [&](const std::string& prefix) {
        const float r = float_param(params, prefix + "roughness", loc).value_or(0);
        const float u = float_param(params, prefix + "uroughness", loc).value_or(r);
        const float v = float_param(params, prefix + "vroughness", loc).value_or(r);
        return distribution(u, v, remap, options_.vndf);
    };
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
        return std::make_shared<BsdfMaterial>(std::make_shared<CoatedDiffuseBsdf>(
            make_coated_diffuse(DielectricBsdf(eta, roughness("")),
                                to_spectrum(r, {}, ColorRole::reflectance), layer)));
    }
    float eta = float_param(params, "interface.eta", loc).value_or(1.5f);
    if (eta == 0) eta = 1;
    Rgb ce, ck;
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
    }
    const ConductorBsdf base(roughness("conductor."),
                             to_spectrum(ce / eta, {}, ColorRole::unbounded),
                             to_spectrum(ck / eta, {}, ColorRole::unbounded));
    return std::make_shared<BsdfMaterial>(std::make_shared<CoatedConductorBsdf>(
        make_coated_conductor(DielectricBsdf(eta, roughness("interface.")), base, layer)));
}

SceneBuilder::MaterialResult SceneBuilder::make_material(const std::string& type,
                                                         const ParamList& params,
                                                         const FileLocation& loc) {
    const std::string where = fmt::format("Material \"{}\"", type);
    for (const char* ignored : {"displacement", "normalmap"})
        if (const Param* p = params.find(ignored))
            warnings_.warn(p->location, fmt::format("\"{}\" is not supported yet; the surface "
                                                    "is shaded without it",
                                                    ignored));
    const bool remap = params.get_bool("remaproughness", true);
    const auto roughness = [&](const std::string& prefix) {
        const float r = float_param(params, prefix + "roughness", loc).value_or(0);
        const float u = float_param(params, prefix + "uroughness", loc).value_or(r);
        const float v = float_param(params, prefix + "vroughness", loc).value_or(r);
        return distribution(u, v, remap, options_.vndf);
    };
    MaterialResult result;
    try {
        if (type == "diffuse") {
            const Rgb r = spectrum_param(params, "reflectance", false, loc).value_or(Rgb(0.5f));
            result.material = std::make_shared<DiffuseMaterial>(r);
        } else if (type == "conductor") {
            const MicrofacetDistribution d = roughness("");
            std::shared_ptr<const Bsdf> bsdf;
            if (const auto r = spectrum_param(params, "reflectance", false, loc)) {
                bsdf = std::make_shared<ConductorBsdf>(ConductorBsdf::from_reflectance(
                    d, to_spectrum(*r, {}, ColorRole::reflectance)));
            } else {
                const Rgb eta = spectrum_param(params, "eta", true, loc)
                                    .value_or(reflectance_to_rgb(*named_spectrum("metal-Cu-eta")));
                const Rgb k = spectrum_param(params, "k", true, loc)
                                  .value_or(reflectance_to_rgb(*named_spectrum("metal-Cu-k")));
                bsdf =
                    std::make_shared<ConductorBsdf>(d, to_spectrum(eta, {}, ColorRole::unbounded),
                                                    to_spectrum(k, {}, ColorRole::unbounded));
            }
            result.material = std::make_shared<BsdfMaterial>(bsdf);
        } else if (type == "dielectric" || type == "thindielectric") {
            const float eta = float_param(params, "eta", loc).value_or(1.5f);
            if (eta == 1) {
                // An index-matched interface refracts nothing: it only bounds media.
                warnings_.warn(loc, "a dielectric of eta 1 is invisible; its shapes only bound "
                                    "media, which lumis does not render yet");
                result.interface = true;
            } else if (type == "thindielectric") {
                result.material =
                    std::make_shared<BsdfMaterial>(std::make_shared<ThinDielectricBsdf>(eta));
            } else {
                result.material = std::make_shared<BsdfMaterial>(
                    std::make_shared<DielectricBsdf>(eta, roughness("")));
            }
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
            const float amount = float_param(params, "amount", loc).value_or(0.5f);
            result.material = std::make_shared<MixMaterial>(m[0], m[1], amount);
        } else if (type == "interface" || type == "" || type == "none") {
            result.interface = true;
        } else {
            warnings_.warn(loc, fmt::format("Material \"{}\" is not supported yet; using grey "
                                            "diffuse (reflectance 0.5)",
                                            type));
            result.material = std::make_shared<DiffuseMaterial>(Rgb(0.5f));
            return result; // its parameters are not reported as unused
        }
    } catch (const Error& e) {
        const std::string what = e.what();
        if (what.rfind(loc.file, 0) == 0) throw;
        throw error_at(loc, fmt::format("{}: {}", where, what));
    }
    warnings_.report_unused(params, where);
    return result;
}

} // namespace lumis::pbrt
