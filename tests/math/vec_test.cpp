// Vec2/Vec3 arithmetic and the helpers the estimators lean on: reflect, normalize, cross.
#include "lumis/math/vec.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "lumis/math/ray.h"
#include "lumis/math/spectrum.h"

namespace lumis {
namespace {

void expect_vec_near(Vec3 a, Vec3 b, float tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

Vec3 random_unit(std::mt19937& engine) {
    std::normal_distribution<float> g;
    for (;;) {
        const Vec3 v(g(engine), g(engine), g(engine));
        if (length(v) > 1e-3f) return normalize(v);
    }
}

TEST(Vec3, ArithmeticAndProducts) {
    static_assert(cross(Vec3(1, 0, 0), Vec3(0, 1, 0)) == Vec3(0, 0, 1));
    static_assert(cross(Vec3(0, 1, 0), Vec3(0, 0, 1)) == Vec3(1, 0, 0));
    static_assert(cross(Vec3(0, 0, 1), Vec3(1, 0, 0)) == Vec3(0, 1, 0));
    static_assert(dot(Vec3(1, 2, 3), Vec3(4, -5, 6)) == 12);
    static_assert(Vec3(1, 2, 3) - Vec3(3, 2, 1) == Vec3(-2, 0, 2));
    static_assert(2.0f * Vec3(1, 2, 3) == Vec3(2, 4, 6));
    static_assert(Vec3(2, 4, 6) / 2.0f == Vec3(1, 2, 3));
    static_assert(-Vec3(1, -2, 3) == Vec3(-1, 2, -3));
    static_assert(length_squared(Vec3(1, 2, 2)) == 9);
    static_assert(min(Vec3(1, 5, 3), Vec3(2, 4, 3)) == Vec3(1, 4, 3));
    static_assert(max(Vec3(1, 5, 3), Vec3(2, 4, 3)) == Vec3(2, 5, 3));
    EXPECT_EQ(cross(Vec3(2, 3, 4), Vec3(5, 6, 7)), Vec3(-3, 6, -3));
    EXPECT_FLOAT_EQ(length(Vec3(2, 3, 6)), 7.0f);
    EXPECT_FLOAT_EQ(distance(Vec3(1, 1, 1), Vec3(4, 5, 1)), 5.0f);
    Vec3 v(1, 2, 3);
    v += Vec3(1, 1, 1);
    v -= Vec3(0, 1, 0);
    v *= 2;
    EXPECT_EQ(v, Vec3(4, 4, 8));
    v[1] = -1;
    EXPECT_EQ(v[0], 4);
    EXPECT_EQ(v[1], -1);
    EXPECT_EQ(v[2], 8);
    const Vec2 w = Vec2(1, 2) + Vec2(3, 4) * 2.0f - Vec2(1, 1);
    EXPECT_EQ(w.x, 6);
    EXPECT_EQ(w.y, 9);
    EXPECT_EQ(w[0], 6);
    EXPECT_EQ(w[1], 9);
}

TEST(Vec3, CrossIsPerpendicularAndAntisymmetric) {
    std::mt19937 engine(11);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 a = random_unit(engine), b = random_unit(engine);
        const Vec3 c = cross(a, b);
        EXPECT_NEAR(dot(c, a), 0, 1e-6f);
        EXPECT_NEAR(dot(c, b), 0, 1e-6f);
        expect_vec_near(cross(b, a), -c, 0);
        // |a × b|² + (a · b)² = |a|²|b|² (Lagrange's identity).
        EXPECT_NEAR(length_squared(c) + sqr(dot(a, b)), 1.0f, 1e-5f);
    }
}

TEST(Vec3, NormalizeGivesAUnitVectorInTheSameDirection) {
    std::mt19937 engine(12);
    std::uniform_real_distribution<float> u(-100, 100);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 v(u(engine), u(engine), u(engine));
        const Vec3 n = normalize(v);
        EXPECT_NEAR(length(n), 1, 1e-6f);
        EXPECT_NEAR(dot(n, v), length(v), 1e-4f * length(v)); // parallel, not anti-parallel
        expect_vec_near(normalize(n), n, 3e-7f);              // idempotent
    }
    expect_vec_near(normalize(Vec3(0, 0, -5)), {0, 0, -1}, 0);
    expect_vec_near(normalize(Vec3(3, 0, 4)), {0.6f, 0, 0.8f}, 1e-7f);
    // Tiny and huge vectors still normalize (no overflow/underflow of the squared length in
    // the range renderers use).
    expect_vec_near(normalize(Vec3(1e-15f, 0, 0)), {1, 0, 0}, 1e-6f);
    expect_vec_near(normalize(Vec3(0, 1e15f, 0)), {0, 1, 0}, 1e-6f);
}

TEST(Vec3, ReflectMirrorsAboutTheNormal) {
    // By hand: about +z, the tangential part flips and the normal part stays.
    expect_vec_near(reflect({0.6f, 0, 0.8f}, {0, 0, 1}), {-0.6f, 0, 0.8f}, 1e-7f);
    expect_vec_near(reflect({0, 0, 1}, {0, 0, 1}), {0, 0, 1}, 0);
    expect_vec_near(reflect({1, 0, 0}, {0, 0, 1}), {-1, 0, 0}, 0);
    static_assert(reflect(Vec3(1, 2, 3), Vec3(0, 1, 0)) == Vec3(-1, 2, -3));

    std::mt19937 engine(13);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 w = random_unit(engine), n = random_unit(engine);
        const Vec3 r = reflect(w, n);
        EXPECT_NEAR(length(r), 1, 1e-5f);         // a unit stays a unit
        EXPECT_NEAR(dot(r, n), dot(w, n), 1e-5f); // same angle with the normal
        expect_vec_near(reflect(r, n), w, 1e-5f); // an involution
        // w and r are symmetric about n: their sum lies along n, their difference across it.
        EXPECT_NEAR(length(cross(w + r, n)), 0, 1e-5f);
        EXPECT_NEAR(dot(w - r, n), 0, 1e-5f);
        // reflect points away from the surface when w does (both "away" by convention).
        if (dot(w, n) > 0) {
            EXPECT_GT(dot(r, n), 0);
        }
    }
}

