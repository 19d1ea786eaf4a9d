// Alpha cut-outs (pbrt-v4's "alpha" shape parameter): a hit where the alpha texture is 0 is
// skipped, one where it is 1 counts, and one in between counts with probability alpha, decided
// by a hash of the ray and the hit distance (pbrt-v4 hashes the ray's origin and direction, which
// it re-spawns at every skipped hit; hashing t as well plays that part here, where Embree goes on
// along the same ray). So the same ray always makes the same choice, shadow rays see the surface
// as camera rays do in expectation, and no sampler dimension is taken. The test runs inside
// Embree's traversal (geometry/embree_scene.h, HitFilter), for shadow rays too.
//
// An emitter's alpha also masks its light samples (EmitterAlphaMask; why only those:
// lights/diffuse_area_light.h): the alpha at the sampled point, found on the shape as a hit
// there would find it, decides as pbrt-v4's AlphaMasked does (masked where it is 0; where it is
// between 0 and 1, where a hash of the point exceeds it).
#pragma once

#include <memory>

#include "lumis/geometry/bilinear_patch.h"
#include "lumis/geometry/embree_scene.h"
#include "lumis/geometry/sphere.h"
#include "lumis/geometry/triangle_mesh.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/textures/texture.h"

namespace lumis {

// The uniform number in [0, 1) a ray's hit at distance t is tested against.
float alpha_test_sample(const Ray& ray, float t);

class AlphaTest final : public HitFilter {
  public:
    // One of mesh and sphere (in render space, as the scene holds them).
    AlphaTest(std::shared_ptr<const TriangleMesh> mesh, std::shared_ptr<const Sphere> sphere,
              std::shared_ptr<const FloatTexture> alpha)
        : mesh_(std::move(mesh)), sphere_(std::move(sphere)), alpha_(std::move(alpha)) {}
    // A bilinear patch mesh's (a hit's u, v are the patch's own).
    AlphaTest(std::shared_ptr<const BilinearPatchMesh> patches,
              std::shared_ptr<const FloatTexture> alpha)
        : patches_(std::move(patches)), alpha_(std::move(alpha)) {}
    bool accept(const Ray& ray, const GeometryHit& hit) const override;

  private:
    std::shared_ptr<const TriangleMesh> mesh_;
    std::shared_ptr<const Sphere> sphere_;
    std::shared_ptr<const BilinearPatchMesh> patches_;
    std::shared_ptr<const FloatTexture> alpha_;
};

class EmitterAlphaMask final : public EmissionMask {
  public:
    // Triangles first … first + count − 1 of a mesh (a triangle light: one; a rectangle light:
    // its two), a sphere, or patch `first` of a bilinear patch mesh (in render space).
    EmitterAlphaMask(std::shared_ptr<const TriangleMesh> mesh, uint32_t first, uint32_t count,
                     std::shared_ptr<const FloatTexture> alpha)
        : mesh_(std::move(mesh)), first_(first), count_(count), alpha_(std::move(alpha)) {}
    EmitterAlphaMask(std::shared_ptr<const Sphere> sphere,
                     std::shared_ptr<const FloatTexture> alpha)
        : sphere_(std::move(sphere)), alpha_(std::move(alpha)) {}
    EmitterAlphaMask(std::shared_ptr<const BilinearPatchMesh> patches, uint32_t patch,
                     std::shared_ptr<const FloatTexture> alpha)
        : patches_(std::move(patches)), first_(patch), alpha_(std::move(alpha)) {}
    bool masked(const ShapeSample& s) const override;

  private:
    // The shape's interaction at the sampled point, parametrised.
    SurfaceInteraction at(const ShapeSample& s) const;

    std::shared_ptr<const TriangleMesh> mesh_;
    std::shared_ptr<const Sphere> sphere_;
    std::shared_ptr<const BilinearPatchMesh> patches_;
    uint32_t first_ = 0, count_ = 1;
    std::shared_ptr<const FloatTexture> alpha_;
};

} // namespace lumis
