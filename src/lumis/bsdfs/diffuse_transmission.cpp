#include "lumis/bsdfs/diffuse_transmission.h"

#include <fmt/format.h>

#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/frame.h"
#include "lumis/math/wavelengths.h"
#include "lumis/sampling/warp.h"

namespace lumis {

float DiffuseTransmissionBsdf::p_reflect() const {
    const float pr = r_.max_component(), pt = t_.max_component();
    return pr + pt > 0 ? pr / (pr + pt) : 0;
}

uint8_t DiffuseTransmissionBsdf::flags() const {
    uint8_t f = 0;
    if (!r_.is_black()) f |= kBsdfReflection | kBsdfDiffuse;
    if (!t_.is_black()) f |= kBsdfTransmission | kBsdfDiffuse;
    return f;
}

Spectrum DiffuseTransmissionBsdf::eval(Vec3 wo, Vec3 wi) const {
    return (same_hemisphere(wo, wi) ? r_ : t_) * kInvPi;
}

std::optional<BsdfSample> DiffuseTransmissionBsdf::sample(Vec3 wo, float u_lobe, Vec2 u) const {
    if (cos_theta(wo) == 0 || (r_.is_black() && t_.is_black())) return std::nullopt;
    const float pr = p_reflect();
    const bool reflect = u_lobe < pr;
    Vec3 wi = sample_cosine_hemisphere(u);
    // Reflection stays on wo's side, transmission goes to the other.
    if ((cos_theta(wo) < 0) == reflect) wi.z = -wi.z;
    const float p = cosine_hemisphere_pdf(abs_cos_theta(wi)) * (reflect ? pr : 1 - pr);
    if (!(p > 0)) return std::nullopt;
    return BsdfSample{wi, (reflect ? r_ : t_) * kInvPi, p,
                      uint8_t((reflect ? kBsdfReflection : kBsdfTransmission) | kBsdfDiffuse),
                      1.0f};
}

float DiffuseTransmissionBsdf::pdf(Vec3 wo, Vec3 wi) const {
    const float pr = p_reflect();
    return cosine_hemisphere_pdf(abs_cos_theta(wi)) * (same_hemisphere(wo, wi) ? pr : 1 - pr);
}

std::string DiffuseTransmissionBsdf::describe() const {
    return fmt::format("diffuse transmission (R {} {} {}, T {} {} {})", r_.r, r_.g, r_.b, t_.r,
                       t_.g, t_.b);
}

const Bsdf* DiffuseTransmissionBsdf::at_wavelengths(const SampledWavelengths& lambda,
                                                    ScratchBuffer& scratch) const {
    return scratch.make<DiffuseTransmissionBsdf>(
        lift_rgb_lanes(r_, lambda, ColorRole::reflectance),
        lift_rgb_lanes(t_, lambda, ColorRole::reflectance));
}

} // namespace lumis
