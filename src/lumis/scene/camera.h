// A perspective camera, pinhole or thin lens. Camera space: +x is image right, +y image up, +z the
// view direction (pbrt's convention). The field of view spans the smaller image axis, as in
// pbrt-v4 and Mitsuba's fovAxis "smaller".
//
// Screen window (pbrt-v4's `screenwindow`): the part of the z = 1 plane, in units of
// tan(fov/2), that the image covers; by default [−a, a] × [−1, 1] for a wide image of aspect a
// (and [−1, 1] × [−1/a, 1/a] for a tall one).
//
// Thin lens (PBRT 4th ed., sec. 5.2.3): a lens of radius r focused at distance f. A ray leaves a
// uniform point of the lens disk (Shirley & Chiu's concentric map) toward the point where the
// pinhole ray through the same raster position meets the plane of focus z = f, so points at
// distance f are sharp and the rest blur. With r = 0 it is the pinhole.
#pragma once

#include <array>
#include <optional>

#include "lumis/math/ray.h"
#include "lumis/math/transform.h"
#include "lumis/math/vec.h"

namespace lumis {

struct CameraOptions {
    // x0, x1, y0, y1 on the z = 1 plane in units of tan(fov/2); none for the default above.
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

    // The primary ray through raster position (x, y): x in [0, width) to the right, y in
    // [0, height) downward, pixel (i, j) covering [i, i+1) × [j, j+1). `u_lens` picks the point
    // on the lens (unused by a pinhole).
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

} // namespace lumis
