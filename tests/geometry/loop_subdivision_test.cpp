// Loop subdivision (geometry/loop_subdivision.h): the counts and the topology of the refined mesh,
// each mask against values worked out by hand (β at valence 3 and 6, the odd 3/8–1/8 rule, the
// boundary rules, γ, the normal's tangent masks at every boundary valence), the invariants any
// correct scheme has (affine invariance, planar meshes stay planar, a flat regular grid stays
// put, convex hull, smoothness), the orientation of the normals, the errors, and pbrt's killeroo.
// Deterministic: no random numbers (the irregular meshes are fixed formulas).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "lumis/geometry/loop_subdivision.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

struct Input {
    std::vector<Vec3> positions;
    std::vector<uint32_t> indices;
};

void expect_near(Vec3 a, Vec3 b, float tol, const std::string& what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

Vec3 face_normal(const std::vector<Vec3>& p, const std::vector<uint32_t>& idx, size_t t) {
    const Vec3 a = p[idx[3 * t]], b = p[idx[3 * t + 1]], c = p[idx[3 * t + 2]];
    return cross(b - a, c - a);
}

// The unit tetrahedron, wound counter-clockwise seen from outside. Every vertex has valence 3.
Input tetrahedron() {
    return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}};
}

// Turns every triangle of a convex mesh to face away from its centre.
Input outward(Input m) {
    Vec3 centre;
    for (Vec3 p : m.positions) centre += p / float(m.positions.size());
    for (size_t t = 0; t < m.indices.size() / 3; ++t)
        if (dot(face_normal(m.positions, m.indices, t), m.positions[m.indices[3 * t]] - centre) < 0)
            std::swap(m.indices[3 * t + 1], m.indices[3 * t + 2]);
    return m;
}

// The 12 vertices (0, ±1, ±φ) and their cyclic permutations; the 20 faces are the triples at
// mutual distance 2. Valence 5 everywhere.
Input icosahedron() {
    const float phi = (1 + std::sqrt(5.0f)) / 2;
    Input m;
    for (float s : {-1.0f, 1.0f})
        for (float t : {-phi, phi}) {
            m.positions.push_back({0, s, t});
            m.positions.push_back({s, t, 0});
            m.positions.push_back({t, 0, s});
        }
    const auto adjacent = [&](uint32_t i, uint32_t j) {
        return std::abs(distance(m.positions[i], m.positions[j]) - 2) < 1e-4f;
    };
    for (uint32_t i = 0; i < 12; ++i)
        for (uint32_t j = i + 1; j < 12; ++j)
            for (uint32_t k = j + 1; k < 12; ++k)
                if (adjacent(i, j) && adjacent(j, k) && adjacent(i, k))
                    m.indices.insert(m.indices.end(), {i, j, k});
    return outward(m);
}

// The cube as 12 triangles (valences 4 and 5).
Input cube() {
    Input m;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back({float(i & 1), float(i >> 1 & 1), float(i >> 2)});
    m.indices = {0, 1, 3, 0, 3, 2, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 3, 7, 1, 7, 5};
    return outward(m);
}

// A (cols + 1) × (rows + 1) grid over [0, cols] × [0, rows], each square split along the same
// diagonal (so interior vertices have valence 6), wound counter-clockwise seen from +z, lifted
// by `height`.
template <class Height>
Input grid(int cols, int rows, Height height) {
    Input m;
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= cols; ++i) m.positions.push_back({float(i), float(j), height(i, j)});
    const auto at = [&](int i, int j) { return uint32_t(j * (cols + 1) + i); };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i)
            m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                               at(i + 1, j + 1), at(i, j + 1)});
    return m;
}

// Centre vertex 0 and a ring 1 … n around it, counter-clockwise seen from +z: a closed fan
// (interior centre of valence n) or an open one (boundary centre of valence n, n − 1 triangles).
Input fan(const std::vector<Vec3>& ring, Vec3 centre, bool closed) {
    Input m{{centre}, {}};
    m.positions.insert(m.positions.end(), ring.begin(), ring.end());
    const uint32_t n = uint32_t(ring.size());
    for (uint32_t i = 1; i < (closed ? n + 1 : n); ++i)
        m.indices.insert(m.indices.end(), {0, i, i % n + 1});
    return m;
}

