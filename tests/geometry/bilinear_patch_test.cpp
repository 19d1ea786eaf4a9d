// Bilinear patches (geometry/bilinear_patch.h) against closed forms on the hyperbolic paraboloid
// z = xy over the unit square (p00 = 0, p10 = x, p01 = y, p11 = (1, 1, 1), so p(u, v) =
// (u, v, uv)): hit points, t, uv and normals of known rays, a ray that meets it twice, rays that
// miss it, the parametrisation with and without vertex uvs, (u, v) found again from a point, and
// its area by Monte Carlo and by a fine midpoint rule against the Gauss–Legendre rule area() uses;
// it also runs as Embree user geometry. The Monte Carlo check holds the estimate within 4 standard
// errors (fixed seed).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "lumis/geometry/bilinear_patch.h"
#include "lumis/geometry/embree_scene.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"

namespace lumis {
namespace {

BilinearPatchMesh saddle() {
    BilinearPatchMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}};
    m.indices = {0, 1, 2, 3};
    return m;
}

// The unit normal of z = xy at (x, y), oriented as ∂p/∂u × ∂p/∂v = (−v, −u, 1).
Vec3 saddle_normal(float x, float y) { return normalize(Vec3(-y, -x, 1)); }

void expect_near(Vec3 a, Vec3 b, float tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(BilinearPatch, AVerticalRayHitsTheSaddleAtZEqualsXY) {
    const BilinearPatchMesh m = saddle();
    for (const Vec2 xy : {Vec2(0.3f, 0.7f), Vec2(0.9f, 0.9f), Vec2(0.05f, 0.6f)}) {
        BilinearPatchMesh::PatchHit h[2];
        ASSERT_EQ(m.intersect(0, Ray{{xy.x, xy.y, 5}, {0, 0, -1}}, h), 1);
        EXPECT_NEAR(h[0].t, 5 - xy.x * xy.y, 1e-6f);
        EXPECT_NEAR(h[0].uv.x, xy.x, 1e-6f);
        EXPECT_NEAR(h[0].uv.y, xy.y, 1e-6f);
        SurfaceInteraction si;
        m.interaction(0, h[0].uv, Ray{{xy.x, xy.y, 5}, {0, 0, -1}}, h[0].t, si);
        expect_near(si.p, Vec3(xy.x, xy.y, xy.x * xy.y), 1e-6f);
        expect_near(si.ng, saddle_normal(xy.x, xy.y), 1e-6f);
        EXPECT_EQ(si.ng, si.ns);
    }
}

TEST(BilinearPatch, ASlantedRayMeetsItWhereTheQuadraticSaysAndTwiceAlongTheDiagonal) {
    const BilinearPatchMesh m = saddle();
    // o + s d with o = (0.2, 0.3, 2), d = (0.3, 0.2, −1): (0.2 + 0.3 s)(0.3 + 0.2 s) = 2 − s,
    // 0.06 s² + 1.13 s − 1.94 = 0.
    const double s = (-1.13 + std::sqrt(1.13 * 1.13 + 4 * 0.06 * 1.94)) / (2 * 0.06);
    BilinearPatchMesh::PatchHit h[2];
    ASSERT_EQ(m.intersect(0, Ray{{0.2f, 0.3f, 2}, {0.3f, 0.2f, -1}}, h), 1);
    EXPECT_NEAR(h[0].t, s, 1e-5);
    EXPECT_NEAR(h[0].uv.x, 0.2 + 0.3 * s, 1e-5);
    EXPECT_NEAR(h[0].uv.y, 0.3 + 0.2 * s, 1e-5);
    // (s, s, s − 0.16) lies on z = xy at s² = s − 0.16: s = 0.2 and 0.8, nearest first.
    const Ray diagonal{{0, 0, -0.16f}, {1, 1, 1}};
    ASSERT_EQ(m.intersect(0, diagonal, h), 2);
    EXPECT_NEAR(h[0].t, 0.2f, 1e-6f);
    EXPECT_NEAR(h[1].t, 0.8f, 1e-6f);
    EXPECT_NEAR(h[0].uv.x, 0.2f, 1e-6f);
    EXPECT_NEAR(h[1].uv.y, 0.8f, 1e-6f);
    // The ray's own t_max and t_min cut the crossings.
    EXPECT_EQ(m.intersect(0, Ray{diagonal.o, diagonal.d, 0, 0.5f}, h), 1);
    EXPECT_EQ(m.intersect(0, Ray{diagonal.o, diagonal.d, 0.5f, INFINITY}, h), 1);
    EXPECT_NEAR(h[0].t, 0.8f, 1e-6f);
}

TEST(BilinearPatch, RaysBesideAboveOrAwayMissIt) {
    const BilinearPatchMesh m = saddle();
    BilinearPatchMesh::PatchHit h[2];
    EXPECT_EQ(m.intersect(0, Ray{{1.5f, 0.5f, 5}, {0, 0, -1}}, h), 0);       // beside
    EXPECT_EQ(m.intersect(0, Ray{{0.5f, 0.5f, 5}, {0, 0, 1}}, h), 0);        // away from it
    EXPECT_EQ(m.intersect(0, Ray{{-1, 0.5f, 2}, {1, 0, 0}}, h), 0);          // above, parallel
    EXPECT_EQ(m.intersect(0, Ray{{0.5f, 0.5f, 5}, {0, 0, -1}, 0, 4}, h), 0); // short of it
}

TEST(BilinearPatch, OrientationFollowsReverseOrientationVertexNormalsAndMirrors) {
    BilinearPatchMesh m = saddle();
    const Vec2 uv(0.4f, 0.5f);
    const Vec3 n = saddle_normal(0.4f, 0.5f);
    expect_near(m.geometric_normal(0, uv), n, 1e-6f);
    // Mirrored, the normal is the mirror image of the original's (the same side).
    expect_near(m.transformed(Transform::scale({-1, 1, 1})).geometric_normal(0, uv),
                Vec3(-n.x, n.y, n.z), 1e-6f);
    m.reverse_orientation = true;
    expect_near(m.geometric_normal(0, uv), -n, 1e-6f);
    m.reverse_orientation = false;
    m.normals.assign(4, Vec3(0, 0, -1)); // vertex normals decide the front
    expect_near(m.geometric_normal(0, uv), -n, 1e-6f);
    SurfaceInteraction si;
    m.interaction(0, uv, Ray{{0.4f, 0.5f, 5}, {0, 0, -1}}, 4.8f, si);
    expect_near(si.ns, Vec3(0, 0, -1), 1e-6f);
}

TEST(BilinearPatch, TheParametrisationIsTheSurfaceDerivativesAndTheVertexUvs) {
    BilinearPatchMesh m = saddle();
    SurfaceInteraction si;
    m.interaction(0, {0.25f, 0.5f}, Ray{{0.25f, 0.5f, 5}, {0, 0, -1}}, 4.875f, si);
    m.parametrise(si);
    EXPECT_NEAR(si.uv.x, 0.25f, 1e-6f);
    EXPECT_NEAR(si.uv.y, 0.5f, 1e-6f);
    expect_near(si.dpdu, Vec3(1, 0, 0.5f), 1e-6f); // ∂/∂u (u, v, uv) = (1, 0, v)
    expect_near(si.dpdv, Vec3(0, 1, 0.25f), 1e-6f);
    // ∂n/∂u of n = (−v, −u, 1)/√(1 + u² + v²) at (u, v), by central differences.
    const auto n = [](double u, double v) {
        const double l = std::sqrt(1 + u * u + v * v);
        return Vec3(float(-v / l), float(-u / l), float(1 / l));
    };
    const float e = 1e-3f;
    expect_near(si.dndu, (n(0.25 + e, 0.5) - n(0.25 - e, 0.5)) / (2 * e), 1e-4f);
    expect_near(si.dndv, (n(0.25, 0.5 + e) - n(0.25, 0.5 - e)) / (2 * e), 1e-4f);
    // Vertex uvs scaled by (2, 4) and swapped: ∂p/∂s, ∂p/∂t follow the uvs.
    m.uvs = {{0, 0}, {0, 4}, {2, 0}, {2, 4}}; // s = 2v, t = 4u
    m.parametrise(si);
    EXPECT_NEAR(si.uv.x, 1.0f, 1e-6f);
    EXPECT_NEAR(si.uv.y, 1.0f, 1e-6f);
    expect_near(si.dpdu, Vec3(0, 0.5f, 0.125f), 1e-6f);  // ∂p/∂s = ∂p/∂v / 2
    expect_near(si.dpdv, Vec3(0.25f, 0, 0.125f), 1e-6f); // ∂p/∂t = ∂p/∂u / 4
}

TEST(BilinearPatch, AreaByGaussLegendreMatchesAMidpointRuleAndMonteCarlo) {
    const BilinearPatchMesh m = saddle();
    // ∫∫ √(1 + u² + v²) over the unit square, by a 2000² midpoint rule (error ~1e-8).
    const int n = 2000;
    double midpoint = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double u = (i + 0.5) / n, v = (j + 0.5) / n;
            midpoint += std::sqrt(1 + u * u + v * v);
        }
    midpoint /= double(n) * n;
    EXPECT_NEAR(m.patch_area(0), midpoint, 1e-7 * midpoint);
    // Monte Carlo through the light's own sampler: E[1/p_A] = A.
    const BilinearPatch patch(std::make_shared<const BilinearPatchMesh>(m), 0);
    EXPECT_NEAR(patch.area(), midpoint, 1e-6 * midpoint);
    Pcg32 rng(17, 1);
    double sum = 0, sum2 = 0;
    const int k = 200000;
    for (int i = 0; i < k; ++i) {
        const ShapeSample s = patch.sample_area({rng.next_float(), rng.next_float()});
        const double x = 1 / double(s.pdf);
        sum += x;
        sum2 += x * x;
    }
    const double mean = sum / k, stderr_ = std::sqrt((sum2 / k - mean * mean) / k);
    EXPECT_NEAR(mean, midpoint, 4 * stderr_ + 1e-12);
    // A planar parallelogram's area is exact, and it is two triangles.
    BilinearPatchMesh flat;
    flat.positions = {{0, 0, 0}, {2, 0, 0}, {0.5f, 1, 0}, {2.5f, 1, 0}};
    flat.indices = {0, 1, 2, 3};
    EXPECT_NEAR(flat.patch_area(0), 2.0, 1e-12);
    EXPECT_TRUE(flat.is_parallelogram(0));
    EXPECT_FALSE(m.is_parallelogram(0));
    flat.uvs = {{0, 0}, {1, 0}, {0, 1}, {2, 2}}; // uvs that are not affine
    EXPECT_FALSE(flat.is_parallelogram(0));
}

