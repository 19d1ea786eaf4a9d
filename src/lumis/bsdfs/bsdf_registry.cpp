#include "lumis/bsdfs/bsdf_registry.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <functional>
#include <map>

#include "lumis/bsdfs/blinn_phong.h"
#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/coated_diffuse.h"
#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/dielectric.h"
#include "lumis/bsdfs/diffuse_transmission.h"
#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/mixture.h"
#include "lumis/bsdfs/phong.h"
#include "lumis/bsdfs/scaled_bsdf.h"
#include "lumis/bsdfs/thin_dielectric.h"
#include "lumis/math/error.h"
#include "lumis/math/named_spectra.h"
#include "lumis/math/names.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

namespace {

// The parameters given to one model, read by key with a default. Every read names what it
// expected in its error.
class Params {
  public:
    Params(std::string model, const std::vector<BsdfParameter>& given) : model_(std::move(model)) {
        for (const BsdfParameter& p : given)
            if (!values_.emplace(p.key, p.value).second)
                throw Error(fmt::format("{}: parameter '{}' given twice", model_, p.key));
    }

    bool has(const std::string& key) const { return values_.count(key) > 0; }

    float number(const std::string& key, float fallback) const {
        const auto it = values_.find(key);
        return it == values_.end() ? fallback : parse_number(key, it->second);
    }

    bool boolean(const std::string& key, bool fallback) const {
        const auto it = values_.find(key);
        if (it == values_.end()) return fallback;
        if (it->second == "true") return true;
        if (it->second == "false") return false;
        throw bad(key, it->second, "true or false");
    }

    std::string text(const std::string& key, const std::string& fallback) const {
        const auto it = values_.find(key);
        return it == values_.end() ? fallback : it->second;
    }