// A bumpy, irregular ring: radius, angle and height vary from vertex to vertex.
std::vector<Vec3> bumpy_ring(int n, float span) {
    std::vector<Vec3> ring;
    for (int i = 0; i < n; ++i) {
        const float a = span * (float(i) + 0.2f * std::sin(3.0f * float(i))) / float(n - 1);
        const float r = 1 + 0.3f * std::cos(5.0f * float(i));
        ring.push_back({r * std::cos(a), r * std::sin(a), 0.4f * std::sin(2.0f * float(i) + 1)});
    }
    return ring;
}

// Every edge of the output has one or two triangles, two only if they traverse it in opposite
// directions; returns the number of boundary edges.
size_t check_manifold(const TriangleMesh& m) {
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t h = 0; h < m.indices.size(); ++h) {
        const uint32_t a = m.indices[h], b = m.indices[h - h % 3 + (h + 1) % 3];
        EXPECT_LT(a, m.positions.size());
        EXPECT_EQ(++directed[std::make_pair(a, b)], 1)
            << "edge " << a << "-" << b << " twice the same way";
    }
    size_t boundary = 0;
    for (const auto& [e, count] : directed)
        if (!directed.count({e.second, e.first})) ++boundary;
    return boundary;
}

size_t edge_count(const Input& m) {
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t h = 0; h < m.indices.size(); ++h) {
        const uint32_t a = m.indices[h], b = m.indices[h - h % 3 + (h + 1) % 3];
        ++edges[{std::min(a, b), std::max(a, b)}];
    }
    return edges.size();
}

// Every vertex normal is on the side its triangles' winding faces.
void expect_normals_follow_winding(const TriangleMesh& m, float min_cos) {
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const Vec3 n = normalize(face_normal(m.positions, m.indices, t));
        for (int k = 0; k < 3; ++k)
            ASSERT_GT(dot(m.normals[m.indices[3 * t + k]], n), min_cos) << "triangle " << t;
    }
}

TEST(LoopSubdivision, CountsAndTopologyOnAClosedMesh) {
    const Input ico = icosahedron();
    ASSERT_EQ(ico.indices.size(), 60u);
    const size_t v = ico.positions.size(), e = edge_count(ico), f = ico.indices.size() / 3;
    const TriangleMesh one = loop_subdivide(ico.positions, ico.indices, 1);
    EXPECT_EQ(one.triangle_count(), 4 * f);
    EXPECT_EQ(one.positions.size(), v + e);
    EXPECT_EQ(one.normals.size(), v + e);
    EXPECT_EQ(check_manifold(one), 0u);
    const TriangleMesh three = loop_subdivide(ico.positions, ico.indices, 3);
    EXPECT_EQ(three.triangle_count(), 64 * f);
    // Euler: V − E + F = 2 on a sphere, and E = 3F/2.
    EXPECT_EQ(three.positions.size(), 2 + three.triangle_count() / 2);
    EXPECT_EQ(check_manifold(three), 0u);
    const TriangleMesh zero = loop_subdivide(ico.positions, ico.indices, 0);
    EXPECT_EQ(zero.indices, ico.indices);
}

// The fast path (children's twins written from their parents') equals rebuilding the
// connectivity from scratch at every level, bit for bit, on an open irregular mesh.
TEST(LoopSubdivision, SubdivideIsRefineRepeatedThenLimit) {
    const Input m = grid(3, 2, [](int i, int j) { return 0.3f * std::sin(float(i * 3 + j)); });
    const TriangleMesh once = loop_refine(m.positions, m.indices);
    const TriangleMesh twice = loop_refine(once.positions, once.indices);
    const TriangleMesh limit = loop_limit(twice.positions, twice.indices);
    const TriangleMesh fast = loop_subdivide(m.positions, m.indices, 2);
    EXPECT_EQ(fast.indices, limit.indices);
    EXPECT_EQ(fast.positions, limit.positions);
    EXPECT_EQ(fast.normals, limit.normals);
}

