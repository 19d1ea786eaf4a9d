#include "lumis/bsdfs/dielectric.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/bsdfs/fresnel.h"
#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/error.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

// Snell's law in vector form: the tangential part of wo shrinks by 1/η', the normal part is what
// keeps the result a unit vector (PBRT 4th ed., sec. 9.3.2).
std::optional<Vec3> refract(Vec3 wo, Vec3 n, float eta_rel) {
    const float cos_i = dot(wo, n);
    const float sin2_t = std::max(0.0f, 1.0f - cos_i * cos_i) / (eta_rel * eta_rel);
    if (sin2_t >= 1.0f) return std::nullopt; // total internal reflection
    const float cos_t = std::sqrt(1.0f - sin2_t);
    return -wo / eta_rel + (cos_i / eta_rel - cos_t) * n;
}

DielectricBsdf::DielectricBsdf(float eta, const MicrofacetDistribution& distribution)
    : eta_(eta), distribution_(distribution) {
    if (!std::isfinite(eta) || !(eta > 0) || eta == 1.0f)
        throw Error(fmt::format("dielectric needs a finite η > 0 other than 1, got {}", eta));
    if (distribution.method() == VndfMethod::bounded)
        throw Error("dielectric cannot use vndf `bounded`: it never draws the normals whose "
                    "reflection goes below the horizon, which refraction needs");
}

uint8_t DielectricBsdf::flags() const {
    return kBsdfReflection | kBsdfTransmission |
           (distribution_.effectively_smooth() ? kBsdfSpecular : kBsdfGlossy) |
           (dispersive_ ? kBsdfDispersive : 0);
}

DielectricBsdf DielectricBsdf::with_dispersion(SceneSpectrum eta) const {
    DielectricBsdf d = *this;
    d.eta_spectrum_ = std::make_shared<const SceneSpectrum>(std::move(eta));
    return d;
}

const DielectricBsdf* DielectricBsdf::at_wavelength_0(const SceneSpectrum& eta, float fallback,
                                                      const MicrofacetDistribution& distribution,
                                                      const SampledWavelengths& lambda,
                                                      ScratchBuffer& scratch) {
    float e = eta(lambda.lambda(0));
    if (e == 1 || !(e > 0)) e = fallback;
    auto* d = scratch.make<DielectricBsdf>(e, distribution);
    d->dispersive_ = true;
    return d;
}

const Bsdf* DielectricBsdf::at_wavelengths(const SampledWavelengths& lambda,
                                           ScratchBuffer& scratch) const {
    if (!eta_spectrum_) return this;
    return at_wavelength_0(*eta_spectrum_, eta_, distribution_, lambda, scratch);
}

BsdfEval DielectricBsdf::eval_pdf(Vec3 wo, Vec3 wi) const {
    if (distribution_.effectively_smooth()) return {};
    const float cos_o = wo.z, cos_i = wi.z;
    if (cos_o == 0 || cos_i == 0) return {};
    const bool reflection = cos_o * cos_i > 0;
    const float etap = reflection ? 1.0f : relative_eta(wo);
    // The (generalized) half vector, Walter 2007 eq. 13 and 16, in the upper hemisphere.
    const Vec3 h = wi * etap + wo;
    if (length_squared(h) == 0) return {};
    Vec3 m = normalize(h);
    if (m.z < 0) m = -m;
    const float om = dot(wo, m), im = dot(wi, m);
    // Each direction must see the front of its microfacet from its own side.
    if (!(om * cos_o > 0) || !(im * cos_i > 0)) return {};
    const MicrofacetDistribution& d = distribution_;
    const float fr = fresnel_dielectric(om, eta_);
    const float dg = d.d(m) * d.g_height_correlated(wo, wi);
    const float pdf_m = d.pdf_wm(wo * std::copysign(1.0f, cos_o), m);
    const float cos_oi = std::abs(cos_o * cos_i);
    if (reflection)
        return {Spectrum(dg * fr / (4.0f * cos_oi)), pdf_m * fr / (4.0f * std::abs(om))};
    const float denom = im + om / etap, denom2 = denom * denom;
    if (denom2 == 0) return {};
    const float t = 1.0f - fr;
    const float f = dg * t * std::abs(im * om) / (cos_oi * denom2 * etap * etap);
    return {Spectrum(f), pdf_m * t * std::abs(im) / denom2};
}

Spectrum DielectricBsdf::eval(Vec3 wo, Vec3 wi) const { return eval_pdf(wo, wi).f; }
float DielectricBsdf::pdf(Vec3 wo, Vec3 wi) const { return eval_pdf(wo, wi).pdf; }

std::optional<BsdfSample> DielectricBsdf::sample_smooth(Vec3 wo, float u_lobe) const {
    const float fr = fresnel_dielectric(wo.z, eta_);
    if (u_lobe < fr) {
        const Vec3 wi(-wo.x, -wo.y, wo.z);
        return BsdfSample{wi, Spectrum(fr / std::abs(wi.z)), fr, kBsdfReflection | kBsdfSpecular,
                          1.0f};
    }
    const float etap = relative_eta(wo);
    const auto wi = refract(wo, Vec3(0, 0, std::copysign(1.0f, wo.z)), etap);
    if (!wi) return std::nullopt; // F = 1 there, so only a u_lobe ≥ 1 gets here
    const float t = 1.0f - fr;
    return BsdfSample{*wi, Spectrum(t / (std::abs(wi->z) * etap * etap)), t,
                      kBsdfTransmission | kBsdfSpecular, etap};
}

std::optional<BsdfSample> DielectricBsdf::sample(Vec3 wo, float u_lobe, Vec2 u) const {
    if (wo.z == 0) return std::nullopt;
    if (distribution_.effectively_smooth()) return sample_smooth(wo, u_lobe);
    // From below the viewer sees the microfacets' undersides: the visible normals of −wo.
    const float side = std::copysign(1.0f, wo.z);
    const Vec3 m = distribution_.sample_wm(wo * side, u);
    if (!(dot(wo, m) * side > 0)) return std::nullopt; // `full` draws normals facing away
    const float fr = fresnel_dielectric(dot(wo, m), eta_);
    Vec3 wi;
    uint8_t flags;
    float eta = 1.0f;
    if (u_lobe < fr) {
        wi = reflect(wo, m);
        if (!(wi.z * wo.z > 0)) return std::nullopt; // reflected through the surface: lost
        flags = kBsdfReflection | kBsdfGlossy;
    } else {
        eta = relative_eta(wo);
        const auto t = refract(wo, m * side, eta);
        if (!t || !(t->z * wo.z < 0)) return std::nullopt; // refracted back out: lost
        wi = *t;
        flags = kBsdfTransmission | kBsdfGlossy;
    }
    // f and pdf at the returned direction (m recomputed from it), exactly eval()'s and pdf()'s.
    const BsdfEval e = eval_pdf(wo, wi);
    if (!(e.pdf > 0)) return std::nullopt;
    return BsdfSample{wi, e.f, e.pdf, flags, eta};
}

std::string DielectricBsdf::describe() const {
    const MicrofacetDistribution& d = distribution_;
    return fmt::format("dielectric(η {}, {} αx {} αy {}, vndf {})", eta_,
                       microfacet_type_name(d.type()), d.alpha_x(), d.alpha_y(),
                       vndf_method_name(d.method()));
}

} // namespace lumis
