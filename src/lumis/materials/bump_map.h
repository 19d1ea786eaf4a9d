// Bump and normal mapping on any material (pbrt-v4's "displacement" and "normalmap" parameters;
// PBRT 4th ed., sec. 10.5.3 and 10.5.4). Both tilt the shading normal and hand the material
// underneath an interaction with the new normal and tangents; its BSDF is then evaluated in the
// frame of that normal.
//   bump:   the surface displaced along its shading normal n by d(u, v): with forward
//           differences of d over Δu, Δv (half the footprint's u, v extent; 0.0005 without one),
//           ∂p'/∂u = ∂p/∂u + (d(u + Δu) − d(u))/Δu · n + d · ∂n/∂u (likewise in v), and
//           n' = normalize(∂p'/∂u × ∂p'/∂v) (eq. 10.12, the last term of eq. 10.11 dropped).
//   normal: a tangent-space normal read from an RGB image (linear, bilinear, repeating, at
//           (u, 1 − v) in pbrt-v4's image convention) as 2·rgb − 1, in the frame x = ∂p/∂u,
//           z = n; the tangents are then made perpendicular to it, keeping their lengths.
// Either way n' is turned into the geometric normal's hemisphere, as pbrt-v4's
// SetShadingGeometry does for a bumped normal. The shading tangents are ∂p/∂u, ∂p/∂v where the
// shading normal is the geometric one, and otherwise pbrt-v4's triangle shading tangents: ∂p/∂u
// projected onto the shading plane, and n × ∂p/∂u.
#pragma once

#include <memory>

#include "lumis/image/texture_file.h"
#include "lumis/materials/material.h"
#include "lumis/textures/texture.h"

namespace lumis {

// The interaction with its shading normal and tangents bumped by `displacement`.
SurfaceInteraction bump_mapped(const SurfaceInteraction& si, const FloatTexture& displacement);
// The same by a normal map.
SurfaceInteraction normal_mapped(const SurfaceInteraction& si, const TextureFile& normal_map);

class BumpMappedMaterial final : public Material {
  public:
    // One of displacement and normal_map (pbrt-v4 takes the normal map when both are given).
    BumpMappedMaterial(std::shared_ptr<const Material> material,
                       std::shared_ptr<const FloatTexture> displacement,
                       std::shared_ptr<const TextureFile> normal_map);
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override {
        return shade(si, lambda, scratch).bsdf;
    }
    ShadingPoint shade(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                       ScratchBuffer& scratch) const override;
    bool needs_parametrisation() const override { return true; }
    std::string describe() const override;

  private:
    std::shared_ptr<const Material> material_;
    std::shared_ptr<const FloatTexture> displacement_;
    std::shared_ptr<const TextureFile> normal_map_;
};

} // namespace lumis
