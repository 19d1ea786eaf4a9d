// A rectangle (planar, right-angled quad) as a Shape: a corner and two orthogonal edges, so that
// an emitting rectangle is ONE light sampled as a whole, not two triangles. Three ways to sample
// it from a receiver:
//   area         a uniform point c + u.x ex + u.y ey, pdf 1/A, converted to solid angle;
//   solid angle  a uniform direction in its spherical rectangle (Ureña, Fajardo & King 2013,
//                "An Area-Preserving Parametrization for Spherical Rectangles"), pdf 1/Ω;
//   projected    directions ≈ ∝ |cos θ| at the receiver: the bilinear warp of the four corner
//                cosines composed with that map (Hart et al. 2020, "Practical Product Sampling
//                by Fitting and Composing Warps").
// As for the triangle (triangle.h), where the spherical rectangle is too small or too large for
// the warp to be accurate (Ω outside [1e-4, 2π − 1e-4] sr: sampling/spherical_rectangle.h),
// solid angle and projected fall back to area sampling, in the sample and the pdf alike.
//
// Intersection: a rectangle comes as a mesh of two triangles, which Embree intersects; an
// emitting mesh that is a rectangle (as_rectangle) emits through ONE rectangle light that both
// triangles' hits find (scene.h). The shape's own intersect() (for pdf_by_area) is a ray–plane
// test in double.
#pragma once

#include "lumis/geometry/shape.h"
#include "lumis/geometry/triangle_mesh.h"

namespace lumis {

class Rectangle final : public Shape {
  public:
    // The front side is that of ex × ey (or the other, reversed). Throws lumis::Error unless
    // both edges have a finite, non-zero length and are orthogonal (|cos| ≤ 1e-4).
    Rectangle(Vec3 corner, Vec3 ex, Vec3 ey, bool reverse_orientation = false);

    Vec3 corner() const { return corner_; }
    Vec3 ex() const { return ex_; }
    Vec3 ey() const { return ey_; }
    Vec3 normal() const { return n_; }
    bool reverse_orientation() const { return reverse_; }
    float area() const override { return area_; }
    ShapeSample sample_area(Vec2 u) const override;
    std::optional<ShapeHit> intersect(const Ray& ray) const override;
    std::optional<ShapeSample> sample_solid_angle(const Receiver& ref, Vec2 u) const override;
    float pdf_solid_angle(const Receiver& ref, Vec3 wi) const override;
    std::optional<ShapeSample> sample_projected(const Receiver& ref, Vec2 u) const override;
    float pdf_projected(const Receiver& ref, Vec3 wi) const override;
    std::string describe() const override;
    std::string_view kind() const override { return "rectangle"; }
    bool samples_projected() const override { return true; }
    // Its four corners' box; the cone is its normal alone.
    std::optional<ShapeBounds> bounds() const override;

  private:
    // The point at (a, b) ∈ [0, 1]² (c + a ex + b ey), with its error bound.
    ShapeSample point(double a, double b) const;
    // Where the ray meets the plane, as (t, a, b) in double; nullopt if parallel or behind.
    struct PlaneHit {
        double t, a, b;
    };
    std::optional<PlaneHit> hit_plane(const Ray& ray) const;
    // The spherical-rectangle warp is accurate for this receiver (Ω in its accepted range).
    bool spherical_ok(Vec3 p) const;
    // The point the warp's direction w reaches from ref.p, as a sample of density pdf.
    std::optional<ShapeSample> point_along(const Receiver& ref, Vec3 w, float pdf) const;

    Vec3 corner_, ex_, ey_, n_;
    bool reverse_;
    float area_;
};

// The rectangle a mesh of two triangles forms, if it forms one: four points, two triangles that
// share a diagonal and face the same way, a right angle at the corners (|cos| ≤ 1e-4), the far
// corner where the other three put it (within 1e-5 of the edges' length). Its front is the
// mesh's (vertex normals, winding, reverse_orientation: triangle_mesh.h).
std::optional<Rectangle> as_rectangle(const TriangleMesh& mesh);

} // namespace lumis
