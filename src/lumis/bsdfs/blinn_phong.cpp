#include "lumis/bsdfs/blinn_phong.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/math/wavelengths.h"
#include "lumis/sampling/warp.h"

namespace lumis {

BlinnPhong::BlinnPhong(Spectrum specular, float exponent) : specular_(specular), n_(exponent) {
    if (!(exponent >= 0) || !std::isfinite(exponent))
        throw Error(fmt::format("Blinn-Phong exponent must be finite and >= 0, got {}", exponent));
}

BsdfEval BlinnPhong::eval_pdf(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi) || cos_theta(wo) == 0) return {};
    // Mirror the configuration above the surface (two-sided); then h is in the upper hemisphere.
    const float side = std::copysign(1.0f, wo.z);
    const Vec3 o = wo * side, i = wi * side;
    const Vec3 h = normalize(o + i);
    const float oh = dot(o, h);
    if (!(oh > 0) || !(h.z > 0)) return {};
    // cosⁿθh in double: float pow underflows early for large n and small cos.
    const double d = (n_ + 1.0) / (2 * 3.14159265358979323846) * std::pow(double(h.z), double(n_));
    const double pdf = d / (4.0 * oh);
    // wi·h = wo·h in exact arithmetic; their mean keeps f symmetric in float too (reciprocity).
    const double h_dot = 0.5 * (double(oh) + double(dot(i, h)));
    const double f = d / (4.0 * h_dot * std::max(o.z, i.z));
    return {specular_ * float(f), float(pdf)};
}

std::optional<BsdfSample> BlinnPhong::sample(Vec3 wo, float, Vec2 u) const {
    if (cos_theta(wo) == 0) return std::nullopt;
    const float side = std::copysign(1.0f, wo.z);
    const Vec3 o = wo * side;
    const Vec3 h = sample_power_cosine(u, n_); // about +z, pdf (n+1)/(2π) cosⁿθh
    const float oh = dot(o, h);
    if (!(oh > 0)) return std::nullopt;
    const Vec3 i = h * (2 * oh) - o;
    if (!(i.z > 0)) return std::nullopt; // reflected below the horizon: lost
    const Vec3 wi = i * side;
    // f and pdf of the returned (rounded) direction, exactly eval_pdf's, as MIS will ask.
    const BsdfEval e = eval_pdf(wo, wi);
    if (!(e.pdf > 0)) return std::nullopt;
    return BsdfSample{wi, e.f, e.pdf, kBsdfReflection | kBsdfGlossy, 1.0f};
}

std::string BlinnPhong::describe() const {
    return fmt::format("blinn-phong(specular {} {} {}, exponent {})", specular_.r, specular_.g,
                       specular_.b, n_);
}

const Bsdf* BlinnPhong::at_wavelengths(const SampledWavelengths& lambda,
                                       ScratchBuffer& scratch) const {
    return scratch.make<BlinnPhong>(lift_rgb_lanes(specular_, lambda, ColorRole::reflectance), n_);
}

} // namespace lumis