    // One number for all channels, or r,g,b; with `named`, also a named spectrum (metal-Cu-eta).
    Spectrum spectrum(const std::string& key, Spectrum fallback, bool named = false) const {
        const auto it = values_.find(key);
        if (it == values_.end()) return fallback;
        const std::string& v = it->second;
        if (named && !v.empty() && !std::isdigit(static_cast<unsigned char>(v[0])) && v[0] != '.')
            return named_spectrum_value(key, v);
        std::vector<float> c;
        size_t start = 0;
        for (;;) {
            const size_t comma = v.find(',', start);
            c.push_back(
                parse_number(key, v.substr(start, comma - start), v,
                             named ? "a number, r,g,b or a spectrum name" : "a number or r,g,b"));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
        if (c.size() == 1) return Spectrum(c[0]);
        if (c.size() == 3) return Spectrum(c[0], c[1], c[2]);
        throw bad(key, v, "one number or three, r,g,b");
    }

    const std::string& model() const { return model_; }
    const std::map<std::string, std::string>& values() const { return values_; }

    Error bad(const std::string& key, const std::string& value, const std::string& expected) const {
        return Error(fmt::format("{}: {}={}: expected {}", model_, key, value, expected));
    }

  private:
    float parse_number(const std::string& key, const std::string& text,
                       const std::string& whole = "",
                       const std::string& expected = "a number") const {
        float v = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
            throw bad(key, whole.empty() ? text : whole, expected);
        return v;
    }

    Spectrum named_spectrum_value(const std::string& key, const std::string& name) const {
        const PiecewiseLinearSpectrum* s = named_spectrum(name);
        if (!s)
            throw bad(key, name,
                      "a number, r,g,b or a named spectrum (" + named_spectrum_list() + ")");
        return to_spectrum(reflectance_to_rgb(*s), {}, ColorRole::unbounded);
    }

    std::string model_;
    std::map<std::string, std::string> values_;
};

const NameTable<MicrofacetType> kDistributions("distribution",
                                               {{"ggx", MicrofacetType::ggx},
                                                {"trowbridgereitz", MicrofacetType::ggx},
                                                {"beckmann", MicrofacetType::beckmann}});

std::vector<std::string> roughness_keys(const std::string& prefix) {
    std::vector<std::string> keys;
    for (const char* k : {"roughness", "uroughness", "vroughness", "alpha", "alpha_x", "alpha_y"})
        keys.push_back(prefix + k);
    return keys;
}

// The microfacet distribution of `prefix`: α given directly (alpha, alpha_x, alpha_y), or
// pbrt-v4's roughness (roughness, uroughness, vroughness, all default 0) through its
// remaproughness mapping (microfacet.h's roughness_to_alpha).
MicrofacetDistribution distribution(const Params& p, const std::string& prefix) {
    MicrofacetType type = MicrofacetType::ggx;
    VndfMethod method = VndfMethod::heitz;
    try {
        type = kDistributions.parse(p.text("distribution", "ggx"));
        method = vndf_method_from_name(p.text("vndf", "heitz"));
    } catch (const Error& e) {
        throw Error(p.model() + ": " + e.what());
    }
    const bool has_alpha =
        p.has(prefix + "alpha") || p.has(prefix + "alpha_x") || p.has(prefix + "alpha_y");
    const bool has_roughness =
        p.has(prefix + "roughness") || p.has(prefix + "uroughness") || p.has(prefix + "vroughness");
    if (has_alpha && has_roughness)
        throw Error(
            fmt::format("{}: give {}alpha or {}roughness, not both", p.model(), prefix, prefix));
    float ax, ay;
    if (has_alpha) {
        const float a = p.number(prefix + "alpha", 0);
        ax = p.number(prefix + "alpha_x", a);
        ay = p.number(prefix + "alpha_y", a);
    } else {
        const float r = p.number(prefix + "roughness", 0);
        ax = p.number(prefix + "uroughness", r);
        ay = p.number(prefix + "vroughness", r);
        if (p.boolean("remaproughness", true)) {
            if (ax < 0 || ay < 0)
                throw Error(fmt::format("{}: {}roughness must be ≥ 0", p.model(), prefix));
            ax = roughness_to_alpha(ax);
            ay = roughness_to_alpha(ay);
        }
    }
    try {
        return MicrofacetDistribution(type, ax, ay, method);
    } catch (const Error& e) {
        throw Error(p.model() + ": " + e.what());
    }
}

Spectrum copper(const char* which) {
    const PiecewiseLinearSpectrum* s = named_spectrum(which);
    if (!s)
        throw Error(fmt::format("the named spectrum {} is missing (spectra directory {})", which,
                                spectra_dir()));
    return to_spectrum(reflectance_to_rgb(*s), {}, ColorRole::unbounded);
}

// A conductor from eta/k (default copper) or reflectance, the keys prefixed by `prefix`; η and k
// divided by `outside_eta` (the coat's, pbrt-v4's coatedconductor).
ConductorBsdf conductor(const Params& p, const std::string& prefix,
                        const std::string& roughness_prefix, float outside_eta = 1) {
    const MicrofacetDistribution d = distribution(p, roughness_prefix);
    if (p.has("reflectance")) {
        if (p.has(prefix + "eta") || p.has(prefix + "k"))
            throw Error(fmt::format("{}: give reflectance or {}eta and {}k, not both", p.model(),
                                    prefix, prefix));
        return ConductorBsdf::from_reflectance(d, p.spectrum("reflectance", Spectrum(0)));
    }
    const Spectrum eta = p.spectrum(prefix + "eta", copper("metal-Cu-eta"), true);
    const Spectrum k = p.spectrum(prefix + "k", copper("metal-Cu-k"), true);
    return ConductorBsdf(d, eta * (1 / outside_eta), k * (1 / outside_eta));
}

LayerParams layer(const Params& p) {
    LayerParams l;
    l.thickness = p.number("thickness", l.thickness);
    l.albedo = p.spectrum("albedo", l.albedo);
    l.g = p.number("g", l.g);
    const float depth = p.number("maxdepth", float(l.max_depth));
    const float samples = p.number("nsamples", float(l.n_samples));
    if (depth != std::floor(depth)) throw p.bad("maxdepth", p.text("maxdepth", ""), "an integer");
    if (samples != std::floor(samples))
        throw p.bad("nsamples", p.text("nsamples", ""), "an integer");
    l.max_depth = int(depth);
    l.n_samples = int(samples);
    return l;
}

float coat_eta(const Params& p, const std::string& key) {
    const float eta = p.number(key, 1.5f);
    return eta == 0 ? 1.0f : eta; // pbrt-v4 reads η = 0 as 1
}

using Factory = std::function<std::shared_ptr<const Bsdf>(const Params&)>;

struct Model {
    std::string name;
    std::vector<std::string> keys;
    Factory make;
};

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const std::vector<std::string> kMicrofacetKeys = {"distribution", "vndf", "remaproughness"};
const std::vector<std::string> kLayerKeys = {"thickness", "albedo", "g", "maxdepth", "nsamples"};

std::shared_ptr<const Bsdf> make_mix(const Params& p) {
    const std::string names = p.text("materials", "diffuse,conductor");
    const size_t comma = names.find(',');
    if (comma == std::string::npos || names.find(',', comma + 1) != std::string::npos)
        throw p.bad("materials", names, "two model names, NAME1,NAME2");
    const float amount = p.number("amount", 0.5f);
    if (!(amount >= 0 && amount <= 1)) throw p.bad("amount", p.text("amount", ""), "[0, 1]");
    const std::string first = names.substr(0, comma), second = names.substr(comma + 1);
    if (first == "mix" || second == "mix") throw p.bad("materials", names, "two models but mix");
    return std::make_shared<MixtureBsdf>(
        std::make_shared<ScaledBsdf>(make_bsdf(first, {}), 1 - amount),
        std::make_shared<ScaledBsdf>(make_bsdf(second, {}), amount));
}

const std::vector<Model>& models() {
    static const std::vector<Model> table = {
        {"diffuse",
         {"reflectance"},
         [](const Params& p) {
             return std::make_shared<Lambert>(p.spectrum("reflectance", Spectrum(0.5f)));
         }},
        {"phong",
         {"reflectance", "exponent"},
         [](const Params& p) {
             return std::make_shared<Phong>(p.spectrum("reflectance", Spectrum(0.8f)),
                                            p.number("exponent", 20));
         }},
        {"blinn-phong",
         {"reflectance", "exponent"},
         [](const Params& p) {
             return std::make_shared<BlinnPhong>(p.spectrum("reflectance", Spectrum(0.8f)),
                                                 p.number("exponent", 20));
         }},
        {"conductor", join(join({"eta", "k", "reflectance"}, roughness_keys("")), kMicrofacetKeys),
         [](const Params& p) { return std::make_shared<ConductorBsdf>(conductor(p, "", "")); }},
        {"dielectric", join(join({"eta"}, roughness_keys("")), kMicrofacetKeys),
         [](const Params& p) {
             return std::make_shared<DielectricBsdf>(p.number("eta", 1.5f), distribution(p, ""));
         }},
        {"thindielectric",
         {"eta"},
         [](const Params& p) {
             return std::make_shared<ThinDielectricBsdf>(p.number("eta", 1.5f));
         }},
        {"diffusetransmission",
         {"reflectance", "transmittance", "scale"},
         [](const Params& p) {
             const float s = p.number("scale", 1);
             return std::make_shared<DiffuseTransmissionBsdf>(
                 p.spectrum("reflectance", Spectrum(0.25f)) * s,
                 p.spectrum("transmittance", Spectrum(0.25f)) * s);
         }},
        {"coateddiffuse",
         join(join(join({"reflectance", "eta"}, roughness_keys("")), kMicrofacetKeys), kLayerKeys),
         [](const Params& p) {
             const DielectricBsdf coat(coat_eta(p, "eta"), distribution(p, ""));
             return std::make_shared<CoatedDiffuseBsdf>(
                 make_coated_diffuse(coat, p.spectrum("reflectance", Spectrum(0.5f)), layer(p)));
         }},
        {"coatedconductor",
         join(join(join(join({"interface.eta", "conductor.eta", "conductor.k", "reflectance"},
                             roughness_keys("interface.")),
                        roughness_keys("conductor.")),
                   kMicrofacetKeys),
              kLayerKeys),
         [](const Params& p) {
             const float eta = coat_eta(p, "interface.eta");
             const DielectricBsdf coat(eta, distribution(p, "interface."));
             return std::make_shared<CoatedConductorBsdf>(make_coated_conductor(
                 coat, conductor(p, "conductor.", "conductor.", eta), layer(p)));
         }},
        {"mix", {"materials", "amount"}, make_mix},
    };
    return table;
}

std::string list(const std::vector<std::string>& items) {
    std::string s;
    for (size_t i = 0; i < items.size(); ++i)
        s += (i == 0 ? "" : i + 1 == items.size() ? " or " : ", ") + items[i];
    return s;
}

} // namespace

std::vector<BsdfParameter> parse_bsdf_parameters(const std::vector<std::string>& words) {
    std::vector<BsdfParameter> out;
    for (const std::string& w : words) {
        const size_t eq = w.find('=');
        if (eq == std::string::npos || eq == 0)
            throw Error(fmt::format("'{}' is not a parameter (expected key=value)", w));
        out.push_back({w.substr(0, eq), w.substr(eq + 1)});
    }
    return out;
}

std::shared_ptr<const Bsdf> make_bsdf(const std::string& name,
                                      const std::vector<BsdfParameter>& parameters) {
    const std::string own = name == "lambert" ? "diffuse" : name;
    const auto& table = models();
    const auto model =
        std::find_if(table.begin(), table.end(), [&](const Model& m) { return m.name == own; });
    if (model == table.end())
        throw Error(fmt::format("unknown BSDF '{}' (expected {})", name, list(bsdf_names())));
    const Params p(name, parameters);
    for (const auto& [key, value] : p.values())
        if (std::find(model->keys.begin(), model->keys.end(), key) == model->keys.end())
            throw Error(fmt::format("{}: unknown parameter '{}' (expected {})", name, key,
                                    list(model->keys)));
    try {
        return model->make(p);
    } catch (const Error& e) {
        const std::string what = e.what();
        if (what.rfind(name + ":", 0) == 0) throw;
        throw Error(name + ": " + what);
    }
}

std::vector<std::string> bsdf_names() {
    std::vector<std::string> names;
    for (const Model& m : models()) {
        names.push_back(m.name);
        if (m.name == "diffuse") names.push_back("lambert");
    }
    return names;
}

std::string bsdf_registry_help() {
    constexpr size_t kKeysColumn = 23, kWidth = 100;
    std::string s;
    for (const Model& m : models()) {
        std::string line =
            fmt::format("  {:<20}", m.name == "diffuse" ? "diffuse, lambert" : m.name);
        for (const std::string& key : m.keys) {
            if (line.size() + key.size() + 1 > kWidth) {
                s += line + "\n";
                line = std::string(kKeysColumn - 1, ' ');
            }
            line += " " + key;
        }
        s += line + "\n";
    }
    return s;
}

} // namespace lumis
