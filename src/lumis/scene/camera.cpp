#include "lumis/scene/camera.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/sampling/warp.h"

namespace lumis {

namespace {
std::array<float, 4> default_screen_window(int width, int height) {
    const float aspect = float(width) / float(height);
    if (aspect > 1) return {-aspect, aspect, -1, 1};
    return {-1, 1, -1 / aspect, 1 / aspect};
}
} // namespace

PerspectiveCamera::PerspectiveCamera(const Transform& camera_to_world, float fov_degrees, int width,
                                     int height, const CameraOptions& options)
    : camera_to_world_(camera_to_world), fov_(fov_degrees), width_(width), height_(height),
      options_(options) {
    if (!(fov_degrees > 0 && fov_degrees < 180))
        throw Error(
            fmt::format("camera field of view must be in (0, 180) degrees, got {}", fov_degrees));
    if (width <= 0 || height <= 0)
        throw Error(fmt::format("image resolution must be positive, got {}x{}", width, height));
    if (!(options.lens_radius >= 0) || !(options.focal_distance > 0))
        throw Error(fmt::format("camera lens radius must be >= 0 and focal distance > 0, got {} "
                                "and {}",
                                options.lens_radius, options.focal_distance));
    const auto [x0, x1, y0, y1] =
        options.screen_window ? *options.screen_window : default_screen_window(width, height);
    if (!(x1 > x0) || !(y1 > y0))
        throw Error(fmt::format("camera screen window must have x0 < x1 and y0 < y1, got {} {} "
                                "{} {}",
                                x0, x1, y0, y1));
    const float t = std::tan(0.5f * fov_degrees * kPi / 180.0f);
    origin_ = camera_to_world_.point(Vec3(0, 0, 0));
    step_x_ = camera_to_world_.vector(Vec3((x1 - x0) * t / float(width), 0, 0));
    step_y_ = camera_to_world_.vector(Vec3(0, -(y1 - y0) * t / float(height), 0));
    corner_ = camera_to_world_.vector(Vec3(x0 * t, y1 * t, 1.0f));
    lens_x_ = camera_to_world_.vector(Vec3(options.lens_radius, 0, 0));
    lens_y_ = camera_to_world_.vector(Vec3(0, options.lens_radius, 0));
}

Ray PerspectiveCamera::generate_ray(Vec2 raster, Vec2 u_lens) const {
    // The pinhole direction, scaled so that its camera-space z is 1.
    const Vec3 d = corner_ + step_x_ * raster.x + step_y_ * raster.y;
    if (!has_lens()) return Ray{origin_, normalize(d)};
    const Vec2 l = sample_concentric_disk(u_lens);
    const Vec3 from = origin_ + lens_x_ * l.x + lens_y_ * l.y;
    const Vec3 focus = origin_ + d * options_.focal_distance;
    return Ray{from, normalize(focus - from)};
}

PerspectiveCamera PerspectiveCamera::transformed(const Transform& t) const {
    return PerspectiveCamera(t * camera_to_world_, fov_, width_, height_, options_);
}

PerspectiveCamera PerspectiveCamera::with_resolution(int width, int height) const {
    return PerspectiveCamera(camera_to_world_, fov_, width, height, options_);
}

} // namespace lumis
