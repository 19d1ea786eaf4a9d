// One triangle of a mesh as a Shape, so that it can emit (lights/diffuse_area_light.h): every
// triangle of an emitting mesh is a light of its own, found from a hit by (geometry id,
// primitive id). Three ways to sample it from a receiver:
//   area         a uniform point by the area-preserving warp, pdf 1/A, converted to solid angle;
//   solid angle  a uniform direction in its spherical triangle (Arvo 1995), pdf 1/Ω;
//   projected    directions ≈ ∝ |cos θ| at the receiver: the bilinear warp of the four corner
//                cosines composed with Arvo's map (Hart et al. 2020).
// Where the spherical triangle is too small or too large for Arvo's construction to be
// accurate (Ω outside [1e-4, 2π − 1e-4] sr: sampling/spherical_triangle.h says why), solid
// angle and projected fall back to area sampling — in sampling and in the pdf alike, so the pdf
// of a direction always matches the technique that drew it.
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
    std::optional<ShapeSample> sample_solid_angle(const Receiver& ref, Vec2 u) const override;
    float pdf_solid_angle(const Receiver& ref, Vec3 wi) const override;
    std::optional<ShapeSample> sample_projected(const Receiver& ref, Vec2 u) const override;
    float pdf_projected(const Receiver& ref, Vec3 wi) const override;
    std::string describe() const override;
    std::string_view kind() const override { return "triangle"; }
    bool samples_projected() const override { return true; }
    // Its three vertices' box; the cone is its geometric normal alone.
    std::optional<ShapeBounds> bounds() const override;
    uint32_t index() const { return index_; }

  private:
    struct Barycentrics {
        double t, b1, b2;
    };
    // Möller–Trumbore, in double.
    std::optional<Barycentrics> barycentrics(const Ray& ray) const;
    // The vertices relative to p, for the spherical warps.
    void relative_vertices(Vec3 p, Vec3& a, Vec3& b, Vec3& c) const;
    // Arvo's construction is accurate for this receiver (Ω in the accepted range).
    bool spherical_ok(Vec3 a, Vec3 b, Vec3 c) const;
    // The point where the ray from ref.p along w meets the triangle, as a sample of density pdf.
    std::optional<ShapeSample> point_along(const Receiver& ref, Vec3 w, float pdf) const;

    std::shared_ptr<const TriangleMesh> mesh_;
    uint32_t index_;
    float area_;
};

} // namespace lumis
