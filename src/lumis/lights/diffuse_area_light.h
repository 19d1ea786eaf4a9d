// A diffuse area light: any shape emitting a uniform radiance L·scale from its front side (the
// shape's normal), or from both sides when two-sided (pbrt-v4's "diffuse" AreaLightSource). A
// mesh emits through one such light per triangle.
//
// Sampling by area draws a uniform point of the shape (its density converted to solid angle at
// the receiver); by solid angle, the shape's own solid-angle sampler (a sphere's cone, a disk's
// spherical ellipse; shapes without one fall back to area sampling); projected, the shape's
// cosine-weighted sampler (triangles, rectangles), or its solid-angle one where it has none
// (spheres, disks), which the light says once (lights/sampling_fallback.h). All give the same
// expected value.
//
// Alpha (pbrt-v4's DiffuseAreaLight::AlphaMasked): an emitter with an alpha cut-out gets an
// EmissionMask, and a light sample at a masked point gives no light, as in pbrt-v4 (where alpha
// is 0 always, where it is between 0 and 1 with probability 1 − alpha, by a hash of the point).
// The density is that of the whole shape, so the estimate is of ∫ alpha L. A ray that hits the
// emitter has already passed the alpha test (scene/alpha_test.h) with probability alpha, so le()
// is not masked again: both techniques then see alpha · L. pbrt-v4 masks its L at hits as well,
// which gives alpha² · L to the rays that find the emitter where 0 < alpha < 1 (the same where
// alpha is 0 or 1, a cut-out's usual values).
#pragma once

#include <memory>
#include <optional>

#include "lumis/geometry/shape.h"
#include "lumis/lights/light.h"
#include "lumis/math/rgb.h"
#include "lumis/math/scene_spectrum.h"

namespace lumis {

// Whether an emitter's alpha masks its emission at a sampled point (scene/alpha_test.h).
class EmissionMask {
  public:
    virtual ~EmissionMask() = default;
    virtual bool masked(const ShapeSample& s) const = 0;
};

class DiffuseAreaLight final : public Light {
  public:
    // Throws lumis::Error for a null shape, a negative or non-finite radiance or scale.
    // `spectrum`: the emission as a spectrum (a blackbody, a named or inline table, normalised
    // as the scene file asks), which the spectral mode samples; `radiance` is its RGB.
    DiffuseAreaLight(std::shared_ptr<const Shape> shape, Rgb radiance, AreaSampling sampling,
                     bool two_sided = false, float scale = 1.0f,
                     std::optional<SceneSpectrum> spectrum = std::nullopt);

    std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u,
                                         const SampledWavelengths& lambda) const override;
    float pdf_li(const Receiver& ref, Vec3 wi) const override;
    Spectrum le(Vec3 p, Vec3 n, Vec2 uv, Vec3 w, const SampledWavelengths& lambda) const override;
    float power() const override;
    // The shape's box and normal cone, emitting over the hemisphere of each normal (θ_e = π/2),
    // φ = power(); nullopt for a shape that gives no bounds.
    std::optional<LightBounds> bounds() const override;
    std::string describe() const override;

    // Light samples at points the mask masks give no light (above); null: none.
    void set_emission_mask(std::shared_ptr<const EmissionMask> mask) { mask_ = std::move(mask); }

    const Shape& shape() const { return *shape_; }
    Rgb radiance() const { return radiance_ * scale_; }
    AreaSampling sampling() const { return sampling_; }
    bool two_sided() const { return two_sided_; }
    bool is_flat() const override { return flat_; }

  private:
    Spectrum spectral_le(const SampledWavelengths& lambda) const;

    std::shared_ptr<const Shape> shape_;
    std::shared_ptr<const EmissionMask> mask_;
    Rgb radiance_;
    std::optional<SceneSpectrum> spectrum_;
    AreaSampling sampling_;
    bool two_sided_;
    float scale_;
    bool flat_; // the shape's normals are one direction (its bounds' cone of normals is a ray)
};

} // namespace lumis
