// An environment map: radiance arriving from infinitely far away, read from an image
// (pbrt-v4's "infinite" light with a filename; Debevec 1998 for the idea).
//
// Layouts (the direction d is in the light's own frame, +z up; light_to_world turns it):
//   latlong     u = φ / 2π, v = θ / π with θ = acos d.z, φ = atan2(d.y, d.x) ∈ [0, 2π): the
//               top row looks up (+z); pbrt-v3's InfiniteAreaLight convention. A texel of row v
//               spans the solid angle Δφ (cos θ₀ − cos θ₁), so p(ω) = p(u, v) / (2π² sin θ).
//   equal-area  pbrt-v4's square octahedral map (sampling/equal_area.h): p(ω) = p(u, v) / (4π).
// The radiance of a direction is the texel it falls in (nearest lookup, as pbrt-v4's
// ImageInfiniteLight does), times `scale`.
//
// Sampling (--env-sampling; environment_sampling.h), every one unbiased; they differ in variance:
//   uniform, cosine  as environment_sampling.h says;
//   image        a texel with probability ∝ its radiance (channel average) × its solid angle,
//                by a piecewise-constant 2D distribution (PBRT 4th ed., sec. 12.5.2), then a
//                uniform point in it: O(log n) per sample;
//   compensated  the same over max(0, L − mean L): MIS compensation (Karlík, Šik, Vévoda,
//                Skřivan & Křivánek 2019), meant for MIS with BSDF sampling, which covers the
//                smooth part of the map well; a map with nothing above its mean uses `image`.
#pragma once

#include <string_view>

#include "lumis/image/image.h"
#include "lumis/lights/environment_sampling.h"
#include "lumis/lights/light.h"
#include "lumis/math/frame.h"
#include "lumis/math/transform.h"
#include "lumis/sampling/distribution.h"

namespace lumis {

enum class EnvLayout { latlong, equal_area };

// Names as on the command line: latlong, equal-area.
EnvLayout env_layout_from_name(std::string_view name);

class ImageEnvironment final : public Light {
  public:
    // Throws lumis::Error for an empty image, negative or non-finite texels or scale, an
    // equal-area map that is not square, or a light_to_world that is not a rotation.
    ImageEnvironment(Image image, EnvLayout layout, const Transform& light_to_world, float scale,
                     EnvSampling sampling);

    std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u,
                                         const SampledWavelengths& lambda) const override;
    float pdf_li(const Receiver& ref, Vec3 wi) const override;
    Spectrum le_escaped(Vec3 d, const SampledWavelengths& lambda) const override;
    float power() const override;
    void preprocess(const Bounds3& scene_bounds) override;
    bool is_infinite() const override { return true; }
    std::string describe() const override;

    // The radiance arriving along −d (d a unit world direction), scale included.
    Rgb radiance(Vec3 d) const;
    // ∫ L dω over the sphere, per channel: what a constant environment of the same power has,
    // times 4π.
    Rgb integral() const { return integral_; }
    EnvSampling sampling() const { return sampling_; }

  private:
    bool by_image() const {
        return sampling_ == EnvSampling::image || sampling_ == EnvSampling::compensated;
    }
    // Where a world direction falls on the map, and the solid angle per unit area of (u, v)
    // there: 2π² sin θ (latlong) or 4π (equal-area).
    struct Lookup {
        Vec2 uv;
        float jacobian;
    };
    Lookup lookup(Vec3 d_world) const;
    Vec3 direction_of(Vec2 uv) const;
    const Rgb& texel(Vec2 uv) const;
    // The density, per unit solid angle, with which the image distribution draws a direction.
    float image_pdf(const Lookup& l) const;

    Image image_;
    EnvLayout layout_;
    Frame frame_; // the map's x, y, z axes in the world
    float scale_;
    EnvSampling sampling_;
    PiecewiseConstant2D distribution_;
    Rgb integral_;
    float scene_radius_ = 0;
};

} // namespace lumis
