// pbrt-v4's 3D texture mapping (PointTransformMapping, PBRT 4th ed., sec. 10.2.6): a solid
// texture reads the shading point, and its footprint, in texture space, which is the space in
// force where the Texture was declared: texture_from_render is the inverse of that transform
// composed with the scene's render-from-world.
#pragma once

#include "lumis/math/transform.h"
#include "lumis/textures/texture.h"

namespace lumis {

struct TexCoord3D {
    Vec3 p, dpdx, dpdy;
};

class TextureMapping3D {
  public:
    TextureMapping3D() = default; // texture space is render space
    explicit TextureMapping3D(const Transform& texture_from_render)
        : texture_from_render_(texture_from_render) {}
    TexCoord3D map(const TextureEvalContext& ctx) const {
        return {texture_from_render_.point(ctx.p), texture_from_render_.vector(ctx.dpdx),
                texture_from_render_.vector(ctx.dpdy)};
    }

  private:
    Transform texture_from_render_;
};

} // namespace lumis
