// Embree instancing (geometry/instance.h, EmbreeScene::add_object / add_instance): hits on an
// instance report its id and the shape's id within the object; the interaction moved from the
// object's space has the copy's point, normals (by the inverse transpose, so a non-uniform scale
// keeps them perpendicular) and parametrisation; and rays spawned from an instanced surface,
// under rotations, non-uniform scales, mirrors and translations far larger than the object,
// neither hit it again (acne) nor start on its far side (leaks).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lumis/geometry/embree_scene.h"
#include "lumis/geometry/instance.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/warp.h"

namespace lumis {
namespace {

TriangleMesh unit_quad() {
    return TriangleMesh::quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
}

// What Scene does with an instanced hit: the interaction in the object's space, then moved.
SurfaceInteraction instanced_interaction(const InstanceTransform& inst, const TriangleMesh& mesh,
                                         const Ray& ray, const GeometryHit& h) {
    SurfaceInteraction si;
    mesh.interaction(h.primitive_id, h.u, h.v, inst.to_object(ray), h.t, si);
    inst.to_render(si, -normalize(ray.d));
    return si;
}

SurfaceInteraction instanced_interaction(const InstanceTransform& inst, const Sphere& sphere,
                                         const Ray& ray, const GeometryHit& h) {
    SurfaceInteraction si = sphere.interaction(inst.to_object(ray), h.t);
    inst.to_render(si, -normalize(ray.d));
    return si;
}

// Rotation about a random axis, a scale of 1/10 to 10 per axis (mirrored half the time) and a
// translation up to `reach` times the object's size in each coordinate, log-uniform from 1.
Transform random_placement(Pcg32& rng, double reach) {
    const Vec3 axis = sample_uniform_sphere({rng.next_float(), rng.next_float()});
    Vec3 s;
    for (int i = 0; i < 3; ++i) s[i] = std::pow(10.0f, 2 * rng.next_float() - 1);
    if (rng.next_float() < 0.5f) s.x = -s.x;
    Vec3 t;
    for (int i = 0; i < 3; ++i)
        t[i] = float(std::pow(reach, rng.next_float())) * (rng.next_float() < 0.5f ? -1 : 1);
    return Transform::translate(t) * Transform::rotate(360 * rng.next_float(), axis) *
           Transform::scale(s);
}

// The object-space coordinates of a render-space point, in double (exact enough to judge a
// float point's side of a surface).
std::array<double, 3> exact_object_point(const Transform& render_from_object, Vec3 p) {
    const Transform object_from_render = render_from_object.inverse();
    const auto& inv = object_from_render.matrix().m;
    std::array<double, 3> q{};
    for (int i = 0; i < 3; ++i)
        q[size_t(i)] = inv[i][0] * p.x + inv[i][1] * p.y + inv[i][2] * p.z + inv[i][3];
    return q;
}

TEST(Instance, HitsReportTheInstanceAndTheShapeWithinTheObject) {
    EmbreeScene scene;
    const unsigned floor = scene.add_mesh(
        TriangleMesh::quad({-50, -50, -1}, {50, -50, -1}, {50, 50, -1}, {-50, 50, -1}));
    const unsigned quads = scene.add_object(), balls = scene.add_object();
    scene.add_sphere(Sphere{{0, 0, 0}, 0.5f}, nullptr, balls); // id 0 within `balls`
    const unsigned quad_id = scene.add_mesh(unit_quad(), nullptr, quads);
    const unsigned a = scene.add_instance(quads, Transform::translate({0, 0, 0}));
    const unsigned b = scene.add_instance(balls, Transform::translate({5, 0, 0}));
    const unsigned c = scene.add_instance(quads, Transform::translate({10, 0, 0}) *
                                                     Transform::rotate(30, {0, 0, 1}));
    scene.commit();
    EXPECT_EQ(scene.triangle_count(), 4u); // the floor and one quad, instanced twice
    struct Case {
        float x;
        unsigned instance, geometry;
    };
    for (const Case& k : {Case{0.3f, a, quad_id}, Case{5, b, 0}, Case{10.2f, c, quad_id}}) {
        const auto h = scene.intersect(Ray{{k.x, 0.1f, 5}, {0, 0, -1}});
        ASSERT_TRUE(h) << k.x;
        EXPECT_EQ(h->instance_id, k.instance) << k.x;
        EXPECT_EQ(h->geometry_id, k.geometry) << k.x;
    }
    const auto h = scene.intersect(Ray{{20, 0, 5}, {0, 0, -1}});
    ASSERT_TRUE(h);
    EXPECT_EQ(h->instance_id, kNoInstance);
    EXPECT_EQ(h->geometry_id, floor);
    EXPECT_THROW(scene.add_instance(7, Transform()), Error);
    EXPECT_THROW(scene.add_mesh(unit_quad(), nullptr, 7), Error);
}

// A triangle with vertex normals that are not its face normal, placed by a rotation and the
// scale (1, 4, 1/4): the instanced interaction is the one of the mesh transformed (the copy) to
// float rounding, and its geometric and shading normals are perpendicular to the transformed
// tangents, which the forward transform of a normal would not be.
TEST(Instance, InteractionIsTheCopysWithNormalsByTheInverseTranspose) {
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0.2f}, {0.1f, 1, 0.5f}};
    mesh.indices = {0, 1, 2};
    mesh.normals = {normalize(Vec3(0.3f, 0, 1)), normalize(Vec3(0, 0.4f, 1)),
                    normalize(Vec3(-0.2f, -0.1f, 1))};
    const Transform m = Transform::translate({2, -1, 3}) * Transform::rotate(40, {1, 2, 3}) *
                        Transform::scale({1, 4, 0.25f});
    const InstanceTransform inst(m);
    EmbreeScene scene;
    const unsigned object = scene.add_object();
    scene.add_mesh(mesh, nullptr, object);
    scene.add_instance(object, m);
    scene.commit();
    const TriangleMesh copy = mesh.transformed(m);
    const Vec3 e1 = m.vector(mesh.positions[1] - mesh.positions[0]),
               e2 = m.vector(mesh.positions[2] - mesh.positions[0]);
    Pcg32 rng(3, 4);
    for (int i = 0; i < 200; ++i) {
        const float b1 = 0.9f * rng.next_float(), b2 = (0.9f - b1) * rng.next_float();
        const Vec3 target =
            copy.positions[0] * (1 - b1 - b2) + copy.positions[1] * b1 + copy.positions[2] * b2;
        const Vec3 o = target + Vec3(0.5f, -2, 3);
        const Ray ray{o, normalize(target - o)};
        const auto h = scene.intersect(ray);
        ASSERT_TRUE(h);
        const SurfaceInteraction si = instanced_interaction(inst, mesh, ray, *h);
        SurfaceInteraction expected;
        copy.interaction(0, h->u, h->v, ray, h->t, expected);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(si.p[k], expected.p[k], 1e-5f) << i;
        EXPECT_GT(dot(si.ng, expected.ng), 1 - 1e-6f) << i;
        EXPECT_GT(dot(si.ns, expected.ns), 1 - 1e-6f) << i;
        EXPECT_NEAR(dot(si.ng, normalize(e1)), 0, 1e-5f);
        EXPECT_NEAR(dot(si.ng, normalize(e2)), 0, 1e-5f);
        // The bound covers the copy's own point (both are roundings of the same exact one).
        for (int k = 0; k < 3; ++k)
            EXPECT_LE(std::abs(si.p[k] - expected.p[k]), si.p_error[k] + expected.p_error[k]);
        // The parametrisation moves with it: ∂p/∂u and ∂p/∂v are the copy's.
        SurfaceInteraction local = si, copy_si = expected;
        inst.to_object(local);
        mesh.parametrise(local);
        SurfaceInteraction moved = si;
        inst.parametrisation_to_render(local, moved);
        copy.parametrise(copy_si);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(moved.dpdu[k], copy_si.dpdu[k], 1e-5f);
            EXPECT_NEAR(moved.dpdv[k], copy_si.dpdv[k], 1e-5f);
        }
        EXPECT_NEAR(moved.uv.x, copy_si.uv.x, 1e-6f);
        EXPECT_NEAR(moved.uv.y, copy_si.uv.y, 1e-6f);
    }
}

