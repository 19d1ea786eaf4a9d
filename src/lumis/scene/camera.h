// The cameras of a scene, pbrt-v4's projective ones. Camera space: +x is image right, +y image
// up, +z the view direction (pbrt's convention). Raster position (x, y): x in [0, width) to the
// right, y in [0, height) downward, pixel (i, j) covering [i, i+1) × [j, j+1).
//
// Screen window (pbrt-v4's `screenwindow`): the rectangle [x0, x1] × [y0, y1] of the screen
// that the image covers, (x0, y1) at the top-left corner of the raster; by default
// [−a, a] × [−1, 1] for a wide image of aspect a (and [−1, 1] × [−1/a, 1/a] for a tall one).
//
// Perspective: the screen is the z = 1 plane in units of tan(fov/2), so the field of view spans
// the smaller image axis, as in pbrt-v4 and Mitsuba's fovAxis "smaller". Thin lens (PBRT 4th
// ed., sec. 5.2.3): a lens of radius r focused at distance f. A ray leaves a uniform point of
// the lens disk (Shirley & Chiu's concentric map) toward the point where the pinhole ray
// through the same raster position meets the plane of focus z = f, so points at distance f are
// sharp and the rest blur. With r = 0 it is the pinhole.
//
// Orthographic (PBRT 4th ed., sec. 5.2.1): the screen is the z = 0 plane of camera space in its
// own units, and every ray leaves its screen point along +z. With a lens, pbrt-v4 starts the
// ray at the lens point itself (the lens disk centred on the camera's axis, not on the ray) and
// aims it at where the lensless ray meets the plane of focus z = f; lumis does the same, so a
// pbrt scene is framed as pbrt-v4 frames it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <variant>

#include "lumis/math/ray.h"
#include "lumis/math/transform.h"
#include "lumis/math/vec.h"

namespace lumis {

struct CameraOptions {
    // x0, x1, y0, y1 on the screen (above); none for the default above.
    std::optional<std::array<float, 4>> screen_window;
    float lens_radius = 0;
    float focal_distance = 1e6f;
};

class PerspectiveCamera {
  public:
    // Throws lumis::Error for a field of view outside (0, 180), a resolution that is not
    // positive, an empty screen window or a negative lens radius or focal distance.
    PerspectiveCamera(const Transform& camera_to_world, float fov_degrees, int width, int height,
                      const CameraOptions& options = {});

    // The primary ray through raster position (x, y). `u_lens` picks the point on the lens
    // (unused by a pinhole).
    Ray generate_ray(Vec2 raster, Vec2 u_lens = {0.5f, 0.5f}) const;

    int width() const { return width_; }
    int height() const { return height_; }
    float fov_degrees() const { return fov_; }
    const CameraOptions& options() const { return options_; }
    bool has_lens() const { return options_.lens_radius > 0; }
    // The same camera with another resolution (the field of view keeps its axis; a custom
    // screen window is kept as it is).
    PerspectiveCamera with_resolution(int width, int height) const;
    // The same camera after the transform t (its camera-to-world becomes t · camera-to-world).
    PerspectiveCamera transformed(const Transform& t) const;
    const Transform& camera_to_world() const { return camera_to_world_; }
    Vec3 position() const { return origin_; }
    // pbrt-v4's estimate of a pixel's footprint at a surface point p with unit normal n (both in
    // this camera's space of origin, i.e. render space; Camera::Approximate_dp_dxy, PBRT 4th ed.,
    // sec. 10.1.1): the camera's smallest change of the unit ray direction per raster step
    // (over the film's diagonal, found once at construction), applied to a ray aimed straight
    // at p and met with p's tangent plane, times `scale` (pbrt-v4: max(1/8, 1/√spp)). For the
    // hits of rays that are not camera rays. Zero where the tangent plane is edge-on to the ray.
    void approximate_dp_dxy(Vec3 p, Vec3 n, float scale, Vec3& dpdx, Vec3& dpdy) const;
    // The footprint at p of the camera ray that left `origin` (the eye, or its point on the
    // lens) and hit p: its neighbours one raster step to the right and down, `scale` steps
    // long (toward the same plane of focus for a thin lens), met with p's tangent plane
    // (pbrt-v4's camera ray differentials, GenerateRayDifferential, and
    // SurfaceInteraction::ComputeDifferentials). Zero where the tangent plane is edge-on.
    void ray_dp_dxy(Vec3 origin, Vec3 p, Vec3 n, float scale, Vec3& dpdx, Vec3& dpdy) const;
    // The sampler dimensions a camera sample takes: the film position (2), and the lens point
    // (2 more) for a thin lens. The integrator's dimensions start after these.
    uint32_t sample_dimensions() const { return has_lens() ? 4 : 2; }

