#include "lumis/bsdfs/thin_dielectric.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/bsdfs/fresnel.h"
#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/error.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

ThinDielectricBsdf::ThinDielectricBsdf(float eta) : eta_(eta) {
    if (!std::isfinite(eta) || !(eta > 0))
        throw Error(fmt::format("thin dielectric needs a finite η > 0, got {}", eta));
}

ThinDielectricBsdf ThinDielectricBsdf::with_dispersion(SceneSpectrum eta) const {
    ThinDielectricBsdf d = *this;
    d.eta_spectrum_ = std::make_shared<const SceneSpectrum>(std::move(eta));
    return d;
}

const Bsdf* ThinDielectricBsdf::at_wavelengths(const SampledWavelengths& lambda,
                                               ScratchBuffer& scratch) const {
    if (!eta_spectrum_) return this;
    float eta = (*eta_spectrum_)(lambda.lambda(0));
    // Where the table reads nothing (0) pbrt-v4 takes η = 1, an invisible sheet; lumis keeps
    // RGB mode's η there, as the dielectric does.
    if (!(eta > 0)) eta = eta_;
    auto* d = scratch.make<ThinDielectricBsdf>(eta);
    d->dispersive_ = true;
    return d;
}

float ThinDielectricBsdf::reflectance(float cos_theta) const {
    const float r = fresnel_dielectric(std::abs(cos_theta), eta_);
    if (r >= 1) return 1; // (only for η < 1: the sheet is optically thinner than around it)
    const float t = 1 - r;
    return r + t * t * r / (1 - r * r);
}

std::optional<BsdfSample> ThinDielectricBsdf::sample(Vec3 wo, float u_lobe, Vec2) const {
    if (wo.z == 0) return std::nullopt;
    const float r = reflectance(wo.z);
    if (u_lobe < r)
        return BsdfSample{Vec3(-wo.x, -wo.y, wo.z), Spectrum(r / std::abs(wo.z)), r,
                          kBsdfReflection | kBsdfSpecular, 1.0f};
    const float t = 1 - r;
    return BsdfSample{-wo, Spectrum(t / std::abs(wo.z)), t, kBsdfTransmission | kBsdfSpecular,
                      1.0f};
}

std::string ThinDielectricBsdf::describe() const {
    return fmt::format("thin dielectric(η {})", eta_);
}

} // namespace lumis