// A unit sphere under a non-uniform scale is an ellipsoid, exactly (Embree intersects the sphere
// in the object's space): its normal at p is the gradient M⁻ᵀ M⁻¹ (p − t), normalised.
TEST(Instance, InstancedSphereUnderANonUniformScaleIsAnExactEllipsoid) {
    const Transform m = Transform::translate({0, 0, 10}) * Transform::rotate(25, {0, 1, 1}) *
                        Transform::scale({3, 1, 0.5f});
    const InstanceTransform inst(m);
    const Sphere sphere{{0, 0, 0}, 1};
    EmbreeScene scene;
    const unsigned object = scene.add_object();
    scene.add_sphere(sphere, nullptr, object);
    scene.add_instance(object, m);
    scene.commit();
    Pcg32 rng(5, 6);
    int hits = 0;
    for (int i = 0; i < 300; ++i) {
        const Ray ray{{4 * rng.next_float() - 2, 4 * rng.next_float() - 2, 0}, {0, 0, 1}};
        const auto h = scene.intersect(ray);
        if (!h) continue;
        ++hits;
        const SurfaceInteraction si = instanced_interaction(inst, sphere, ray, *h);
        const auto q = exact_object_point(m, si.p);
        EXPECT_NEAR(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]), 1, 1e-5);
        const Vec3 q_object{float(q[0]), float(q[1]), float(q[2])};
        const Vec3 gradient = normalize(m.normal(q_object));
        EXPECT_GT(dot(si.ng, gradient), 1 - 1e-6f) << i;
        EXPECT_LT(dot(si.ng, ray.d), 0) << i; // outward, toward the ray
    }
    EXPECT_GT(hits, 50);
}

