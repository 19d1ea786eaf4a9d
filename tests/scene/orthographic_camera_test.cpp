// The orthographic camera (pbrt-v4's): ray origins and directions at known pixels against
// hand-computed values, its lens, its footprints, and bad parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/math/error.h"
#include "lumis/scene/camera.h"

namespace lumis {
namespace {

void expect_near(Vec3 a, Vec3 b, float tolerance = 1e-5f) {
    EXPECT_NEAR(distance(a, b), 0, tolerance)
        << "(" << a.x << ", " << a.y << ", " << a.z << ") against (" << b.x << ", " << b.y << ", "
        << b.z << ")";
}

// Looking down world -x from (5, 0, 0) with +y up: pbrt's look-at gives camera +x = up × view
// = (0, 1, 0) × (-1, 0, 0) = world +z. 100 × 100 pixels: the default window [-1, 1]².
TEST(OrthographicCamera, RaysAtKnownPixels) {
    const OrthographicCamera cam(Transform::look_at({5, 0, 0}, {0, 0, 0}, {0, 1, 0}), 100, 100);
    const auto expect_ray = [&](Vec2 raster, Vec3 origin) {
        const Ray r = cam.generate_ray(raster);
        expect_near(r.o, origin);
        expect_near(r.d, {-1, 0, 0}, 1e-6f);
    };
    expect_ray({0, 0}, {5, 1, -1}); // camera (-1, 1, 0): the top-left corner
    expect_ray({100, 0}, {5, 1, 1});
    expect_ray({0, 100}, {5, -1, -1});
    expect_ray({50, 50}, {5, 0, 0});
    expect_ray({75, 12.5f}, {5, 0.75f, 0.5f});
}

TEST(OrthographicCamera, ScreenWindowAndAspect) {
    const Transform id;
    // A wide image: [-2, 2] x [-1, 1] by default.
    const OrthographicCamera wide(id, 200, 100);
    expect_near(wide.generate_ray({0, 0}).o, {-2, 1, 0});
    expect_near(wide.generate_ray({200, 100}).o, {2, -1, 0});
    // A tall one: [-1, 1] x [-2, 2].
    expect_near(OrthographicCamera(id, 100, 200).generate_ray({0, 0}).o, {-1, 2, 0});
    // A given window, kept by with_resolution.
    CameraOptions o;
    o.screen_window = {{-1, 3, 0, 2}};
    const OrthographicCamera given(id, 100, 50, o);
    expect_near(given.generate_ray({25, 10}).o, {0, 1.6f, 0});
    expect_near(given.with_resolution(10, 10).generate_ray({2.5f, 2}).o, {0, 1.6f, 0});
    // transformed moves the rays with the camera.
    const OrthographicCamera moved = given.transformed(Transform::translate({1, 2, 3}));
    expect_near(moved.generate_ray({25, 10}).o, {1, 3.6f, 3});
    EXPECT_EQ(given.sample_dimensions(), 2u);
}

TEST(OrthographicCamera, TheLensFocusesTheLenslessRayOnThePlaneOfFocus) {
    CameraOptions o;
    o.lens_radius = 0.5f;
    o.focal_distance = 10;
    const OrthographicCamera cam(Transform(), 100, 100, o);
    EXPECT_EQ(cam.sample_dimensions(), 4u);
    // Raster (0, 0) is camera (-1, 1, 0); its point on the plane of focus is (-1, 1, 10). The
    // lens centre (u = ½, ½) is the camera's origin, (1, ½) the lens point (0.5, 0, 0).
    const Ray centre = cam.generate_ray({0, 0}, {0.5f, 0.5f});
    expect_near(centre.o, {0, 0, 0});
    expect_near(centre.d, normalize(Vec3(-1, 1, 10)), 1e-6f);
    const Ray edge = cam.generate_ray({0, 0}, {1, 0.5f});
    expect_near(edge.o, {0.5f, 0, 0});
    expect_near(edge.d, normalize(Vec3(-1.5f, 1, 10)), 1e-6f);
}

// A plane facing the camera 5 ahead: one raster step moves the ray's origin by the window's
// width over the image width, and so its hit.
TEST(OrthographicCamera, FootprintsAreOneRasterStepOfTheOrigin) {
    const Camera cam = OrthographicCamera(Transform(), 100, 50); // window [-2, 2] x [-1, 1]
    Vec3 dpdx, dpdy;
    // pbrt-v4's estimate applies the origin's step in the frame turned toward p: on the axis
    // that frame is camera space; off it, the step turns with it.
    cam.approximate_dp_dxy({0, 0, 5}, {0, 0, -1}, 0.5f, dpdx, dpdy);
    expect_near(dpdx, {0.02f, 0, 0});
    expect_near(dpdy, {0, -0.02f, 0});
    cam.approximate_dp_dxy({0.3f, -0.2f, 5}, {0, 0, -1}, 0.5f, dpdx, dpdy);
    EXPECT_NEAR(length(dpdx), 0.02f, 1e-4f);
    EXPECT_GT(std::abs(dpdx.y), 1e-4f);
    cam.ray_dp_dxy({0.3f, -0.2f, 0}, {0.3f, -0.2f, 5}, {0, 0, -1}, 0.5f, dpdx, dpdy);
    expect_near(dpdx, {0.02f, 0, 0});
    expect_near(dpdy, {0, -0.02f, 0});
    // A plane at 45°: the step along x is stretched by √2 along the plane.
    cam.ray_dp_dxy({0, 0, 0}, {0, 0, 5}, normalize(Vec3(1, 0, -1)), 1, dpdx, dpdy);
    expect_near(dpdx, {0.04f, 0, 0.04f});
}

TEST(OrthographicCamera, TheSceneCameraSaysWhichProjectionItIs) {
    const Camera ortho = OrthographicCamera(Transform(), 8, 8);
    EXPECT_NE(ortho.orthographic(), nullptr);
    EXPECT_EQ(ortho.perspective(), nullptr);
    EXPECT_EQ(ortho.describe(), "orthographic");
    const Camera persp = PerspectiveCamera(Transform(), 40, 8, 8);
    EXPECT_EQ(persp.describe(), "perspective, fov 40");
    EXPECT_EQ(ortho.with_resolution(4, 2).width(), 4);
    EXPECT_NE(ortho.with_resolution(4, 2).orthographic(), nullptr);
}

TEST(OrthographicCamera, BadParametersAreErrors) {
    const Transform id;
    EXPECT_THROW(OrthographicCamera(id, 0, 10), Error);
    CameraOptions empty;
    empty.screen_window = {{1, 1, 0, 1}};
    EXPECT_THROW(OrthographicCamera(id, 10, 10, empty), Error);
    CameraOptions lens;
    lens.lens_radius = -1;
    EXPECT_THROW(OrthographicCamera(id, 10, 10, lens), Error);
    lens.lens_radius = 1;
    lens.focal_distance = 0;
    EXPECT_THROW(OrthographicCamera(id, 10, 10, lens), Error);
}

} // namespace
} // namespace lumis