// Triangle (v0, v1, v2) becomes (v0, m0, m2), (m0, v1, m1), (m2, m1, v2), (m0, m1, m2), with m_j
// the vertex of edge v_j v_{j+1}, numbered V + (order in which the edges first appear).
TEST(LoopSubdivision, ChildTrianglesAndNumbering) {
    const Input t = tetrahedron();
    const TriangleMesh r = loop_refine(t.positions, t.indices);
    // Triangle 0 is (0, 2, 1): its edges 0-2, 2-1, 1-0 are edges 0, 1, 2, vertices 4, 5, 6.
    const std::vector<uint32_t> first(r.indices.begin(), r.indices.begin() + 12);
    EXPECT_EQ(first, (std::vector<uint32_t>{0, 4, 6, 4, 2, 5, 6, 5, 1, 4, 5, 6}));
    EXPECT_EQ(r.positions.size(), 4u + 6u);
    EXPECT_TRUE(r.normals.empty());
}

// Valence 3: β = 3/16, so v' = 7/16 v + 3/16 Σ; odd: 3/8 (a + b) + 1/8 (c + d).
TEST(LoopSubdivision, EvenAndOddRulesAtValenceThreeByHand) {
    const Input t = tetrahedron();
    const TriangleMesh r = loop_refine(t.positions, t.indices);
    expect_near(r.positions[0], {3 / 16.0f, 3 / 16.0f, 3 / 16.0f}, 1e-6f, "even v0");
    expect_near(r.positions[1], {7 / 16.0f, 3 / 16.0f, 3 / 16.0f}, 1e-6f, "even v1");
    expect_near(r.positions[3], {3 / 16.0f, 3 / 16.0f, 7 / 16.0f}, 1e-6f, "even v3");
    expect_near(r.positions[4], {1 / 8.0f, 3 / 8.0f, 1 / 8.0f}, 1e-6f, "odd 0-2");
    expect_near(r.positions[5], {3 / 8.0f, 3 / 8.0f, 1 / 8.0f}, 1e-6f, "odd 2-1");
    expect_near(r.positions[6], {3 / 8.0f, 1 / 8.0f, 1 / 8.0f}, 1e-6f, "odd 1-0");
}

// A regular hexagon with its centre lifted to z = 1: the centre has valence 6 (β = 1/16, v' =
// 10/16 v + 1/16 Σ), the hexagon's corners are boundary vertices (3/4 v + 1/8 of the two
// boundary neighbours, the centre plays no part), its sides boundary edges (midpoints).
TEST(LoopSubdivision, ValenceSixAndBoundaryRulesByHand) {
    std::vector<Vec3> hexagon;
    for (int i = 0; i < 6; ++i)
        hexagon.push_back({std::cos(kPi / 3 * float(i)), std::sin(kPi / 3 * float(i)), 0});
    const Input m = fan(hexagon, {0, 0, 1}, true);
    const TriangleMesh r = loop_refine(m.positions, m.indices);
    expect_near(r.positions[0], {0, 0, 10 / 16.0f}, 1e-6f, "centre");
    expect_near(r.positions[1], {0.875f, 0, 0}, 1e-6f, "boundary even vertex");
    // Triangle 0 is (0, 1, 2): edge 0-1 is edge 0 (vertex 7), edge 1-2 is edge 1 (vertex 8).
    expect_near(r.positions[7], {0.5f, 0, 0.375f}, 1e-6f, "interior odd vertex");
    expect_near(r.positions[8], {0.75f, std::sqrt(3.0f) / 4, 0}, 1e-6f, "boundary odd vertex");
}

