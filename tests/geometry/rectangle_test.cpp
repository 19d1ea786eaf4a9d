// The rectangle shape: what it accepts, the meshes it recognises as rectangles (with their
// front), its ray test and its uniform points.
#include <gtest/gtest.h>

#include "lumis/geometry/rectangle.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

TEST(Rectangle, RefusesEdgesThatAreNotOrthogonalOrHaveNoLength) {
    EXPECT_THROW(Rectangle({0, 0, 0}, {1, 0, 0}, {0.01f, 1, 0}), Error);
    EXPECT_THROW(Rectangle({0, 0, 0}, {0, 0, 0}, {0, 1, 0}), Error);
    EXPECT_THROW(Rectangle({0, 0, 0}, {1, 0, 0}, {0, INFINITY, 0}), Error);
    const Rectangle r({0, 0, 0}, {2, 0, 0}, {0, 3, 0});
    EXPECT_FLOAT_EQ(r.area(), 6);
    EXPECT_EQ(r.normal(), Vec3(0, 0, 1));
    EXPECT_EQ(Rectangle({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, true).normal(), Vec3(0, 0, -1));
}

TEST(Rectangle, AQuadMeshIsRecognisedWithItsFront) {
    // TriangleMesh::quad winds p0 p1 p2 p3 as (0 1 2) (0 2 3): the front is (p1 − p0) × (p3 − p0).
    TriangleMesh m = TriangleMesh::quad({-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1});
    auto r = as_rectangle(m);
    ASSERT_TRUE(r);
    EXPECT_FLOAT_EQ(r->area(), 4);
    EXPECT_EQ(r->normal(), m.geometric_normal(0));
    m.reverse_orientation = true;
    r = as_rectangle(m);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->normal(), m.geometric_normal(0));
    // Vertex normals decide the front, as for the mesh.
    m.reverse_orientation = false;
    m.normals.assign(4, Vec3(0, -1, 0));
    EXPECT_EQ(as_rectangle(m)->normal(), Vec3(0, -1, 0));
}

TEST(Rectangle, OtherMeshesAreNotRectangles) {
    // A parallelogram, a trapezoid, a bent quad, two triangles facing opposite ways, a triangle.
    EXPECT_FALSE(
        as_rectangle(TriangleMesh::quad({0, 0, 0}, {1, 0, 0}, {1.5f, 1, 0}, {0.5f, 1, 0})));
    EXPECT_FALSE(
        as_rectangle(TriangleMesh::quad({0, 0, 0}, {2, 0, 0}, {1.5f, 1, 0}, {0.5f, 1, 0})));
    EXPECT_FALSE(as_rectangle(TriangleMesh::quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0.1f}, {0, 1, 0})));
    TriangleMesh folded = TriangleMesh::quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
    folded.indices = {0, 1, 2, 0, 3, 2};
    EXPECT_FALSE(as_rectangle(folded));
    TriangleMesh one{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}, {}, {}, false, {}};
    EXPECT_FALSE(as_rectangle(one));
    // The same triangle twice shares all three corners.
    TriangleMesh twice = TriangleMesh::quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
    twice.indices = {0, 1, 2, 0, 1, 2};
    EXPECT_FALSE(as_rectangle(twice));
}

TEST(Rectangle, RaysHitItInsideItsOutlineOnly) {
    const Rectangle r({0, 0, 1}, {2, 0, 0}, {0, 1, 0});
    const auto hit = r.intersect(Ray{{1.5f, 0.25f, -1}, {0, 0, 1}});
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 2);
    EXPECT_EQ(hit->p, Vec3(1.5f, 0.25f, 1));
    EXPECT_FALSE(r.intersect(Ray{{2.5f, 0.25f, -1}, {0, 0, 1}}));
    EXPECT_FALSE(r.intersect(Ray{{1, 0.5f, -1}, {0, 0, -1}})); // behind the origin
    EXPECT_FALSE(r.intersect(Ray{{1, 0.5f, 0}, {1, 0, 0}}));   // parallel
}

TEST(Rectangle, AreaSamplesCoverItUniformlyWithinTheirErrorBound) {
    const Rectangle r({10, -3, 7}, {0, 0, 2}, {0, 4, 0});
    EXPECT_EQ(r.sample_area({0, 0}).p, Vec3(10, -3, 7));
    const ShapeSample s = r.sample_area({0.5f, 0.25f});
    EXPECT_EQ(s.p, Vec3(10, -2, 8));
    EXPECT_FLOAT_EQ(s.pdf, 1.0f / 8);
    EXPECT_GE(s.p_error.x, 0);
    EXPECT_EQ(s.n, r.normal());
}

} // namespace
} // namespace lumis