  private:
    Transform camera_to_world_;
    // Cached for generate_ray: the eye, the world-space offsets of one raster step in x and y
    // and of the top-left corner on the z = 1 plane of camera space, and the lens axes.
    Vec3 origin_, step_x_, step_y_, corner_, lens_x_, lens_y_;
    // The smallest change of the unit ray direction per raster step in x and y, camera space, in
    // the frame of the ray (approximate_dp_dxy).
    Vec3 min_dir_dx_, min_dir_dy_;
    float raster_step_x_ = 0, raster_step_y_ = 0; // camera space, on the z = 1 plane
    void find_minimum_differentials(float x0, float y1, float sx, float sy);
    float fov_;
    int width_, height_;
    CameraOptions options_;
};

class OrthographicCamera {
  public:
    // Throws lumis::Error for a resolution that is not positive, an empty screen window or a
    // negative lens radius or focal distance.
    OrthographicCamera(const Transform& camera_to_world, int width, int height,
                       const CameraOptions& options = {});

    // The primary ray through raster position (x, y); `u_lens` picks the point on the lens.
    Ray generate_ray(Vec2 raster, Vec2 u_lens = {0.5f, 0.5f}) const;

    int width() const { return width_; }
    int height() const { return height_; }
    const CameraOptions& options() const { return options_; }
    bool has_lens() const { return options_.lens_radius > 0; }
    // The same camera with another resolution (a custom screen window is kept as it is).
    OrthographicCamera with_resolution(int width, int height) const;
    OrthographicCamera transformed(const Transform& t) const;
    const Transform& camera_to_world() const { return camera_to_world_; }
    // The origin of camera space (the centre of the lens).
    Vec3 position() const { return origin_; }
    // As PerspectiveCamera's: pbrt-v4's estimate, whose smallest differentials are here one
    // raster step of the ray's origin and none of its direction.
    void approximate_dp_dxy(Vec3 p, Vec3 n, float scale, Vec3& dpdx, Vec3& dpdy) const;
    // The camera ray's own footprint at p (the ray left `origin`): its neighbours one raster
    // step to the right and down, `scale` steps long, met with p's tangent plane (pbrt-v4's
    // OrthographicCamera::GenerateRayDifferential).
    void ray_dp_dxy(Vec3 origin, Vec3 p, Vec3 n, float scale, Vec3& dpdx, Vec3& dpdy) const;
    uint32_t sample_dimensions() const { return has_lens() ? 4 : 2; }

  private:
    Transform camera_to_world_;
    // Cached for generate_ray: the origin of camera space, the world-space offsets of one raster
    // step in x and y, the top-left corner of the screen, the view direction and the lens axes.
    Vec3 origin_, step_x_, step_y_, corner_, forward_, lens_x_, lens_y_;
    float raster_step_x_ = 0, raster_step_y_ = 0; // camera space
    int width_, height_;
    CameraOptions options_;
};

// The camera of a scene, either projection, with the calls the renderer and the scene make.
class Camera {
    template <class F>
    decltype(auto) visit(F&& f) const {
        return std::visit(std::forward<F>(f), camera_);
    }
    std::variant<PerspectiveCamera, OrthographicCamera> camera_;

  public:
    Camera(PerspectiveCamera c) : camera_(std::move(c)) {}
    Camera(OrthographicCamera c) : camera_(std::move(c)) {}

    Ray generate_ray(Vec2 raster, Vec2 u_lens = {0.5f, 0.5f}) const {
        return std::visit([&](const auto& c) { return c.generate_ray(raster, u_lens); }, camera_);
    }
    int width() const {
        return visit([](const auto& c) { return c.width(); });
    }
    int height() const {
        return visit([](const auto& c) { return c.height(); });
    }
    const CameraOptions& options() const {
        return visit([](const auto& c) -> const CameraOptions& { return c.options(); });
    }
    bool has_lens() const { return options().lens_radius > 0; }
    uint32_t sample_dimensions() const { return has_lens() ? 4 : 2; }
    const Transform& camera_to_world() const {
        return visit([](const auto& c) -> const Transform& { return c.camera_to_world(); });
    }
    Vec3 position() const {
        return visit([](const auto& c) { return c.position(); });
    }
    Camera with_resolution(int width, int height) const {
        return visit([&](const auto& c) { return Camera(c.with_resolution(width, height)); });
    }
    Camera transformed(const Transform& t) const {
        return visit([&](const auto& c) { return Camera(c.transformed(t)); });
    }
    void approximate_dp_dxy(Vec3 p, Vec3 n, float scale, Vec3& dpdx, Vec3& dpdy) const {
        visit([&](const auto& c) { c.approximate_dp_dxy(p, n, scale, dpdx, dpdy); });
    }
    void ray_dp_dxy(Vec3 origin, Vec3 p, Vec3 n, float scale, Vec3& dpdx, Vec3& dpdy) const {
        visit([&](const auto& c) { c.ray_dp_dxy(origin, p, n, scale, dpdx, dpdy); });
    }
    // The projection, or null for the other one.
    const PerspectiveCamera* perspective() const {
        return std::get_if<PerspectiveCamera>(&camera_);
    }
    const OrthographicCamera* orthographic() const {
        return std::get_if<OrthographicCamera>(&camera_);
    }
    // "perspective, fov 40" or "orthographic", for Scene::describe.
    std::string describe() const;

};

} // namespace lumis