// Limit masks: γ = 1/5 at valence 3 (v∞ = 2/5 v + 1/5 Σ), 1/(2n) at n ≠ 3 (v∞ = 1/2 v + 1/(2n)
// Σ), and 3/5 v + 1/5 (boundary neighbours) on the boundary.
TEST(LoopSubdivision, LimitMasksByHand) {
    const Input t = tetrahedron();
    const TriangleMesh lt = loop_limit(t.positions, t.indices);
    expect_near(lt.positions[0], {0.2f, 0.2f, 0.2f}, 1e-6f, "valence 3");
    expect_near(lt.positions[1], {0.4f, 0.2f, 0.2f}, 1e-6f, "valence 3");

    std::vector<Vec3> hexagon;
    for (int i = 0; i < 6; ++i)
        hexagon.push_back({std::cos(kPi / 3 * float(i)), std::sin(kPi / 3 * float(i)), 0});
    const Input h = fan(hexagon, {0, 0, 1}, true);
    const TriangleMesh lh = loop_limit(h.positions, h.indices);
    expect_near(lh.positions[0], {0, 0, 0.5f}, 1e-6f, "valence 6");
    expect_near(lh.positions[1], {0.8f, 0, 0}, 1e-6f, "boundary");

    // An octahedron with an uneven equator: the top has valence 4, γ = 1/8.
    const Input o =
        outward({{{0, 0, 1}, {1, 0, 0}, {0, 2, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}},
                 {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1, 5, 1, 2, 5, 2, 3, 5, 3, 4, 5, 4, 1}});
    const TriangleMesh lo = loop_limit(o.positions, o.indices);
    expect_near(lo.positions[0], {0, 0.125f, 0.5f}, 1e-6f, "valence 4");
}

// The normal's tangent masks, applied (as pbrt does) to the limit positions of the ring: on the
// boundary, S = r_{n−1} − r_0 and the across tangent T of each valence (PBRT 3rd ed. sec.
// 3.8.3), n ∝ T × S; inside, S = Σ cos(2πi/n) r_i, T = Σ sin(2πi/n) r_i, n ∝ S × T.
Vec3 boundary_across(Vec3 p, const std::vector<Vec3>& r) {
    switch (r.size()) {
    case 2:
        return r[0] + r[1] - 2 * p;
    case 3:
        return r[1] - p;
    case 4:
        return 2 * (r[1] + r[2]) - r[0] - r[3] - 2 * p;
    default: {
        const size_t n = r.size();
        const double theta = M_PI / double(n - 1);
        Vec3 t = -float(std::sin(theta)) * (r[0] + r[n - 1]);
        for (size_t k = 1; k + 1 < n; ++k)
            t -= float((2 * std::cos(theta) - 2) * std::sin(double(k) * theta)) * r[k];
        return t;
    }
    }
}

TEST(LoopSubdivision, NormalMasksByHandAtEveryBoundaryValence) {
    for (int n = 2; n <= 7; ++n) {
        const Input m = fan(bumpy_ring(n, 0.9f * kPi), {0.1f, 0.2f, 0.3f}, false);
        const TriangleMesh l = loop_limit(m.positions, m.indices);
        const std::vector<Vec3> ring(l.positions.begin() + 1, l.positions.end());
        const Vec3 expected =
            normalize(cross(boundary_across(l.positions[0], ring), ring.back() - ring.front()));
        expect_near(l.normals[0], expected, 2e-5f, "boundary valence " + std::to_string(n));
    }
}

TEST(LoopSubdivision, NormalMasksByHandInside) {
    for (int n : {3, 5, 7}) {
        const Input m =
            fan(bumpy_ring(n, 2 * kPi * float(n - 1) / float(n)), {0.1f, 0.2f, 0.3f}, true);
        const TriangleMesh l = loop_limit(m.positions, m.indices);
        Vec3 s, t;
        for (int i = 0; i < n; ++i) {
            const double phi = 2 * M_PI * i / n;
            s += float(std::cos(phi)) * l.positions[1 + i];
            t += float(std::sin(phi)) * l.positions[1 + i];
        }
        expect_near(l.normals[0], normalize(cross(s, t)), 2e-5f,
                    "interior valence " + std::to_string(n));
    }
}