TEST(BilinearPatch, UvOfAPointInvertsThePatch) {
    const BilinearPatchMesh m = saddle();
    Pcg32 rng(8, 1);
    for (int i = 0; i < 1000; ++i) {
        const Vec2 uv(rng.next_float(), rng.next_float());
        Vec3 err;
        const Vec2 back = m.uv_of(0, m.point(0, uv, err));
        EXPECT_NEAR(back.x, uv.x, 1e-5f);
        EXPECT_NEAR(back.y, uv.y, 1e-5f);
    }
}

TEST(BilinearPatch, EmbreeFindsItAsUserGeometryWithItsUv) {
    EmbreeScene scene;
    const unsigned id = scene.add_patches(std::make_shared<const BilinearPatchMesh>(saddle()));
    scene.commit();
    const auto hit = scene.intersect(Ray{{0.3f, 0.7f, 5}, {0, 0, -1}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->geometry_id, id);
    EXPECT_EQ(hit->primitive_id, 0u);
    EXPECT_NEAR(hit->t, 5 - 0.21f, 1e-6f);
    EXPECT_NEAR(hit->u, 0.3f, 1e-6f);
    EXPECT_NEAR(hit->v, 0.7f, 1e-6f);
    EXPECT_FALSE(scene.intersect(Ray{{1.3f, 0.7f, 5}, {0, 0, -1}}));
    EXPECT_TRUE(scene.occluded(Ray{{0.3f, 0.7f, 5}, {0, 0, -1}}));
    EXPECT_FALSE(scene.occluded(Ray{{0.3f, 0.7f, 5}, {0, 0, -1}, 0, 4}));
}

TEST(BilinearPatch, BadMeshesAreErrors) {
    BilinearPatchMesh m = saddle();
    m.indices.push_back(0);
    EXPECT_THROW(m.validate(), Error);
    m = saddle();
    m.indices[3] = 9;
    EXPECT_THROW(m.validate(), Error);
    m = saddle();
    m.normals = {{0, 0, 1}};
    EXPECT_THROW(m.validate(), Error);
    EXPECT_THROW(BilinearPatch(std::make_shared<const BilinearPatchMesh>(saddle()), 1), Error);
}

} // namespace
} // namespace lumis
