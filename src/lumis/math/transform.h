// Rigid and projective transforms as 4x4 row-major matrices, with the inverse kept alongside so
// normals transform by the inverse transpose without inverting at use. Matrices and the products
// that apply them are in double: a scene 10⁵ units from the origin is composed with the
// render-from-world translation (scene.h) before anything is rounded to float, so it keeps the
// precision of one near the origin.
#pragma once

#include <array>

#include "lumis/math/vec.h"

namespace lumis {

struct Mat4 {
    std::array<std::array<double, 4>, 4> m{};
    static Mat4 identity();
    Mat4 operator*(const Mat4& b) const;
    Mat4 transposed() const;
    Mat4 inverse() const; // throws lumis::Error when singular
};

class Transform {
  public:
    Transform() : m_(Mat4::identity()), inv_(Mat4::identity()) {}
    explicit Transform(const Mat4& m);
    Transform(const Mat4& m, const Mat4& inv) : m_(m), inv_(inv) {}

    static Transform translate(Vec3 d);
    static Transform scale(Vec3 s);
    // Rotation by `angle_degrees` about `axis` (need not be unit), counter-clockwise looking down
    // the axis toward the origin (right-handed), as pbrt's Rotate. Throws for a zero axis.
    static Transform rotate(double angle_degrees, Vec3 axis);
    // Camera-to-world transform of a camera at `eye` looking at `target`; camera space looks
    // down +z with +y up (pbrt's convention).
    static Transform look_at(Vec3 eye, Vec3 target, Vec3 up);

    Vec3 point(Vec3 p) const;
    Vec3 vector(Vec3 v) const;
    Vec3 normal(Vec3 n) const; // by the inverse transpose, not normalized
    Transform inverse() const { return {inv_, m_}; }
    Transform operator*(const Transform& b) const { return {m_ * b.m_, b.inv_ * inv_}; }
    const Mat4& matrix() const { return m_; }
    // Whether the linear part's determinant is negative: the transform turns a right-handed
    // frame left-handed, so it flips the orientation of the surfaces it moves.
    bool mirrors() const;

  private:
    Mat4 m_, inv_;
};

} // namespace lumis