// subdivide(A·mesh) = A·subdivide(mesh) for an affine A (every mask's weights sum to 1), and the
// normals turn as normals do, with the cofactor matrix of A's linear part.
TEST(LoopSubdivision, AffineInvariance) {
    const Vec3 c1(1.2f, 0.1f, -0.2f), c2(0.3f, 0.9f, 0.2f), c3(-0.1f, 0.4f, 1.1f), shift(3, -2, 5);
    ASSERT_GT(dot(c1, cross(c2, c3)), 0);
    const auto apply = [&](Vec3 p) { return p.x * c1 + p.y * c2 + p.z * c3 + shift; };
    const auto apply_normal = [&](Vec3 n) {
        return normalize(n.x * cross(c2, c3) + n.y * cross(c3, c1) + n.z * cross(c1, c2));
    };
    for (const Input& m : {cube(), fan(bumpy_ring(6, 2.5f), {0, 0, 0.5f}, false),
                           grid(3, 3, [](int i, int j) { return 0.2f * float(i * j % 3); })}) {
        Input moved = m;
        for (Vec3& p : moved.positions) p = apply(p);
        const TriangleMesh a = loop_subdivide(m.positions, m.indices, 2);
        const TriangleMesh b = loop_subdivide(moved.positions, moved.indices, 2);
        ASSERT_EQ(a.indices, b.indices);
        for (size_t v = 0; v < a.positions.size(); ++v) {
            expect_near(b.positions[v], apply(a.positions[v]), 2e-5f, "position");
            expect_near(b.normals[v], apply_normal(a.normals[v]), 2e-4f, "normal");
        }
    }
}

// A planar mesh stays in its plane, and every normal, boundary ones included (valences 2 to 6
// on the boundary: grid corners, sides and a half fan), is the plane's normal on the winding's
// side.
TEST(LoopSubdivision, PlanarMeshStaysInItsPlane) {
    const auto plane = [](float x, float y) { return 0.5f * x + 0.2f * y + 1; };
    const Vec3 normal = normalize({-0.5f, -0.2f, 1});
    Input jittered = grid(4, 3, [](int, int) { return 0.0f; });
    for (size_t v = 0; v < jittered.positions.size(); ++v) {
        Vec3& p = jittered.positions[v];
        p.x += 0.2f * std::sin(float(7 * v)), p.y += 0.2f * std::cos(float(5 * v));
    }
    std::vector<Vec3> half_ring;
    for (int i = 0; i < 6; ++i)
        half_ring.push_back({std::cos(0.6f * float(i)), std::sin(0.6f * float(i)) + 0.1f, 0});
    for (Input m :
         {jittered, fan(half_ring, {0, 0, 0}, false), fan(half_ring, {0, 0.3f, 0}, true)}) {
        for (Vec3& p : m.positions) p.z = plane(p.x, p.y);
        for (int levels : {0, 2}) {
            const TriangleMesh s = loop_subdivide(m.positions, m.indices, levels);
            for (size_t v = 0; v < s.positions.size(); ++v) {
                EXPECT_NEAR(s.positions[v].z, plane(s.positions[v].x, s.positions[v].y), 2e-6f);
                expect_near(s.normals[v], normal, 2e-5f, "plane normal");
            }
        }
    }
}

// On a flat regular grid every interior vertex's ring is centrally symmetric, so the even rule
// and the limit mask leave it where it is.
TEST(LoopSubdivision, RegularInteriorVertexOfAFlatGridStaysPut) {
    const Input g = grid(4, 4, [](int, int) { return 0.0f; });
    const TriangleMesh s = loop_subdivide(g.positions, g.indices, 1);
    for (int j = 1; j < 4; ++j)
        for (int i = 1; i < 4; ++i) {
            const uint32_t v = uint32_t(j * 5 + i);
            expect_near(s.positions[v], g.positions[v], 1e-6f, "interior grid vertex");
            expect_near(s.normals[v], {0, 0, 1}, 1e-6f, "interior grid normal");
        }
    const TriangleMesh s2 = loop_subdivide(g.positions, g.indices, 2);
    expect_near(s2.positions[12], g.positions[12], 1e-6f, "centre after two levels");
}

// The limit surface of a closed convex mesh lies strictly inside its control hull, is smooth
// (normals of neighbouring vertices differ little once refined), and its normals point outward.
// The largest angle between the normals of two neighbouring vertices.
float largest_normal_turn(const TriangleMesh& s) {
    float min_cos = 1;
    for (size_t h = 0; h < s.indices.size(); ++h)
        min_cos = std::min(
            min_cos, dot(s.normals[s.indices[h]], s.normals[s.indices[h - h % 3 + (h + 1) % 3]]));
    return std::acos(std::min(min_cos, 1.0f));
}

