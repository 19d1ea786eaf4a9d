// A spherical area light of uniform radiance L, emitting outward from its surface.
//
// By area: a uniform point y on the sphere (pdf 1/A per area), converted to solid angle at the
// receiver x by the Jacobian  p_ω = p_A · |x − y|² / |cos θ_y|  (PBRT 4th ed., eq. 4.9). Points
// on the far side face away from x (cos θ_y ≤ 0) and give nothing: half the draws are wasted.
//
// By solid angle: a uniform direction in the cone the sphere subtends from x,
// sin θmax = r / |x − c|, pdf 1 / (2π(1 − cos θmax)) (Shirley et al. 1996, "Monte Carlo
// techniques for direct lighting calculations"). Every draw hits the visible cap. A receiver
// inside the sphere falls back to area sampling.
#pragma once

#include "lumis/geometry/sphere.h"
#include "lumis/lights/light.h"

namespace lumis {

class SphereLight final : public Light {
  public:
    SphereLight(Sphere sphere, Spectrum radiance, AreaSampling sampling);

    std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u) const override;
    float pdf_li(const Receiver& ref, Vec3 wi) const override;
    Spectrum le(Vec3 p, Vec3 n, Vec3 w) const override;
    float power() const override;
    std::string describe() const override;

    const Sphere& sphere() const { return sphere_; }
    Spectrum radiance() const { return radiance_; }
    AreaSampling sampling() const { return sampling_; }

  private:
    std::optional<LightSample> sample_by_area(const Receiver& ref, Vec2 u) const;
    // The cone the sphere subtends from p.
    struct Cone {
        Vec3 axis;               // unit direction to the centre
        float distance;          // distance to the centre
        float sin2_max;          // sin²θmax = r²/d² (≥ 1: p is inside the sphere)
        float one_minus_cos_max; // 1 − cos θmax, computed without cancellation
        // p is outside and the cone is wide enough for float; otherwise sample by area.
        bool usable() const { return sin2_max < 1 && one_minus_cos_max > 0; }
    };
    Cone cone(Vec3 p) const;
    LightSample sample_in_cone(const Cone& c, Vec2 u) const;

    Sphere sphere_;
    Spectrum radiance_;
    AreaSampling sampling_;
};

} // namespace lumis
