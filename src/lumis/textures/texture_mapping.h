// 2D texture mappings: where a shading point falls in a texture's (s, t) plane, and how (s, t)
// change across a pixel (PBRT 4th ed., sec. 10.2; pbrt-v4's parameter names):
//   uv           s = su·u + du, t = sv·v + dv ("uscale", "vscale", "udelta", "vdelta")
//   spherical    around the texture space's origin: s = θ/π, t = φ/2π of the direction to p
//   cylindrical  around its z axis: s = (π + atan2(y, x))/2π, t = z
//   planar       s = ds + p·v1, t = dt + p·v2 ("v1", "v2", "udelta", "vdelta")
// p is taken to texture space by texture_from_render, the inverse of the transform in force
// where the Texture was declared (composed with the scene's render-from-world).
#pragma once

#include "lumis/math/transform.h"
#include "lumis/textures/texture.h"

namespace lumis {

struct TexCoord2D {
    Vec2 st;
    float dsdx = 0, dsdy = 0, dtdx = 0, dtdy = 0;
};

class TextureMapping2D {
  public:
    enum class Kind { uv, spherical, cylindrical, planar };

    TextureMapping2D() = default; // uv with unit scale
    static TextureMapping2D uv(float su, float sv, float du, float dv);
    static TextureMapping2D spherical(const Transform& texture_from_render);
    static TextureMapping2D cylindrical(const Transform& texture_from_render);
    static TextureMapping2D planar(const Transform& texture_from_render, Vec3 v1, Vec3 v2, float ds,
                                   float dt);

    TexCoord2D map(const TextureEvalContext& ctx) const;
    Kind kind() const { return kind_; }

  private:
    Kind kind_ = Kind::uv;
    float su_ = 1, sv_ = 1, du_ = 0, dv_ = 0; // uv; planar: du_, dv_ are ds, dt
    Transform texture_from_render_;
    Vec3 v1_{1, 0, 0}, v2_{0, 1, 0};
};

} // namespace lumis