// The limit surface of a closed convex mesh lies strictly inside its control hull, is smooth
// (the normal turns between neighbours by an angle that shrinks with the edges, where a crease
// would keep it; slower than h near the vertices of valence 3), and its normals point outward.
TEST(LoopSubdivision, ClosedMeshesGiveASmoothLimitInsideTheirHull) {
    for (const Input& m : {tetrahedron(), cube(), icosahedron()}) {
        const TriangleMesh s = loop_subdivide(m.positions, m.indices, 4);
        Vec3 centre;
        for (Vec3 p : m.positions) centre += p / float(m.positions.size());
        for (size_t t = 0; t < m.indices.size() / 3; ++t) {
            const Vec3 n = normalize(face_normal(m.positions, m.indices, t));
            const Vec3 a = m.positions[m.indices[3 * t]];
            for (Vec3 p : s.positions) ASSERT_LT(dot(p - a, n), -1e-3f) << "face " << t;
        }
        const float turn3 = largest_normal_turn(loop_subdivide(m.positions, m.indices, 3));
        const float turn5 = largest_normal_turn(loop_subdivide(m.positions, m.indices, 5));
        EXPECT_LT(turn5, 0.6f * turn3);
        EXPECT_LT(turn5, 0.3f);
        for (size_t v = 0; v < s.positions.size(); ++v)
            ASSERT_GT(dot(s.normals[v], s.positions[v] - centre), 0) << "vertex " << v;
        expect_normals_follow_winding(s, 0.5f);
    }
}

// Normals follow the winding, on open meshes (where the boundary masks decide) and when the
// winding is reversed.
TEST(LoopSubdivision, NormalsFollowTheWinding) {
    Input bumpy = grid(5, 4, [](int i, int j) { return 0.3f * std::sin(float(2 * i + 3 * j)); });
    for (int flip = 0; flip < 2; ++flip) {
        for (const Input& m : {bumpy, fan(bumpy_ring(7, 2.8f), {0, 0, 0.2f}, false)})
            for (int levels : {0, 1, 3}) {
                const TriangleMesh s = loop_subdivide(m.positions, m.indices, levels);
                expect_normals_follow_winding(s, levels == 3 ? 0.7f : 0.0f);
            }
        for (size_t t = 0; t < bumpy.indices.size() / 3; ++t)
            std::swap(bumpy.indices[3 * t + 1], bumpy.indices[3 * t + 2]);
    }
    Input inside = icosahedron();
    for (size_t t = 0; t < 20; ++t) std::swap(inside.indices[3 * t + 1], inside.indices[3 * t + 2]);
    const TriangleMesh s = loop_subdivide(inside.positions, inside.indices, 2);
    for (size_t v = 0; v < s.positions.size(); ++v)
        ASSERT_LT(dot(s.normals[v], s.positions[v]), 0) << "vertex " << v;
}

// Once refined, each normal is perpendicular to the limit surface: the chords to its
// neighbouring limit points leave the tangent plane at a small angle, inside and on the
// boundary. A tangent mask that depended on where the origin is, or a tangent out of the
// surface, would not be.
TEST(LoopSubdivision, NormalsArePerpendicularToTheLimitSurface) {
    Input bumpy = grid(4, 4, [](int i, int j) { return 0.4f * std::sin(float(2 * i + 3 * j)); });
    for (Vec3& p : bumpy.positions) p += Vec3(10, -20, 30);
    for (const Input& m : {bumpy, fan(bumpy_ring(7, 2.8f), {5, 5, 5.2f}, false), icosahedron()}) {
        const TriangleMesh s = loop_subdivide(m.positions, m.indices, 4);
        float worst = 0;
        for (size_t h = 0; h < s.indices.size(); ++h) {
            const uint32_t a = s.indices[h], b = s.indices[h - h % 3 + (h + 1) % 3];
            worst = std::max(
                worst, std::abs(dot(s.normals[a], normalize(s.positions[b] - s.positions[a]))));
        }
        EXPECT_LT(worst, 0.2f);
    }
}

