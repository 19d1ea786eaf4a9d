// Small fixed-size vectors: Vec2 for sample points and pixel coordinates, Vec3 for points,
// directions and normals. Colors are never a Vec3: they are a Spectrum (math/spectrum.h).
#pragma once

#include <algorithm>
#include <cmath>

namespace lumis {

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 1.0f / kPi;
inline constexpr float kInv2Pi = 1.0f / (2.0f * kPi);
inline constexpr float kInv4Pi = 1.0f / (4.0f * kPi);

struct Vec2 {
    float x = 0, y = 0;
    constexpr Vec2() = default;
    constexpr Vec2(float x_, float y_) : x(x_), y(y_) {}
    constexpr float operator[](int i) const { return i == 0 ? x : y; }
    constexpr Vec2 operator+(Vec2 b) const { return {x + b.x, y + b.y}; }
    constexpr Vec2 operator-(Vec2 b) const { return {x - b.x, y - b.y}; }
    constexpr Vec2 operator*(float s) const { return {x * s, y * s}; }
};

struct Vec3 {
    float x = 0, y = 0, z = 0;
    constexpr Vec3() = default;
    constexpr Vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
    constexpr float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr Vec3 operator+(Vec3 b) const { return {x + b.x, y + b.y, z + b.z}; }
    constexpr Vec3 operator-(Vec3 b) const { return {x - b.x, y - b.y, z - b.z}; }
    constexpr Vec3 operator-() const { return {-x, -y, -z}; }
    constexpr Vec3 operator*(float s) const { return {x * s, y * s, z * s}; }
    // One division and three products: a division costs several multiplications.
    constexpr Vec3 operator/(float s) const {
        const float inv = 1.0f / s;
        return {x * inv, y * inv, z * inv};
    }
    constexpr Vec3& operator+=(Vec3 b) { return *this = *this + b; }
    constexpr Vec3& operator-=(Vec3 b) { return *this = *this - b; }
    constexpr Vec3& operator*=(float s) { return *this = *this * s; }
    constexpr bool operator==(const Vec3&) const = default;
};

constexpr Vec3 operator*(float s, Vec3 v) { return v * s; }
constexpr float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr float length_squared(Vec3 v) { return dot(v, v); }
inline float length(Vec3 v) { return std::sqrt(dot(v, v)); }
inline Vec3 normalize(Vec3 v) { return v / length(v); }
inline float distance(Vec3 a, Vec3 b) { return length(a - b); }
constexpr Vec3 min(Vec3 a, Vec3 b) {
    return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
constexpr Vec3 max(Vec3 a, Vec3 b) {
    return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}

// Mirror reflection of w about n (both pointing away from the surface).
constexpr Vec3 reflect(Vec3 w, Vec3 n) { return 2.0f * dot(w, n) * n - w; }

// 1 − cos of the angle between the directions a and b, unit up to float rounding (|a|², |b|²
// = 1 + ε with |ε| ≲ 1e-6), in double and without cancellation. 1 − a·b is useless near the lobe
// of a sharp BSDF: at an angle of 3e-3 rad it is 5e-6, while a float dot product carries an
// absolute error of ~6e-8 and float "unit" vectors are unit only to ~6e-8, together ~1 % of
// 1 − cos. Instead the law of cosines, |a − b|² = (|a| − |b|)² + 2|a||b|(1 − cos), gives
//   1 − cos = (|a − b|² − (|a| − |b|)²) / (2|a||b|)  ≈  |a − b|²/2 · (2 − (|a|² + |b|²)/2),
// where the approximation drops terms of order ε² (~1e-14): 1/(|a||b|) = 1 − (ε_a + ε_b)/2 +
// O(ε²) and (|a| − |b|)² = O(ε²). Nothing cancels: in double, a − b of two floats is exact and
// the squares lose ~1e-16, so this is 1 − cos of the vectors as given (rounding and all) to
// ~1e-13 relative, without the square roots and division of the exact form (a third of the
// cost of Phong's pdf).
inline double one_minus_cos_angle(Vec3 a, Vec3 b) {
    const double dx = double(a.x) - b.x, dy = double(a.y) - b.y, dz = double(a.z) - b.z;
    const double a2 = double(a.x) * a.x + double(a.y) * a.y + double(a.z) * a.z;
    const double b2 = double(b.x) * b.x + double(b.y) * b.y + double(b.z) * b.z;
    return (dx * dx + dy * dy + dz * dz) * (1.0 - 0.25 * (a2 + b2));
}

// sqrt that clamps tiny negative arguments from rounding to zero.
inline float safe_sqrt(float x) { return std::sqrt(std::max(0.0f, x)); }
inline float safe_acos(float x) { return std::acos(std::clamp(x, -1.0f, 1.0f)); }
constexpr float sqr(float x) { return x * x; }

} // namespace lumis
