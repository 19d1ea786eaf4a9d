// One triangle of a mesh as a Shape, so that it can emit (lights/diffuse_area_light.h): every
// triangle of an emitting mesh is a light of its own, found from a hit by (geometry id,
// primitive id). Sampled by area: a uniform point by the area-preserving warp, pdf 1/A.
// Solid-angle sampling (Arvo's spherical triangle) comes with the light-sampling issue; until
// then `solid-angle` falls back to the area sampler's density converted to solid angle.
#pragma once

#include <memory>

#include "lumis/geometry/shape.h"
#include "lumis/geometry/triangle_mesh.h"

namespace lumis {

class Triangle final : public Shape {
  public:
    Triangle(std::shared_ptr<const TriangleMesh> mesh, uint32_t index);

    float area() const override { return area_; }
    ShapeSample sample_area(Vec2 u) const override;
    std::optional<ShapeHit> intersect(const Ray& ray) const override;
    std::string describe() const override;
    // Its three vertices' box; the cone is its geometric normal alone.
    std::optional<ShapeBounds> bounds() const override;
    uint32_t index() const { return index_; }

  private:
    std::shared_ptr<const TriangleMesh> mesh_;
    uint32_t index_;
    float area_;
};

} // namespace lumis