// Spawned rays from instanced surfaces. For each of 300 random placements (translations up to
// 10³ object sizes, where Embree's move of the ray into the object rounds far more than the hit
// point does), hits from rays toward the surface, and from each a spawned ray in four uniform
// directions: it must not hit the object again (the quad: nothing; the sphere: only its far
// side when it goes inward), and its origin, judged in double in the object's space, must lie
// on the side it leaves to.
// (Measured: with no roundings for Embree's move (kEmbreeRoundings = 0 in instance.cpp) 91 of the
// 48000 spawned rays hit their surface again; with 1, none. At 10⁴ object sizes and scales of
// 1/10 the error box is a fair part of the object, which then no offset can leave correctly.)
TEST(Instance, SpawnedRaysNeitherReHitNorLeak) {
    Pcg32 rng(7, 8);
    const TriangleMesh quad = unit_quad();
    const Sphere sphere{{0, 0, 0}, 1};
    int acne = 0, leaks = 0, tested = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const Transform m = random_placement(rng, 1e3);
        const InstanceTransform inst(m);
        const bool on_sphere = trial % 2 == 1;
        EmbreeScene scene;
        const unsigned object = scene.add_object();
        if (on_sphere)
            scene.add_sphere(sphere, nullptr, object);
        else
            scene.add_mesh(quad, nullptr, object);
        scene.add_instance(object, m);
        scene.commit();
        for (int i = 0; i < 40; ++i) {
            // From a point 1 to 3 object sizes out toward a point of the surface.
            const Vec3 dir_object = sample_uniform_sphere({rng.next_float(), rng.next_float()});
            Vec3 on;
            if (on_sphere)
                on = dir_object;
            else
                on = Vec3(1.8f * rng.next_float() - 0.9f, 1.8f * rng.next_float() - 0.9f, 0);
            const Vec3 from = on + dir_object * (1 + 2 * rng.next_float()) +
                              (on_sphere ? dir_object : Vec3(0, 0, dir_object.z > 0 ? 1.f : -1.f));
            const Vec3 o = m.point(from), target = m.point(on);
            const Ray ray{o, target - o};
            const auto h = scene.intersect(ray);
            if (!h) continue;
            const SurfaceInteraction si = on_sphere ? instanced_interaction(inst, sphere, ray, *h)
                                                    : instanced_interaction(inst, quad, ray, *h);
            for (int k = 0; k < 4; ++k) {
                const Vec3 d = sample_uniform_sphere({rng.next_float(), rng.next_float()});
                const Ray spawned = si.spawn_ray(d);
                const bool outward = dot(d, si.ng) > 0;
                ++tested;
                const auto again = scene.intersect(spawned);
                const auto q = exact_object_point(m, spawned.o);
                if (on_sphere) {
                    const double r = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
                    leaks += outward ? !(r > 1) : !(r < 1);
                    if (outward) {
                        acne += bool(again);
                        continue;
                    }
                    // Going inward, the first hit is the far side: t solves |q + t d_q| = 1
                    // (its larger root, in double), skipped where the chord is too short to
                    // tell it from the near side (a grazing direction).
                    const Vec3 dq = m.inverse().vector(d);
                    const double a = dot(dq, dq), b = q[0] * dq.x + q[1] * dq.y + q[2] * dq.z,
                                 c = r * r - 1;
                    const double t_far = (-b + std::sqrt(std::max(0.0, b * b - a * c))) / a;
                    if (t_far * std::sqrt(a) < 0.05) continue;
                    acne += !again || again->t < 0.5 * t_far;
                } else {
                    const auto inv = m.inverse();
                    const double dz = inv.matrix().m[2][0] * d.x + inv.matrix().m[2][1] * d.y +
                                      inv.matrix().m[2][2] * d.z;
                    leaks += !(q[2] * dz > 0);
                    acne += bool(again);
                }
            }
        }
    }
    EXPECT_GT(tested, 30000);
    EXPECT_EQ(acne, 0) << "of " << tested;
    EXPECT_EQ(leaks, 0) << "of " << tested;
}

} // namespace
} // namespace lumis
