// A hit's surface parametrisation (interaction.h) is filled on demand: Scene::parametrise gives a
// triangle its interpolated uv and the ∂p/∂u, ∂p/∂v that map uv steps to surface steps, a sphere
// its (φ/2π, θ/π) and their derivatives, and a material that asks for them gets them before it
// builds its BSDF.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/bsdfs/lambert.h"
#include "lumis/materials/material.h"
#include "lumis/scene/scene.h"

namespace lumis {
namespace {

PerspectiveCamera camera_at_origin() {
    return PerspectiveCamera(Transform::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}), 30.0f, 4, 4);
}

// A material that records the interaction it was given.
class RecordingMaterial final : public Material {
  public:
    explicit RecordingMaterial(bool wants) : wants_(wants) {}
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths&,
                     ScratchBuffer& scratch) const override {
        seen = si;
        return scratch.make<Lambert>(Spectrum(0.5f));
    }
    bool needs_parametrisation() const override { return wants_; }
    std::string describe() const override { return "recording"; }
    mutable SurfaceInteraction seen;

  private:
    bool wants_;
};

// The quad x, y ∈ [−2, 2] at z = −5 with uv (0,0) … (1,1) at its corners: u grows with x, v with
// y, so ∂p/∂u = (4, 0, 0) and ∂p/∂v = (0, 4, 0).
TEST(Parametrisation, TriangleUvAndDerivatives) {
    Scene scene(camera_at_origin());
    TriangleMesh quad = TriangleMesh::quad({-2, -2, -5}, {2, -2, -5}, {2, 2, -5}, {-2, 2, -5});
    quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    scene.add_mesh(quad, std::make_shared<Lambert>(Spectrum(0.5f)));
    scene.commit();
    for (const Vec2 xy : {Vec2(0.5f, -1), Vec2(-1.5f, 1.2f), Vec2(1, 1.9f)}) {
        auto hit = scene.intersect(Ray{{0, 0, 0}, normalize(Vec3(xy.x, xy.y, -5))});
        ASSERT_TRUE(hit.has_value());
        EXPECT_FALSE(hit->si.parametrised);
        scene.parametrise(hit->si);
        EXPECT_TRUE(hit->si.parametrised);
        EXPECT_NEAR(hit->si.uv.x, (xy.x + 2) / 4, 1e-5f);
        EXPECT_NEAR(hit->si.uv.y, (xy.y + 2) / 4, 1e-5f);
        EXPECT_NEAR(distance(hit->si.dpdu, Vec3(4, 0, 0)), 0, 1e-5f);
        EXPECT_NEAR(distance(hit->si.dpdv, Vec3(0, 4, 0)), 0, 1e-5f);
        EXPECT_EQ(hit->si.dndu, Vec3(0, 0, 0)); // no vertex normals: flat
    }
}

// A sphere of radius 2 around (0, 0, −6) hit near its pole +z: the hit has u = φ/2π and
// v = θ/π of its point around the centre, and ∂p/∂u, ∂p/∂v lie in the tangent plane.
TEST(Parametrisation, SphereUvAndDerivatives) {
    Scene scene(camera_at_origin());
    scene.add_sphere(Sphere({0, 0, -6}, 2.0f), std::make_shared<Lambert>(Spectrum(0.5f)));
    scene.commit();
    auto hit = scene.intersect(Ray{{0, 0, 0}, normalize(Vec3(0.3f, 0.2f, -4))});
    ASSERT_TRUE(hit.has_value());
    scene.parametrise(hit->si);
    const Vec3 l = hit->si.p - Vec3(0, 0, -6);
    float phi = std::atan2(l.y, l.x);
    if (phi < 0) phi += 2 * kPi;
    EXPECT_NEAR(hit->si.uv.x, phi / (2 * kPi), 1e-5f);
    EXPECT_NEAR(hit->si.uv.y, std::acos(l.z / 2) / kPi, 1e-5f);
    EXPECT_NEAR(dot(hit->si.dpdu, hit->si.ng), 0, 1e-4f);
    EXPECT_NEAR(dot(hit->si.dpdv, hit->si.ng), 0, 1e-4f);
    // ∂n/∂u = ∂p/∂u / r on a sphere.
    EXPECT_NEAR(distance(hit->si.dndu * 2.0f, hit->si.dpdu), 0, 1e-4f);
}

TEST(Parametrisation, AMaterialThatAsksGetsIt) {
    for (const bool wants : {false, true}) {
        Scene scene(camera_at_origin());
        auto material = std::make_shared<RecordingMaterial>(wants);
        TriangleMesh quad = TriangleMesh::quad({-2, -2, -5}, {2, -2, -5}, {2, 2, -5}, {-2, 2, -5});
        quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        scene.add_mesh(quad, material);
        scene.commit();
        const auto hit = scene.intersect(Ray{{0, 0, 0}, normalize(Vec3(1, 0, -5))});
        ASSERT_TRUE(hit.has_value());
        ScratchBuffer scratch;
        ASSERT_NE(scene.shade(*hit, SampledWavelengths::rgb(), scratch).bsdf, nullptr);
        EXPECT_EQ(material->seen.parametrised, wants);
        if (wants) {
            EXPECT_NEAR(material->seen.uv.x, 0.75f, 1e-5f);
        }
    }
}

} // namespace
} // namespace lumis
