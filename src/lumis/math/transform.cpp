#include "lumis/math/transform.h"

#include <cmath>

#include "lumis/math/error.h"

namespace lumis {

Mat4 Mat4::identity() {
    Mat4 r;
    for (int i = 0; i < 4; ++i) r.m[i][i] = 1.0f;
    return r;
}

Mat4 Mat4::operator*(const Mat4& b) const {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) r.m[i][j] += m[i][k] * b.m[k][j];
    return r;
}

Mat4 Mat4::transposed() const {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
    return r;
}

// Gauss-Jordan elimination with partial pivoting, in double for accuracy.
Mat4 Mat4::inverse() const {
    double a[4][8];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            a[i][j] = m[i][j];
            a[i][j + 4] = (i == j) ? 1.0 : 0.0;
        }
    for (int col = 0; col < 4; ++col) {
        int pivot = col;
        for (int r = col + 1; r < 4; ++r)
            if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
        if (std::abs(a[pivot][col]) < 1e-12) throw Error("singular matrix cannot be inverted");
        if (pivot != col)
            for (int j = 0; j < 8; ++j) std::swap(a[col][j], a[pivot][j]);
        const double inv = 1.0 / a[col][col];
        for (int j = 0; j < 8; ++j) a[col][j] *= inv;
        for (int r = 0; r < 4; ++r) {
            if (r == col) continue;
            const double f = a[r][col];
            for (int j = 0; j < 8; ++j) a[r][j] -= f * a[col][j];
        }
    }
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = a[i][j + 4];
    return r;
}

Transform::Transform(const Mat4& m) : m_(m), inv_(m.inverse()) {}

bool Transform::mirrors() const {
    const auto& a = m_.m;
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    return det < 0;
}

Transform Transform::translate(Vec3 d) {
    Mat4 m = Mat4::identity(), inv = Mat4::identity();
    for (int i = 0; i < 3; ++i) {
        m.m[i][3] = d[i];
        inv.m[i][3] = -d[i];
    }
    return {m, inv};
}

Transform Transform::scale(Vec3 s) {
    if (s.x == 0 || s.y == 0 || s.z == 0) throw Error("scale by zero cannot be inverted");
    Mat4 m = Mat4::identity(), inv = Mat4::identity();
    for (int i = 0; i < 3; ++i) {
        m.m[i][i] = s[i];
        inv.m[i][i] = 1.0 / double(s[i]);
    }
    return {m, inv};
}

Transform Transform::rotate(double angle_degrees, Vec3 axis) {
    const double len =
        std::sqrt(double(axis.x) * axis.x + double(axis.y) * axis.y + double(axis.z) * axis.z);
    if (!(len > 0) || !std::isfinite(len))
        throw Error("rotate: the axis must be a non-zero vector");
    const double x = axis.x / len, y = axis.y / len, z = axis.z / len;
    const double a = angle_degrees * 3.14159265358979323846 / 180.0;
    const double c = std::cos(a), s = std::sin(a), t = 1 - c;
    // Rodrigues' rotation formula as a matrix: R = c I + s [k]× + (1 − c) k kᵀ.
    Mat4 m = Mat4::identity();
    m.m[0] = {t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0};
    m.m[1] = {t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0};
    m.m[2] = {t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0};
    return {m, m.transposed()}; // a rotation's inverse is its transpose
}

Transform Transform::look_at(Vec3 eye, Vec3 target, Vec3 up) {
    // Written as !(x > eps) so that NaN input is rejected too.
    if (!(length(target - eye) > 1e-12f)) throw Error("look-at: the eye and the target coincide");
    if (!(length(up) > 1e-12f)) throw Error("look-at: the up vector is zero");
    const Vec3 dir = normalize(target - eye);
    const Vec3 c = cross(normalize(up), dir);
    if (!(length(c) >= 1e-6f))
        throw Error("look-at: the up vector is parallel to the view direction");
    const Vec3 right = normalize(c);
    const Vec3 new_up = cross(dir, right);
    Mat4 m = Mat4::identity();
    for (int i = 0; i < 3; ++i) {
        m.m[i][0] = right[i];
        m.m[i][1] = new_up[i];
        m.m[i][2] = dir[i];
        m.m[i][3] = eye[i];
    }
    return Transform(m);
}

Vec3 Transform::point(Vec3 p) const {
    const auto& a = m_.m;
    const double x = a[0][0] * p.x + a[0][1] * p.y + a[0][2] * p.z + a[0][3];
    const double y = a[1][0] * p.x + a[1][1] * p.y + a[1][2] * p.z + a[1][3];
    const double z = a[2][0] * p.x + a[2][1] * p.y + a[2][2] * p.z + a[2][3];
    const double w = a[3][0] * p.x + a[3][1] * p.y + a[3][2] * p.z + a[3][3];
    const double inv_w = (w == 1.0) ? 1.0 : 1.0 / w;
    return {float(x * inv_w), float(y * inv_w), float(z * inv_w)};
}

Vec3 Transform::vector(Vec3 v) const {
    const auto& a = m_.m;
    return {float(a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z),
            float(a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z),
            float(a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z)};
}

Vec3 Transform::normal(Vec3 n) const {
    const auto& a = inv_.m; // transpose of the inverse: use columns as rows
    return {float(a[0][0] * n.x + a[1][0] * n.y + a[2][0] * n.z),
            float(a[0][1] * n.x + a[1][1] * n.y + a[2][1] * n.z),
            float(a[0][2] * n.x + a[1][2] * n.y + a[2][2] * n.z)};
}

} // namespace lumis
