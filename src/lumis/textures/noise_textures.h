// pbrt-v4's float textures made of noise (PBRT 3rd ed., secs. 10.6.4–10.6.5; pbrt-v4's
// textures.h), each reading the shading point through its 3D mapping (texture space):
//   fbm       fbm(p), "octaves" (default 8) and "roughness" ω (default ½);
//   wrinkled  turbulence(p), the same parameters;
//   windy     |fbm(p/10, ω ½, 3 octaves)| · fbm(p, ω ½, 6 octaves): a slowly varying wind
//             strength times the height of small waves, for water seen from afar.
// All are antialiased by the footprint (noise.h).
#pragma once

#include <cmath>

#include "lumis/textures/noise.h"
#include "lumis/textures/texture_mapping_3d.h"

namespace lumis {

class FBmTexture final : public FloatTexture {
  public:
    FBmTexture(const TextureMapping3D& mapping, int octaves, float omega)
        : mapping_(mapping), octaves_(octaves), omega_(omega) {}
    float evaluate(const TextureEvalContext& ctx) const override {
        const TexCoord3D c = mapping_.map(ctx);
        return fbm(c.p, c.dpdx, c.dpdy, omega_, octaves_);
    }

  private:
    TextureMapping3D mapping_;
    int octaves_;
    float omega_;
};

class WrinkledTexture final : public FloatTexture {
  public:
    WrinkledTexture(const TextureMapping3D& mapping, int octaves, float omega)
        : mapping_(mapping), octaves_(octaves), omega_(omega) {}
    float evaluate(const TextureEvalContext& ctx) const override {
        const TexCoord3D c = mapping_.map(ctx);
        return turbulence(c.p, c.dpdx, c.dpdy, omega_, octaves_);
    }

  private:
    TextureMapping3D mapping_;
    int octaves_;
    float omega_;
};

class WindyTexture final : public FloatTexture {
  public:
    explicit WindyTexture(const TextureMapping3D& mapping) : mapping_(mapping) {}
    float evaluate(const TextureEvalContext& ctx) const override {
        const TexCoord3D c = mapping_.map(ctx);
        const float wind_strength = fbm(0.1f * c.p, 0.1f * c.dpdx, 0.1f * c.dpdy, 0.5f, 3);
        const float wave_height = fbm(c.p, c.dpdx, c.dpdy, 0.5f, 6);
        return std::abs(wind_strength) * wave_height;
    }

  private:
    TextureMapping3D mapping_;
};

} // namespace lumis
