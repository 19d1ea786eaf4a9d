// The perspective camera: the field of view spans the smaller axis, the centre ray looks at
// the target, raster x grows to the right and y downward.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/math/error.h"
#include "lumis/scene/camera.h"

namespace lumis {
namespace {

float angle_between(Vec3 a, Vec3 b) { return std::acos(std::clamp(dot(a, b), -1.0f, 1.0f)); }

TEST(PerspectiveCamera, CentreRayLooksAtTheTarget) {
    const Vec3 eye(1, 2, 3), target(-2, 0, 7);
    const PerspectiveCamera cam(Transform::look_at(eye, target, {0, 1, 0}), 40, 64, 48);
    const Ray r = cam.generate_ray({32, 24});
    EXPECT_NEAR(distance(r.o, eye), 0, 1e-5);
    EXPECT_NEAR(angle_between(r.d, normalize(target - eye)), 0, 1e-5);
    EXPECT_NEAR(length(r.d), 1, 1e-6);
}

TEST(PerspectiveCamera, FieldOfViewSpansTheSmallerAxis) {
    const float fov = 30;
    const auto view = Transform::look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0});
    const float half = 0.5f * fov * kPi / 180;
    // Landscape: height is the smaller axis, so the top edge centre is fov/2 from the axis.
    const PerspectiveCamera wide(view, fov, 200, 100);
    EXPECT_NEAR(angle_between(wide.generate_ray({100, 0}).d, {0, 0, 1}), half, 1e-5);
    EXPECT_NEAR(angle_between(wide.generate_ray({100, 100}).d, {0, 0, 1}), half, 1e-5);
    // The wider axis extends twice as far on the z = 1 plane.
    const Ray right = wide.generate_ray({200, 50});
    EXPECT_NEAR(right.d.x / right.d.z, 2 * std::tan(half), 1e-5);
    // Portrait: width is the smaller axis.
    const PerspectiveCamera tall(view, fov, 100, 200);
    EXPECT_NEAR(angle_between(tall.generate_ray({0, 100}).d, {0, 0, 1}), half, 1e-5);
}

TEST(PerspectiveCamera, RasterAxesAreRightAndDown) {
    // pbrt's look-at: camera +x = up × view direction; looking down +z with +y up that is +x.
    const PerspectiveCamera cam(Transform::look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0}), 45, 64, 64);
    const Ray top_left = cam.generate_ray({0, 0});
    EXPECT_GT(top_left.d.y, 0); // row 0 is the top of the image
    EXPECT_GT(cam.generate_ray({64, 32}).d.x, 0);
    EXPECT_LT(cam.generate_ray({0, 32}).d.x, 0);
}

TEST(PerspectiveCamera, BadParametersAreErrors) {
    const Transform id;
    EXPECT_THROW(PerspectiveCamera(id, 0, 10, 10), Error);
    EXPECT_THROW(PerspectiveCamera(id, 180, 10, 10), Error);
    EXPECT_THROW(PerspectiveCamera(id, 40, 0, 10), Error);
}

} // namespace
} // namespace lumis
