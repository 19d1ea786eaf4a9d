// A pinhole perspective camera. Camera space: +x is image right, +y image up, +z the view
// direction (pbrt's convention). The field of view spans the smaller image axis, as in pbrt-v4
// and Mitsuba's fovAxis "smaller".
#pragma once

#include "lumis/math/ray.h"
#include "lumis/math/transform.h"
#include "lumis/math/vec.h"

namespace lumis {

class PerspectiveCamera {
  public:
    PerspectiveCamera(const Transform& camera_to_world, float fov_degrees, int width, int height);

    // The primary ray through raster position (x, y): x in [0, width) to the right, y in
    // [0, height) downward, pixel (i, j) covering [i, i+1) × [j, j+1).
    Ray generate_ray(Vec2 raster) const;

    int width() const { return width_; }
    int height() const { return height_; }
    float fov_degrees() const { return fov_; }
    // The same camera with another resolution (the field of view keeps its axis).
    PerspectiveCamera with_resolution(int width, int height) const;
    // The same camera after the transform t (its camera-to-world becomes t · camera-to-world).
    PerspectiveCamera transformed(const Transform& t) const;
    const Transform& camera_to_world() const { return camera_to_world_; }
    Vec3 position() const { return origin_; }
    // The sampler dimensions a camera sample takes: the film position (2). Lens and time
    // dimensions would add to it; the integrator's dimensions start after these.
    uint32_t sample_dimensions() const { return 2; }

  private:
    Transform camera_to_world_;
    // Cached for generate_ray: the eye, and the world-space offsets of one raster step in x
    // and y and of the top-left corner on the z = 1 plane of camera space.
    Vec3 origin_, step_x_, step_y_, corner_;
    float fov_;
    int width_, height_;
};

} // namespace lumis
