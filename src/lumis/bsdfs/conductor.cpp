#include "lumis/bsdfs/conductor.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/bsdfs/fresnel.h"
#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

namespace {

// The two-sided BSDF works on wo's side: mirror both directions into the upper hemisphere.
Vec3 upper(Vec3 w, float side) { return {w.x, w.y, w.z * side}; }

bool valid(Spectrum s, bool positive) {
    for (int c = 0; c < kSpectrumSamples; ++c)
        if (!std::isfinite(s[c]) || (positive ? !(s[c] > 0) : !(s[c] >= 0))) return false;
    return true;
}

} // namespace

ConductorBsdf::ConductorBsdf(const MicrofacetDistribution& distribution, Spectrum eta, Spectrum k)
    : distribution_(distribution), eta_(eta), k_(k) {
    if (!valid(eta, true) || !valid(k, false))
        throw Error(fmt::format("conductor needs finite η > 0 and k >= 0, got η = ({}, {}, {}), "
                                "k = ({}, {}, {})",
                                eta.r, eta.g, eta.b, k.r, k.g, k.b));
}

// pbrt-v4's ConductorMaterial: η = 1, k = 2√r/√(1 − r). At normal incidence
// F = k²/(4 + k²) = (4r/(1 − r)) / (4/(1 − r)) = r.
ConductorBsdf ConductorBsdf::from_reflectance(const MicrofacetDistribution& distribution,
                                              Spectrum reflectance) {
    const Spectrum k = map_lanes(reflectance, [](float r) {
        r = std::clamp(r, 0.0f, 0.9999f);
        return 2.0f * std::sqrt(r) / std::sqrt(1.0f - r);
    });
    ConductorBsdf c(distribution, Spectrum(1.0f), k);
    c.reflectance_ = reflectance;
    return c;
}

const Bsdf* ConductorBsdf::at_wavelengths(const SampledWavelengths& lambda,
                                          ScratchBuffer& scratch) const {
    if (reflectance_)
        return scratch.make<ConductorBsdf>(from_reflectance(
            distribution_, lift_rgb_lanes(*reflectance_, lambda, ColorRole::reflectance)));
    const auto at = [&](const std::optional<SceneSpectrum>* s, Spectrum rgb) {
        return s && *s ? (*s)->sample(lambda) : lift_rgb_lanes(rgb, lambda, ColorRole::unbounded);
    };
    // η must stay positive for the Fresnel term; a table reading 0 gets a tiny η.
    const Spectrum eta = map_lanes(at(spectra_ ? &spectra_->eta : nullptr, eta_),
                                   [](float x) { return std::max(x, 1e-4f); });
    return scratch.make<ConductorBsdf>(distribution_, eta,
                                       at(spectra_ ? &spectra_->k : nullptr, k_));
}

ConductorBsdf ConductorBsdf::with_spectra(std::optional<SceneSpectrum> eta,
                                          std::optional<SceneSpectrum> k) const {
    ConductorBsdf c = *this;
    c.spectra_ = std::make_shared<const Spectra>(Spectra{std::move(eta), std::move(k)});
    return c;
}

Spectrum ConductorBsdf::fresnel(float cos_i) const { return fresnel_conductor(cos_i, eta_, k_); }

uint8_t ConductorBsdf::flags() const {
    return kBsdfReflection | (distribution_.effectively_smooth() ? kBsdfSpecular : kBsdfGlossy);
}

BsdfEval ConductorBsdf::eval_pdf(Vec3 wo, Vec3 wi) const {
    if (distribution_.effectively_smooth() || !same_hemisphere(wo, wi)) return {};
    const float side = std::copysign(1.0f, wo.z);
    const Vec3 o = upper(wo, side), i = upper(wi, side);
    const Vec3 h = o + i;
    if (length_squared(h) == 0) return {};
    const Vec3 m = normalize(h);
    const float cos_om = dot(o, m);
    if (!(cos_om > 0)) return {};
    const MicrofacetDistribution& d = distribution_;
    const float f = d.d(m) * d.g_height_correlated(o, i) / (4.0f * o.z * i.z);
    return {fresnel(cos_om) * f, d.pdf_wm(o, m) / (4.0f * cos_om)};
}

Spectrum ConductorBsdf::eval(Vec3 wo, Vec3 wi) const { return eval_pdf(wo, wi).f; }
float ConductorBsdf::pdf(Vec3 wo, Vec3 wi) const { return eval_pdf(wo, wi).pdf; }

std::optional<BsdfSample> ConductorBsdf::sample(Vec3 wo, float, Vec2 u) const {
    if (wo.z == 0) return std::nullopt;
    if (distribution_.effectively_smooth()) {
        const Vec3 wi(-wo.x, -wo.y, wo.z);
        return BsdfSample{wi, fresnel(std::abs(wo.z)) / std::abs(wi.z), 1.0f,
                          kBsdfReflection | kBsdfSpecular, 1.0f};
    }
    const float side = std::copysign(1.0f, wo.z);
    const Vec3 o = upper(wo, side);
    const Vec3 m = distribution_.sample_wm(o, u);
    if (!(dot(o, m) > 0)) return std::nullopt; // `full` draws normals that face away from wo
    const Vec3 i = reflect(o, m);
    if (!(i.z > 0)) return std::nullopt; // reflected below the horizon: lost
    // f and pdf of the direction returned (m recomputed from it), so that they are exactly what
    // eval() and pdf() give there, as MIS needs.
    const Vec3 wi = upper(i, side);
    const BsdfEval e = eval_pdf(wo, wi);
    if (!(e.pdf > 0)) return std::nullopt;
    return BsdfSample{wi, e.f, e.pdf, kBsdfReflection | kBsdfGlossy, 1.0f};
}

std::string ConductorBsdf::describe() const {
    const MicrofacetDistribution& d = distribution_;
    return fmt::format("conductor({} αx {} αy {}, vndf {}, η {} {} {}, k {} {} {})",
                       microfacet_type_name(d.type()), d.alpha_x(), d.alpha_y(),
                       vndf_method_name(d.method()), eta_.r, eta_.g, eta_.b, k_.r, k_.g, k_.b);
}

} // namespace lumis
