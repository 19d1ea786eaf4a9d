// invert_uniform_triangle (sampling/warp.h) undoes Heitz's low-distortion map
// sample_uniform_triangle: u → b → u and b → u → b round trips on a grid that includes the
// edges and the diagonal where the map switches halves, and on random points.
#include <cmath>

#include <gtest/gtest.h>

#include "lumis/sampling/rng.h"
#include "lumis/sampling/warp.h"

namespace lumis {
namespace {

TEST(UniformTriangleInverse, SquareToTriangleToSquare) {
    const int n = 129;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const Vec2 u(float(i) / (n - 1), float(j) / (n - 1)); // the diagonal i = j included
            const Vec2 v = invert_uniform_triangle(sample_uniform_triangle(u));
            EXPECT_NEAR(v.x, u.x, 1e-6f) << i << " " << j;
            EXPECT_NEAR(v.y, u.y, 1e-6f) << i << " " << j;
        }
    Pcg32 rng(3, 5);
    for (int k = 0; k < 100000; ++k) {
        const Vec2 u(rng.next_float(), rng.next_float());
        const Vec2 v = invert_uniform_triangle(sample_uniform_triangle(u));
        ASSERT_NEAR(v.x, u.x, 1e-6f);
        ASSERT_NEAR(v.y, u.y, 1e-6f);
    }
}

TEST(UniformTriangleInverse, TriangleToSquareToTriangle) {
    Pcg32 rng(4, 6);
    for (int k = 0; k < 100000; ++k) {
        const float b0 = rng.next_float(), b1 = rng.next_float() * (1 - b0);
        const Vec2 u = invert_uniform_triangle(Vec3(b0, b1, 1 - b0 - b1));
        ASSERT_GE(u.x, 0.0f);
        ASSERT_LE(u.x, 1.0f);
        ASSERT_GE(u.y, 0.0f);
        ASSERT_LE(u.y, 1.0f);
        const Vec3 b = sample_uniform_triangle(u);
        ASSERT_NEAR(b.x, b0, 1e-6f);
        ASSERT_NEAR(b.y, b1, 1e-6f);
    }
}

TEST(UniformTriangleInverse, VerticesGoToCornersOfTheSquare) {
    auto at = [](float b0, float b1) { return invert_uniform_triangle(Vec3(b0, b1, 1 - b0 - b1)); };
    EXPECT_EQ(at(1, 0).x, 1.0f);
    EXPECT_EQ(at(1, 0).y, 0.0f);
    EXPECT_EQ(at(0, 1).x, 0.0f);
    EXPECT_EQ(at(0, 1).y, 1.0f);
    EXPECT_EQ(at(0, 0).x, 0.0f);
    EXPECT_EQ(at(0, 0).y, 0.0f);
}

} // namespace
} // namespace lumis
