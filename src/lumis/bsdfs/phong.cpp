#include "lumis/bsdfs/phong.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/math/wavelengths.h"
#include "lumis/sampling/warp.h"

namespace lumis {

Phong::Phong(Spectrum specular, float exponent) : specular_(specular), n_(exponent) {
    if (!(exponent >= 0) || !std::isfinite(exponent))
        throw Error(fmt::format("Phong exponent must be finite and >= 0, got {}", exponent));
}

double Phong::one_minus_cos_alpha(Vec3 wo, Vec3 wi) {
    const Vec3 mirror(-wo.x, -wo.y, wo.z); // reflection of wo about the normal +z (exact)
    return one_minus_cos_angle(mirror, wi);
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
    // Draw around +z with p ∝ cosⁿ, then rotate +z onto the mirror direction. The float
    // rotation moves wi by ~1e-7 rad, which changes the density by up to ~1e-4 at n = 1e5 (4e-6
    // on average), so the pdf returned is pdf() of the rounded wi, not the warp's density of
    // the unrounded draw: MIS recomputes pdf(wo, wi) and must see the same number.
    const Frame lobe(Vec3(-wo.x, -wo.y, wo.z));
    const Vec3 wi = lobe.to_world(sample_power_cosine(u, n_));
    if (!same_hemisphere(wo, wi)) return std::nullopt; // the lobe reaches past the horizon: lost
    const float p = pdf(wo, wi);
    if (p <= 0) return std::nullopt;
    return BsdfSample{wi, f_from_pdf(p), p, kBsdfReflection | kBsdfGlossy, 1.0f};
}

float Phong::pdf(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi)) return 0;
    return power_cosine_pdf_one_minus_cos(one_minus_cos_alpha(wo, wi), n_);
}

std::string Phong::describe() const {
    return fmt::format("phong(specular {} {} {}, exponent {})", specular_.r, specular_.g,
                       specular_.b, n_);
}

const Bsdf* Phong::at_wavelengths(const SampledWavelengths& lambda, ScratchBuffer& scratch) const {
    return scratch.make<Phong>(lift_rgb_lanes(specular_, lambda, ColorRole::reflectance), n_);
}

} // namespace lumis