TEST(LoopSubdivision, OpenMeshBoundaryStaysABoundary) {
    const Input g = grid(3, 2, [](int i, int j) { return 0.1f * float(i + j * j); });
    const TriangleMesh s = loop_subdivide(g.positions, g.indices, 2);
    EXPECT_EQ(check_manifold(s), 4u * 10u); // each of the 10 boundary edges splits in 4
}

void expect_error(const std::vector<Vec3>& p, const std::vector<uint32_t>& idx, int levels,
                  const std::string& says) {
    try {
        loop_subdivide(p, idx, levels);
        ADD_FAILURE() << "no error; expected one saying " << says;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
}

TEST(LoopSubdivision, ErrorsSayWhatIsWrong) {
    const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    expect_error(p, {0, 1, 2, 1, 0, 3, 0, 1, 4}, 1, "shared by 3 triangles");
    expect_error(p, {0, 1, 2, 0, 1, 3, 2, 3, 4}, 1, "not consistently oriented");
    expect_error(p, {0, 1, 2, 2, 1, 5}, 1, "index 5 of triangle 1 is out of range");
    expect_error(p, {0, 1, 2, 3}, 1, "not a multiple of 3");
    expect_error(p, {0, 1, 1, 2, 3, 4}, 1, "uses vertex 1 twice");
    expect_error(p, {0, 1, 2, 0, 1, 3}, -1, "levels must be >= 0");
    expect_error(p, {0, 1, 2, 1, 3, 2}, 0, "vertex 4 is used by no triangle");
    // Two triangles touching at vertex 0 only.
    expect_error({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}}, {0, 1, 2, 0, 3, 4}, 0,
                 "more than one fan");
    expect_error(p, {0, 1, 2}, 20, "32-bit");
    EXPECT_TRUE(loop_subdivide({}, {}, 2).positions.empty());
}

// Crudely reads the numbers of `"type name" [ … ]` from a pbrt file.
std::vector<double> pbrt_array(const std::string& text, const std::string& name) {
    const size_t at = text.find("\"" + name + "\"");
    const size_t open = text.find('[', at), close = text.find(']', open);
    std::istringstream in(text.substr(open + 1, close - open - 1));
    std::vector<double> values;
    for (double x; in >> x;) values.push_back(x);
    return values;
}

// pbrt's killeroo (open: 270 boundary edges) refines without error into a manifold mesh with
// the expected counts, its boundary intact, and normals on the side its winding faces (outward).
TEST(LoopSubdivision, Killeroo) {
    std::ifstream file(std::string(LUMIS_SHARED_DIR) +
                       "/scenes/killeroo-simple/geometry/killeroo.pbrt");
    ASSERT_TRUE(file) << "killeroo.pbrt not found";
    const std::string text((std::istreambuf_iterator<char>(file)), {});
    Input k;
    for (double i : pbrt_array(text, "integer indices")) k.indices.push_back(uint32_t(i));
    const std::vector<double> p = pbrt_array(text, "point3 P");
    for (size_t i = 0; i + 2 < p.size(); i += 3)
        k.positions.push_back({float(p[i]), float(p[i + 1]), float(p[i + 2])});
    ASSERT_EQ(k.indices.size(), 3u * 8316u);
    ASSERT_EQ(k.positions.size(), 4290u);
    const TriangleMesh s = loop_subdivide(k.positions, k.indices, 1);
    EXPECT_EQ(s.triangle_count(), 4u * 8316u);
    EXPECT_EQ(s.positions.size(), 4290u + edge_count(k));
    EXPECT_EQ(check_manifold(s), 2u * 270u);
    double volume = 0; // positive: the winding faces outward
    for (size_t t = 0; t < s.triangle_count(); ++t)
        volume += dot(s.positions[s.indices[3 * t]], face_normal(s.positions, s.indices, t));
    EXPECT_GT(volume, 0);
    size_t agree = 0;
    for (size_t t = 0; t < s.triangle_count(); ++t)
        for (int j = 0; j < 3; ++j)
            agree +=
                dot(s.normals[s.indices[3 * t + j]], face_normal(s.positions, s.indices, t)) > 0;
    EXPECT_GT(double(agree), 0.999 * 3 * double(s.triangle_count()));
}

} // namespace
} // namespace lumis
