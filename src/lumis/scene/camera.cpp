#include "lumis/scene/camera.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"

namespace lumis {

PerspectiveCamera::PerspectiveCamera(const Transform& camera_to_world, float fov_degrees, int width,
                                     int height)
    : camera_to_world_(camera_to_world), fov_(fov_degrees), width_(width), height_(height) {
    if (!(fov_degrees > 0 && fov_degrees < 180))
        throw Error(
            fmt::format("camera field of view must be in (0, 180) degrees, got {}", fov_degrees));
    if (width <= 0 || height <= 0)
        throw Error(fmt::format("image resolution must be positive, got {}x{}", width, height));
    const float tan_half = std::tan(0.5f * fov_degrees * kPi / 180.0f);
    // The smaller axis spans [−tan, tan] on the z = 1 plane; pixels are square.
    origin_ = camera_to_world_.point(Vec3(0, 0, 0));
    const float pixel = 2.0f * tan_half / float(std::min(width, height));
    step_x_ = camera_to_world_.vector(Vec3(pixel, 0, 0));
    step_y_ = camera_to_world_.vector(Vec3(0, -pixel, 0));
    corner_ = camera_to_world_.vector(
        Vec3(-0.5f * pixel * float(width), 0.5f * pixel * float(height), 1.0f));
}

Ray PerspectiveCamera::generate_ray(Vec2 raster) const {
    return Ray{origin_, normalize(corner_ + step_x_ * raster.x + step_y_ * raster.y)};
}

PerspectiveCamera PerspectiveCamera::transformed(const Transform& t) const {
    return PerspectiveCamera(t * camera_to_world_, fov_, width_, height_);
}

PerspectiveCamera PerspectiveCamera::with_resolution(int width, int height) const {
    return PerspectiveCamera(camera_to_world_, fov_, width, height);
}

} // namespace lumis
