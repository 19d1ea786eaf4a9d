#include "lumis/scene/camera.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"

namespace lumis {

PerspectiveCamera::PerspectiveCamera(const Transform& camera_to_world, float fov_degrees,
                                     int width, int height)
    : camera_to_world_(camera_to_world), fov_(fov_degrees), width_(width), height_(height) {
    if (!(fov_degrees > 0 && fov_degrees < 180))
        throw Error(fmt::format("camera field of view must be in (0, 180) degrees, got {}",
                                fov_degrees));
    if (width <= 0 || height <= 0)
        throw Error(fmt::format("image resolution must be positive, got {}x{}", width, height));
    tan_half_ = std::tan(0.5f * fov_degrees * kPi / 180.0f);
    origin_ = camera_to_world_.point(Vec3(0, 0, 0));
}

Ray PerspectiveCamera::generate_ray(Vec2 raster) const {
    // Map raster to the z = 1 plane: the smaller axis spans [−tan, tan], the larger keeps the
    // pixels square.
    const float smaller = float(std::min(width_, height_));
    const float sx = (2.0f * raster.x - width_) / smaller;
    const float sy = (height_ - 2.0f * raster.y) / smaller;
    const Vec3 d_cam(sx * tan_half_, sy * tan_half_, 1.0f);
    return Ray{origin_, normalize(camera_to_world_.vector(d_cam))};
}

PerspectiveCamera PerspectiveCamera::with_resolution(int width, int height) const {
    return PerspectiveCamera(camera_to_world_, fov_, width, height);
}

} // namespace lumis
