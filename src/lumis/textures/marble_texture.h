// pbrt-v4's "marble" spectrum texture (PBRT 3rd ed., sec. 10.6.6): layers along y in texture
// space, perturbed by FBm. At p' = scale · p (3D mapping),
//   m = p'.y + variation · fbm(p', scale · ∂p/∂x, scale · ∂p/∂y, ω, octaves),
//   t = ½ + ½ sin m,
// and the colour is 1.5 times a cubic Bézier spline through pbrt-v4's nine grey-blue control
// colours at t (six segments, each a cubic on four consecutive colours). Defaults: "octaves" 8,
// "roughness" ω ½, "scale" 1, "variation" 0.2. The colour is an albedo in [0, 0.9].
#pragma once

#include "lumis/textures/texture_mapping_3d.h"

namespace lumis {

// The spline's colour at t ∈ [0, 1], times 1.5.
Rgb marble_colour(float t);

class MarbleTexture final : public SpectrumTexture {
  public:
    MarbleTexture(const TextureMapping3D& mapping, int octaves, float omega, float scale,
                  float variation)
        : mapping_(mapping), octaves_(octaves), omega_(omega), scale_(scale),
          variation_(variation) {}
    Rgb evaluate(const TextureEvalContext& ctx) const override;

  private:
    TextureMapping3D mapping_;
    int octaves_;
    float omega_, scale_, variation_;
};

} // namespace lumis
