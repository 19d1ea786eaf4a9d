// BSDF interface. Everything is in the local shading frame (math/frame.h): the normal is +z,
// `wo` points toward the viewer and `wi` toward the light, both away from the surface and
// normalized. Surfaces are two-sided: the integrator turns the frame so that wo.z > 0.
//
//   eval(wo, wi)               f_r(wo, wi), WITHOUT the cosine: the estimator multiplies by
//                              |cos θi|, as the rendering equation is written in the lecture.
//   sample(wo, u_lobe, u)      draws wi with density pdf(wo, wi) per unit solid angle and returns
//                              {wi, f = eval(wo, wi), pdf = pdf(wo, wi), delta}; std::nullopt
//                              when the draw falls where the BSDF is zero (e.g. below the horizon).
//                              u_lobe picks a lobe in multi-lobe BSDFs; u warps within the lobe.
//   pdf(wo, wi)                the density sample() draws with, per unit solid angle. For a delta
//                              lobe it is a discrete probability and eval is zero.
//   eval_pdf(wo, wi)           {eval, pdf} together, for MIS, which needs both at a light sample;
//                              a lobe whose two share their costly part (Phong's cosⁿα)
//                              computes it once (Mitsuba 3's BSDF::eval_pdf).
//
// sample() returns the full f and the full pdf (of all lobes together), never a single lobe's,
// so f·|cos|/pdf is the right weight and MIS can use the same pdf that pdf() returns.
#pragma once

#include <optional>
#include <string>

#include "lumis/math/spectrum.h"
#include "lumis/math/vec.h"

namespace lumis {

struct BsdfEval {
    Spectrum f;
    float pdf = 0;
};

struct BsdfSample {
    Vec3 wi;
    Spectrum f;
    float pdf = 0;
    bool delta = false;
};

class Bsdf {
  public:
    virtual ~Bsdf() = default;
    virtual Spectrum eval(Vec3 wo, Vec3 wi) const = 0;
    virtual std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const = 0;
    virtual float pdf(Vec3 wo, Vec3 wi) const = 0;
    virtual BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const { return {eval(wo, wi), pdf(wo, wi)}; }
    // An upper bound of the directional albedo, for choosing among lobes.
    virtual float albedo_estimate() const = 0;
    virtual std::string describe() const = 0;
};

} // namespace lumis