TEST(Vec3, SafeMathClampsRoundingErrors) {
    EXPECT_EQ(safe_sqrt(-1e-7f), 0.0f);
    EXPECT_FLOAT_EQ(safe_sqrt(4), 2.0f);
    EXPECT_EQ(safe_acos(1.0000001f), 0.0f);
    EXPECT_FLOAT_EQ(safe_acos(-1.0000001f), kPi);
    EXPECT_FALSE(std::isnan(safe_acos(1.5f)));
    static_assert(sqr(-3.0f) == 9.0f);
    EXPECT_FLOAT_EQ(kInvPi * kPi, 1.0f);
    EXPECT_FLOAT_EQ(kInv2Pi * 2 * kPi, 1.0f);
    EXPECT_FLOAT_EQ(kInv4Pi * 4 * kPi, 1.0f);
}

TEST(Ray, At) {
    const Ray ray{{1, 2, 3}, {0, 0, -1}};
    EXPECT_EQ(ray.at(2), Vec3(1, 2, 1));
    EXPECT_EQ(ray.t_min, 0.0f);
    EXPECT_TRUE(std::isinf(ray.t_max));
}

// The origin moves off the surface by the error box's extent along the normal, to w's side, and
// is rounded away so that the addition cannot undo it.
TEST(Ray, OffsetRayOriginClearsTheErrorBox) {
    const Vec3 p(1e5f, 3, -2), err(0.01f, 0.02f, 0.03f), n(0, 0, 1);
    const Vec3 up = offset_ray_origin(p, err, n, {0.3f, 0, 1});
    const Vec3 down = offset_ray_origin(p, err, n, {0.3f, 0, -1});
    EXPECT_GT(up.z, p.z + 0.03f);
    EXPECT_LT(down.z, p.z - 0.03f);
    EXPECT_EQ(up.x, p.x);
    EXPECT_EQ(up.y, p.y);
    // A tilted normal moves by |n|·err along n.
    const Vec3 nt = normalize(Vec3(1, 1, 0));
    const Vec3 t = offset_ray_origin(p, err, nt, nt);
    EXPECT_GE(dot(t - p, nt), dot(Vec3(std::abs(nt.x), std::abs(nt.y), 0), err) * 0.999f);
    // No error: the origin stays (up to the rounding step), never behind.
    const Vec3 z = offset_ray_origin(p, {}, n, n);
    EXPECT_EQ(z, p);
    EXPECT_GT(next_float_up(1.0f), 1.0f);
    EXPECT_LT(next_float_down(1.0f), 1.0f);
    EXPECT_GT(next_float_up(-0.0f), 0.0f);
    EXPECT_LT(next_float_down(0.0f), 0.0f);
}

TEST(Spectrum, ArithmeticAndLuminance) {
    const Spectrum a(1, 2, 3), b(0.5f);
    EXPECT_EQ(a * b, Spectrum(0.5f, 1, 1.5f));
    EXPECT_EQ(a + b, Spectrum(1.5f, 2.5f, 3.5f));
    EXPECT_EQ(a - b, Spectrum(0.5f, 1.5f, 2.5f));
    EXPECT_EQ(2.0f * a, Spectrum(2, 4, 6));
    EXPECT_EQ(a / 2.0f, Spectrum(0.5f, 1, 1.5f));
    EXPECT_EQ(a.max_component(), 3);
    EXPECT_FLOAT_EQ(a.average(), 2);
    EXPECT_FLOAT_EQ(Spectrum(1).luminance(), 1.0f); // the weights sum to one
    EXPECT_TRUE(Spectrum().is_black());
    EXPECT_FALSE(Spectrum(0, 0, 1e-30f).is_black());
    EXPECT_FALSE(Spectrum(0, NAN, 0).is_finite());
    EXPECT_FALSE(Spectrum(0, 0, INFINITY).is_finite());
    EXPECT_TRUE(a.is_finite());
    EXPECT_EQ(a[0], 1);
    EXPECT_EQ(a[1], 2);
    EXPECT_EQ(a[2], 3);
}

} // namespace
} // namespace lumis
