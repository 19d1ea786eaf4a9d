// Frame: the local shading basis (s, t, n) must be orthonormal and right-handed (s × t = n) for
// every unit normal, including the poles and the neighbourhood of −z where the branchless
// construction divides by (1 + |n.z|)-like terms; and to_local / to_world must invert each other.
#include "lumis/math/frame.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace lumis {
namespace {

constexpr float kTol = 2e-6f;

void expect_vec_near(Vec3 a, Vec3 b, float tol, const std::string& what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

std::string show(Vec3 v) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "n = (%.9g, %.9g, %.9g)", v.x, v.y, v.z);
    return buffer;
}

void expect_orthonormal_right_handed(const Frame& f, Vec3 n) {
    const std::string what = show(n);
    EXPECT_EQ(f.n, n) << what; // the normal is kept as given
    EXPECT_NEAR(length(f.s), 1, kTol) << what;
    EXPECT_NEAR(length(f.t), 1, kTol) << what;
    EXPECT_NEAR(dot(f.s, f.t), 0, kTol) << what;
    EXPECT_NEAR(dot(f.s, f.n), 0, kTol) << what;
    EXPECT_NEAR(dot(f.t, f.n), 0, kTol) << what;
    expect_vec_near(cross(f.s, f.t), f.n, 4 * kTol, what + ": s x t = n");
    expect_vec_near(cross(f.t, f.n), f.s, 4 * kTol, what + ": t x n = s");
    EXPECT_TRUE(std::isfinite(f.s.x) && std::isfinite(f.s.y) && std::isfinite(f.s.z)) << what;
    EXPECT_TRUE(std::isfinite(f.t.x) && std::isfinite(f.t.y) && std::isfinite(f.t.z)) << what;
}

// Unit normals: random ones over the sphere, the axes, and a sweep toward −z (and +z) from
// 1e-1 down to 1e-8 off the pole, in every quadrant.
std::vector<Vec3> test_normals() {
    std::vector<Vec3> normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0},     {-1, 0, 0},
                                 {0, 1, 0}, {0, -1, 0}, {1, 0, -0.0f}, {0, 1, -0.0f}};
    std::mt19937 engine(5);
    std::normal_distribution<float> gauss;
    for (int i = 0; i < 20000; ++i) {
        const Vec3 v(gauss(engine), gauss(engine), gauss(engine));
        if (length(v) > 1e-3f) normals.push_back(normalize(v));
    }
    for (float eps = 1e-1f; eps >= 1e-8f; eps *= 0.1f)
        for (float sx : {-1.0f, 1.0f})
            for (float sy : {-1.0f, 1.0f})
                for (float pole : {-1.0f, 1.0f}) {
                    normals.push_back(normalize(Vec3(sx * eps, sy * 0.5f * eps, pole)));
                    normals.push_back(normalize(Vec3(sx * eps, 0, pole)));
                    normals.push_back(normalize(Vec3(0, sy * eps, pole)));
                }
    // Directly below the pole, the float just above −1 in z.
    normals.push_back(
        Vec3(0, std::sqrt(1 - sqr(std::nextafter(-1.0f, 0.0f))), std::nextafter(-1.0f, 0.0f)));
    return normals;
}

TEST(Frame, DefaultIsTheIdentityBasis) {
    const Frame f;
    EXPECT_EQ(f.s, Vec3(1, 0, 0));
    EXPECT_EQ(f.t, Vec3(0, 1, 0));
    EXPECT_EQ(f.n, Vec3(0, 0, 1));
    EXPECT_EQ(f.to_local({0.3f, -0.4f, 0.5f}), Vec3(0.3f, -0.4f, 0.5f));
}

TEST(Frame, OrthonormalAndRightHandedForEveryNormal) {
    for (const Vec3 n : test_normals()) expect_orthonormal_right_handed(Frame(n), n);
}

TEST(Frame, PolesByHand) {
    const Frame up(Vec3(0, 0, 1));
    EXPECT_EQ(up.s, Vec3(1, 0, 0));
    EXPECT_EQ(up.t, Vec3(0, 1, 0));
    const Frame down(Vec3(0, 0, -1));
    expect_orthonormal_right_handed(down, {0, 0, -1});
    EXPECT_EQ(cross(down.s, down.t), Vec3(0, 0, -1));
}

TEST(Frame, LocalAndWorldRoundTrip) {
    std::mt19937 engine(6);
    std::uniform_real_distribution<float> u(-1, 1);
    int checked = 0;
    for (const Vec3 n : test_normals()) {
        const Frame f(n);
        // The normal is +z in local coordinates, s and t are +x and +y.
        expect_vec_near(f.to_local(n), {0, 0, 1}, 4 * kTol, show(n) + ": to_local(n)");
        expect_vec_near(f.to_local(f.s), {1, 0, 0}, 4 * kTol, show(n) + ": to_local(s)");
        expect_vec_near(f.to_world({0, 0, 1}), n, 0, show(n) + ": to_world(z)");
        const Vec3 v(u(engine), u(engine), u(engine));
        expect_vec_near(f.to_world(f.to_local(v)), v, 8 * kTol, show(n) + ": world round trip");
        expect_vec_near(f.to_local(f.to_world(v)), v, 8 * kTol, show(n) + ": local round trip");
        // cos θ in the local frame is the cosine with the normal.
        EXPECT_NEAR(cos_theta(f.to_local(v)), dot(v, n), 4 * kTol);
        // Lengths are preserved (a rotation).
        EXPECT_NEAR(length(f.to_local(v)), length(v), 8 * kTol);
        ++checked;
    }
    EXPECT_GT(checked, 20000);
}

TEST(Frame, LocalDirectionHelpers) {
    EXPECT_FLOAT_EQ(cos_theta({0.6f, 0, 0.8f}), 0.8f);
    EXPECT_FLOAT_EQ(abs_cos_theta({0.6f, 0, -0.8f}), 0.8f);
    EXPECT_TRUE(same_hemisphere({0, 0, 1}, {0.5f, 0.5f, 0.1f}));
    EXPECT_FALSE(same_hemisphere({0, 0, 1}, {0.5f, 0.5f, -0.1f}));
    EXPECT_FALSE(same_hemisphere({0, 0, 1}, {1, 0, 0})); // grazing is in neither
}

} // namespace
} // namespace lumis
