#include "lumis/bsdfs/lambert.h"

#include <fmt/format.h>

#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/frame.h"
#include "lumis/math/wavelengths.h"
#include "lumis/sampling/warp.h"

namespace lumis {

Spectrum Lambert::eval(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi)) return {};
    return albedo_ * kInvPi;
}

std::optional<BsdfSample> Lambert::sample(Vec3 wo, float, Vec2 u) const {
    if (cos_theta(wo) == 0) return std::nullopt;
    Vec3 wi = sample_cosine_hemisphere(u);
    if (cos_theta(wo) < 0) wi.z = -wi.z; // two-sided: reflect on the viewer's side
    const float p = cosine_hemisphere_pdf(abs_cos_theta(wi));
    if (p <= 0) return std::nullopt;
    return BsdfSample{wi, albedo_ * kInvPi, p, kBsdfReflection | kBsdfDiffuse, 1.0f};
}

float Lambert::pdf(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi)) return 0;
    return cosine_hemisphere_pdf(abs_cos_theta(wi));
}

// One side test for both, instead of eval's and pdf's own (MIS asks for both at every light
// sample).
BsdfEval Lambert::eval_pdf(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi)) return {};
    return {albedo_ * kInvPi, cosine_hemisphere_pdf(abs_cos_theta(wi))};
}

std::string Lambert::describe() const {
    return fmt::format("lambert(albedo {} {} {})", albedo_.r, albedo_.g, albedo_.b);
}

const Bsdf* Lambert::at_wavelengths(const SampledWavelengths& lambda,
                                    ScratchBuffer& scratch) const {
    return scratch.make<Lambert>(lift_rgb_lanes(albedo_, lambda, ColorRole::reflectance));
}

} // namespace lumis
