// Sphere::intersect (geometry/sphere.h): hits from outside and inside, misses, the open interval
// (t_min, t_max), unnormalized directions, and accuracy for a ray that starts far away.
// (Lives with the light tests because sphere lights are its first user.)
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "lumis/geometry/sphere.h"
#include "lumis/math/ray.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/warp.h"

namespace lumis {
namespace {

Ray ray(Vec3 o, Vec3 d, float t_min = 0.0f, float t_max = std::numeric_limits<float>::infinity()) {
    return Ray{o, d, t_min, t_max};
}

// The nearest root in (t_min, t_max) of |o + t d − c|² = r², in long double from the same float
// inputs: the reference for accuracy.
std::optional<long double> reference_t(const Sphere& s, const Ray& r) {
    const long double ox = (long double)r.o.x - s.center.x, oy = (long double)r.o.y - s.center.y,
                      oz = (long double)r.o.z - s.center.z;
    const long double a =
        (long double)r.d.x * r.d.x + (long double)r.d.y * r.d.y + (long double)r.d.z * r.d.z;
    const long double b = ox * r.d.x + oy * r.d.y + oz * r.d.z; // half of the usual b
    const long double tc = -b / a;
    const long double px = ox + tc * r.d.x, py = oy + tc * r.d.y, pz = oz + tc * r.d.z;
    const long double h2 = (long double)s.radius * s.radius - (px * px + py * py + pz * pz);
    if (h2 < 0) return std::nullopt;
    const long double h = std::sqrt(h2 / a);
    for (long double t : {tc - h, tc + h})
        if (t > r.t_min && t < r.t_max) return t;
    return std::nullopt;
}

TEST(Sphere, HitFromOutside) {
    const Sphere s{{0, 0, 0}, 1};
    const auto t = s.intersect_t(ray({0, 0, -5}, {0, 0, 1}));
    ASSERT_TRUE(t);
    EXPECT_FLOAT_EQ(*t, 4.0f);
    const Sphere s2{{1, 2, 3}, 0.5f};
    const auto t2 = s2.intersect_t(ray({1, 2, 0}, {0, 0, 1}));
    ASSERT_TRUE(t2);
    EXPECT_FLOAT_EQ(*t2, 2.5f);
    // An oblique ray: the hit point lies on the surface.
    const Vec3 o(3, 0.2f, -0.4f), d = normalize(Vec3(-1, 0.1f, 0.15f));
    const auto t3 = s.intersect_t(ray(o, d));
    ASSERT_TRUE(t3);
    EXPECT_NEAR(length(o + d * *t3), 1.0f, 1e-6f);
}

TEST(Sphere, HitFromInsideReturnsTheExit) {
    const Sphere s{{0, 0, 0}, 1};
    const auto t = s.intersect_t(ray({0, 0, 0}, {0, 0, 1}));
    ASSERT_TRUE(t);
    EXPECT_FLOAT_EQ(*t, 1.0f);
    const auto t2 = s.intersect_t(ray({0.5f, 0, 0}, {1, 0, 0}));
    ASSERT_TRUE(t2);
    EXPECT_FLOAT_EQ(*t2, 0.5f);
    const auto t3 = s.intersect_t(ray({0.5f, 0, 0}, {-1, 0, 0}));
    ASSERT_TRUE(t3);
    EXPECT_FLOAT_EQ(*t3, 1.5f);
}

TEST(Sphere, Misses) {
    const Sphere s{{0, 0, 0}, 1};
    EXPECT_FALSE(s.intersect_t(ray({0, 2, -5}, {0, 0, 1})));       // passes beside
    EXPECT_FALSE(s.intersect_t(ray({0, 0, -5}, {0, 0, -1})));      // points away
    EXPECT_FALSE(s.intersect_t(ray({0, 0, 5}, {0, 0, 1})));        // sphere behind
    EXPECT_FALSE(s.intersect_t(ray({0, 1.0001f, -5}, {0, 0, 1}))); // just beside
    EXPECT_TRUE(s.intersect_t(ray({0, 0.9999f, -5}, {0, 0, 1})));  // just inside the rim
}

TEST(Sphere, RespectsTheOpenInterval) {
    const Sphere s{{0, 0, 0}, 1};
    const Vec3 o(0, 0, -5), d(0, 0, 1); // roots at 4 and 6
    EXPECT_FALSE(s.intersect_t(ray(o, d, 0.0f, 3.9f)));
    EXPECT_FALSE(s.intersect_t(ray(o, d, 0.0f, 4.0f))); // t_max is exclusive
    EXPECT_FLOAT_EQ(*s.intersect_t(ray(o, d, 0.0f, 4.1f)), 4.0f);
    EXPECT_FLOAT_EQ(*s.intersect_t(ray(o, d, 4.0f)), 6.0f); // t_min is exclusive: the far root
    EXPECT_FLOAT_EQ(*s.intersect_t(ray(o, d, 4.5f)), 6.0f);
    EXPECT_FALSE(s.intersect_t(ray(o, d, 4.5f, 5.9f)));
    EXPECT_FALSE(s.intersect_t(ray(o, d, 6.5f)));
}

TEST(Sphere, UnnormalizedDirectionGivesTInItsUnits) {
    const Sphere s{{0, 0, 0}, 1};
    const auto t = s.intersect_t(ray({0, 0, -5}, {0, 0, 2}));
    ASSERT_TRUE(t);
    EXPECT_FLOAT_EQ(*t, 2.0f);
}

// A ray from 1e4 away: the quadratic is solved in double with the stable formulas, so t is
// accurate to float precision (|Δt|/t ≤ 1e-6) and the hit point o + t·d (in double) lies on the
// surface to 1e-6 of the distance travelled. (In float, o + t·d itself is only good to the float
// spacing at 1e4, ~1e-3: callers that need the point on the surface should re-project it.)
TEST(Sphere, FarRayIsAccurate) {
    Pcg32 rng(3, 4);
    for (float r : {1.0f, 0.01f, 100.0f}) {
        const Sphere s{{12.5f, -3.0f, 7.25f}, r};
        for (int k = 0; k < 2000; ++k) {
            const Vec3 dir_to_o = sample_uniform_sphere({rng.next_float(), rng.next_float()});
            const Vec3 o = s.center + dir_to_o * 1e4f;
            // Aim at a random point of the disk the sphere presents, out to 0.999 r.
            const Vec2 disk = sample_concentric_disk({rng.next_float(), rng.next_float()});
            const Frame f(-dir_to_o);
            const Vec3 target = s.center + (f.s * disk.x + f.t * disk.y) * (0.999f * r);
            const Vec3 d = normalize(target - o);
            const Ray ry = ray(o, d);
            const auto t = s.intersect_t(ry);
            const auto t_ref = reference_t(s, ry);
            ASSERT_EQ(bool(t), bool(t_ref)) << "r = " << r << ", k = " << k;
            if (!t) continue;
            EXPECT_NEAR(*t / double(*t_ref), 1.0, 1e-6) << "r = " << r << ", k = " << k;
            const double px = double(o.x) + double(*t) * d.x - s.center.x;
            const double py = double(o.y) + double(*t) * d.y - s.center.y;
            const double pz = double(o.z) + double(*t) * d.z - s.center.z;
            EXPECT_NEAR(std::sqrt(px * px + py * py + pz * pz), r, 1e-6 * 1e4)
                << "r = " << r << ", k = " << k;
            // The exit point, past the entry (t_min between the roots).
            const Ray beyond = ray(o, d, *t * (1 + 1e-6f) + 1e-3f * r);
            const auto t_exit = s.intersect_t(beyond);
            const auto t_exit_ref = reference_t(s, beyond);
            ASSERT_EQ(bool(t_exit), bool(t_exit_ref)) << "r = " << r << ", k = " << k;
            if (t_exit) {
                EXPECT_NEAR(*t_exit / double(*t_exit_ref), 1.0, 1e-6)
                    << "r = " << r << ", k = " << k;
            }
        }
    }
}

TEST(Sphere, AreaAndNormal) {
    const Sphere s{{1, 2, 3}, 2};
    EXPECT_FLOAT_EQ(s.area(), 16.0f * kPi);
    const Vec3 n = s.normal_at({1, 2, 5});
    EXPECT_FLOAT_EQ(n.z, 1.0f);
    EXPECT_NEAR(length(s.normal_at({2.2f, 3.1f, 2.0f})), 1.0f, 1e-6f);
}

} // namespace
} // namespace lumis
