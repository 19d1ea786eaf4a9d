#include "lumis/scene/camera.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/warp.h"

namespace lumis {

namespace {

std::array<float, 4> default_screen_window(int width, int height) {
    const float aspect = float(width) / float(height);
    if (aspect > 1) return {-aspect, aspect, -1, 1};
    return {-1, 1, -1 / aspect, 1 / aspect};
}

// The screen window of a camera (the given one or the default), after checking what both
// projections share: the resolution, the lens and the window itself.
std::array<float, 4> checked_screen_window(int width, int height, const CameraOptions& options) {
    if (width <= 0 || height <= 0)
        throw Error(fmt::format("image resolution must be positive, got {}x{}", width, height));
    if (!(options.lens_radius >= 0) || !(options.focal_distance > 0))
        throw Error(fmt::format("camera lens radius must be >= 0 and focal distance > 0, got {} "
                                "and {}",
                                options.lens_radius, options.focal_distance));
    const std::array<float, 4> w =
        options.screen_window ? *options.screen_window : default_screen_window(width, height);
    if (!(w[1] > w[0]) || !(w[3] > w[2]))
        throw Error(fmt::format("camera screen window must have x0 < x1 and y0 < y1, got {} {} "
                                "{} {}",
                                w[0], w[1], w[2], w[3]));
    return w;
}

} // namespace

namespace {

// A rotation taking the unit vector `from` to the unit vector `to`, as the product of two
// reflections, through an axis nearly perpendicular to both (pbrt-v4's RotateFromTo, PBRT 4th ed.,
// sec. 3.9.7), in camera space.
struct Rotation {
    float m[3][3];
    Vec3 apply(Vec3 v) const {
        return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
                m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
    }
    Vec3 apply_inverse(Vec3 v) const { // the transpose
        return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
                m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
                m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
    }
};

Rotation rotate_from_to(Vec3 from, Vec3 to) {
    Vec3 refl;
    if (std::abs(from.x) < 0.72f && std::abs(to.x) < 0.72f)
        refl = {1, 0, 0};
    else if (std::abs(from.y) < 0.72f && std::abs(to.y) < 0.72f)
        refl = {0, 1, 0};
    else
        refl = {0, 0, 1};
    const Vec3 u = refl - from, v = refl - to;
    const float uu = dot(u, u), vv = dot(v, v), uv = dot(u, v);
    Rotation r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r.m[i][j] = (i == j ? 1.0f : 0.0f) - 2 / uu * u[i] * u[j] - 2 / vv * v[i] * v[j] +
                        4 * uv / (uu * vv) * v[i] * u[j];
    return r;
}

// pbrt-v4's Camera::Approximate_dp_dxy (PBRT 4th ed., sec. 10.1.1): p (camera space) turned
// onto the +z axis, the ray from the origin straight at it moved by the camera's smallest
// differentials of origin (pos_dx, in camera space as pbrt-v4 applies them) and direction
// (dir_dx, in the frame of the ray), and met with p's tangent plane; the offsets from p, in
// world space, times `scale`.
void approximate_footprint(const Transform& camera_to_world, Vec3 p, Vec3 n, float scale,
                           Vec3 pos_dx, Vec3 dir_dx, Vec3 pos_dy, Vec3 dir_dy, Vec3& dpdx,
                           Vec3& dpdy) {
    const Transform camera_from_world = camera_to_world.inverse();
    const Vec3 pc = camera_from_world.point(p);
    const Vec3 nc = normalize(camera_from_world.normal(n));
    dpdx = dpdy = Vec3{};
    if (!(length_squared(pc) > 0)) return;
    const Rotation down_z = rotate_from_to(normalize(pc), {0, 0, 1});
    const Vec3 pz = down_z.apply(pc), nz = down_z.apply(nc);
    const float plane = nz.z * pz.z; // the tangent plane: dot(nz, x) = plane
    const auto offset = [&](Vec3 o, Vec3 dir_differential) {
        const Vec3 d = Vec3(0, 0, 1) + dir_differential;
        const float t = (plane - dot(nz, o)) / dot(nz, d);
        if (!std::isfinite(t)) return Vec3{};
        return camera_to_world.vector(down_z.apply_inverse(o + d * t - pz)) * scale;
    };
    dpdx = offset(pos_dx, dir_dx);
    dpdy = offset(pos_dy, dir_dy);
}

// Where the ray from o along dir meets the plane through p with normal n, as an offset from p
// (world space); zero where the plane is edge-on to the ray.
Vec3 tangent_plane_offset(const Transform& camera_to_world, Vec3 o, Vec3 dir, Vec3 p, Vec3 n) {
    const float t = dot(n, p - o) / dot(n, dir);
    if (!std::isfinite(t)) return Vec3{};
    return camera_to_world.vector(o + dir * t - p);
}

} // namespace

PerspectiveCamera::PerspectiveCamera(const Transform& camera_to_world, float fov_degrees, int width,
                                     int height, const CameraOptions& options)
    : camera_to_world_(camera_to_world), fov_(fov_degrees), width_(width), height_(height),
      options_(options) {
    if (!(fov_degrees > 0 && fov_degrees < 180))
        throw Error(
            fmt::format("camera field of view must be in (0, 180) degrees, got {}", fov_degrees));
    const auto [x0, x1, y0, y1] = checked_screen_window(width, height, options);
    const float t = std::tan(0.5f * fov_degrees * kPi / 180.0f);
    origin_ = camera_to_world_.point(Vec3(0, 0, 0));
    step_x_ = camera_to_world_.vector(Vec3((x1 - x0) * t / float(width), 0, 0));
    step_y_ = camera_to_world_.vector(Vec3(0, -(y1 - y0) * t / float(height), 0));
    corner_ = camera_to_world_.vector(Vec3(x0 * t, y1 * t, 1.0f));
    lens_x_ = camera_to_world_.vector(Vec3(options.lens_radius, 0, 0));
    lens_y_ = camera_to_world_.vector(Vec3(0, options.lens_radius, 0));
    raster_step_x_ = (x1 - x0) * t / float(width);
    raster_step_y_ = -(y1 - y0) * t / float(height);
    find_minimum_differentials(x0 * t, y1 * t, raster_step_x_, raster_step_y_);
}

// pbrt-v4's FindMinimumDifferentials: 512 pinhole rays along the film's diagonal (the lens centre
// for a thin lens), each against the rays one raster step to the right and down, unit directions
// compared in the frame of the ray (math/frame.h, Duff et al., as pbrt-v4's Frame::FromZ).
void PerspectiveCamera::find_minimum_differentials(float x0, float y1, float sx, float sy) {
    constexpr int n = 512;
    float best_x = INFINITY, best_y = INFINITY;
    for (int i = 0; i < n; ++i) {
        const float rx = float(i) / (n - 1) * float(width_),
                    ry = float(i) / (n - 1) * float(height_);
        const Vec3 d(x0 + sx * rx, y1 + sy * ry, 1);
        const Frame f(normalize(d));
        const Vec3 dx = normalize(f.to_local(normalize(d + Vec3(sx, 0, 0)))) - Vec3(0, 0, 1);
        const Vec3 dy = normalize(f.to_local(normalize(d + Vec3(0, sy, 0)))) - Vec3(0, 0, 1);
        if (length(dx) < best_x) best_x = length(dx), min_dir_dx_ = dx;
        if (length(dy) < best_y) best_y = length(dy), min_dir_dy_ = dy;
    }
}

void PerspectiveCamera::approximate_dp_dxy(Vec3 p, Vec3 n, float scale, Vec3& dpdx,
                                           Vec3& dpdy) const {
    approximate_footprint(camera_to_world_, p, n, scale, {}, min_dir_dx_, {}, min_dir_dy_, dpdx,
                          dpdy);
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

void PerspectiveCamera::ray_dp_dxy(Vec3 origin, Vec3 p, Vec3 n, float scale, Vec3& dpdx,
                                   Vec3& dpdy) const {
    const Transform camera_from_world = camera_to_world_.inverse();
    const Vec3 oc = has_lens() ? camera_from_world.point(origin) : Vec3{};
    const Vec3 pc = camera_from_world.point(p);
    const Vec3 nc = normalize(camera_from_world.normal(n));
    dpdx = dpdy = Vec3{};
    const Vec3 d = pc - oc;
    if (!(d.z > 0)) return;
    // The ray's raster position as a point of the z = 1 plane: where the pinhole ray through it
    // goes (for a thin lens, its point on the plane of focus, which the pinhole ray shares).
    const float f = options_.focal_distance;
    const Vec3 v = has_lens() ? (oc + d * ((f - oc.z) / d.z)) / f : d / d.z;
    const auto offset = [&](Vec3 step) {
        const Vec3 target = has_lens() ? (v + step * scale) * f : v + step * scale;
        return tangent_plane_offset(camera_to_world_, oc, target - oc, pc, nc);
    };
    dpdx = offset({raster_step_x_, 0, 0});
    dpdy = offset({0, raster_step_y_, 0});
}

PerspectiveCamera PerspectiveCamera::transformed(const Transform& t) const {
    return PerspectiveCamera(t * camera_to_world_, fov_, width_, height_, options_);
}

PerspectiveCamera PerspectiveCamera::with_resolution(int width, int height) const {
    return PerspectiveCamera(camera_to_world_, fov_, width, height, options_);
}

OrthographicCamera::OrthographicCamera(const Transform& camera_to_world, int width, int height,
                                       const CameraOptions& options)
    : camera_to_world_(camera_to_world), width_(width), height_(height), options_(options) {
    const auto [x0, x1, y0, y1] = checked_screen_window(width, height, options);
    raster_step_x_ = (x1 - x0) / float(width);
    raster_step_y_ = -(y1 - y0) / float(height);
    origin_ = camera_to_world_.point(Vec3(0, 0, 0));
    step_x_ = camera_to_world_.vector(Vec3(raster_step_x_, 0, 0));
    step_y_ = camera_to_world_.vector(Vec3(0, raster_step_y_, 0));
    corner_ = camera_to_world_.point(Vec3(x0, y1, 0));
    forward_ = normalize(camera_to_world_.vector(Vec3(0, 0, 1)));
    lens_x_ = camera_to_world_.vector(Vec3(options.lens_radius, 0, 0));
    lens_y_ = camera_to_world_.vector(Vec3(0, options.lens_radius, 0));
}

Ray OrthographicCamera::generate_ray(Vec2 raster, Vec2 u_lens) const {
    const Vec3 o = corner_ + step_x_ * raster.x + step_y_ * raster.y;
    if (!has_lens()) return Ray{o, forward_};
    // pbrt-v4: from the lens point around the camera's origin to the lensless ray's point on
    // the plane of focus.
    const Vec2 l = sample_concentric_disk(u_lens);
    const Vec3 from = origin_ + lens_x_ * l.x + lens_y_ * l.y;
    const Vec3 focus = o + camera_to_world_.vector(Vec3(0, 0, options_.focal_distance));
    return Ray{from, normalize(focus - from)};
}

void OrthographicCamera::approximate_dp_dxy(Vec3 p, Vec3 n, float scale, Vec3& dpdx,
                                            Vec3& dpdy) const {
    approximate_footprint(camera_to_world_, p, n, scale, {raster_step_x_, 0, 0}, {},
                          {0, raster_step_y_, 0}, {}, dpdx, dpdy);
}

void OrthographicCamera::ray_dp_dxy(Vec3 origin, Vec3 p, Vec3 n, float scale, Vec3& dpdx,
                                    Vec3& dpdy) const {
    const Transform camera_from_world = camera_to_world_.inverse();
    const Vec3 pc = camera_from_world.point(p);
    const Vec3 nc = normalize(camera_from_world.normal(n));
    dpdx = dpdy = Vec3{};
    if (!has_lens()) { // parallel rays from the neighbouring screen points
        const Vec3 o(pc.x, pc.y, 0);
        dpdx = tangent_plane_offset(camera_to_world_, o + Vec3(raster_step_x_ * scale, 0, 0),
                                    {0, 0, 1}, pc, nc);
        dpdy = tangent_plane_offset(camera_to_world_, o + Vec3(0, raster_step_y_ * scale, 0),
                                    {0, 0, 1}, pc, nc);
        return;
    }
    // From the same lens point toward the plane of focus one raster step away.
    const Vec3 oc = camera_from_world.point(origin);
    const Vec3 d = pc - oc;
    if (!(d.z > 0)) return;
    const Vec3 focus = oc + d * ((options_.focal_distance - oc.z) / d.z);
    const auto offset = [&](Vec3 step) {
        return tangent_plane_offset(camera_to_world_, oc, focus + step * scale - oc, pc, nc);
    };
    dpdx = offset({raster_step_x_, 0, 0});
    dpdy = offset({0, raster_step_y_, 0});
}

OrthographicCamera OrthographicCamera::transformed(const Transform& t) const {
    return OrthographicCamera(t * camera_to_world_, width_, height_, options_);
}

OrthographicCamera OrthographicCamera::with_resolution(int width, int height) const {
    return OrthographicCamera(camera_to_world_, width, height, options_);
}

std::string Camera::describe() const {
    if (const PerspectiveCamera* p = perspective())
        return fmt::format("perspective, fov {}", p->fov_degrees());
    return "orthographic";
}

} // namespace lumis
