#include "lumis/bsdfs/phong.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/warp.h"

namespace lumis {

Phong::Phong(Spectrum specular, float exponent) : specular_(specular), n_(exponent) {
    if (!(exponent >= 0) || !std::isfinite(exponent))
        throw Error(fmt::format("Phong exponent must be finite and >= 0, got {}", exponent));
}

float Phong::cos_alpha(Vec3 wo, Vec3 wi) const {
    const Vec3 mirror(-wo.x, -wo.y, wo.z); // reflection of wo about the normal +z
    return std::max(0.0f, dot(mirror, wi));
}

// f = ρs (n+2)/(2π) cosⁿα = ρs (n+2)/(n+1) · p(wi), with p the lobe's sampling density, so each
// of eval, sample and eval_pdf evaluates cosⁿα once.
Spectrum Phong::eval(Vec3 wo, Vec3 wi) const { return f_from_pdf(pdf(wo, wi)); }

BsdfEval Phong::eval_pdf(Vec3 wo, Vec3 wi) const {
    const float p = pdf(wo, wi);
    return {f_from_pdf(p), p};
}

std::optional<BsdfSample> Phong::sample(Vec3 wo, float, Vec2 u) const {
    if (cos_theta(wo) == 0) return std::nullopt;
    // Draw around +z with p ∝ cosⁿ, then rotate +z onto the mirror direction.
    const Frame lobe(Vec3(-wo.x, -wo.y, wo.z));
    const Vec3 wi = lobe.to_world(sample_power_cosine(u, n_));
    if (!same_hemisphere(wo, wi)) return std::nullopt; // the lobe reaches past the horizon: lost
    const float p = pdf(wo, wi);
    if (p <= 0) return std::nullopt;
    return BsdfSample{wi, f_from_pdf(p), p, kBsdfReflection | kBsdfGlossy, 1.0f};
}

float Phong::pdf(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi)) return 0;
    return power_cosine_pdf(cos_alpha(wo, wi), n_);
}

std::string Phong::describe() const {
    return fmt::format("phong(specular {} {} {}, exponent {})", specular_.r, specular_.g,
                       specular_.b, n_);
}

} // namespace lumis
