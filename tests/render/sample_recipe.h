// The contract of render/renderer.h, replayed sample by sample: pixel (x, y), sample i draws from
// sampler stream (seed, x, y, i), puts the camera sample at raster (x + u.x, y + u.y) with u =
// get_pixel2d() (the box filter: pixel (x, y) covers [x, x+1) × [y, y+1)), estimates it with
// Integrator::li, and the pixel's samples reach the film in index order. The renderer's batched
// film must equal this one bit for bit.
#pragma once

#include <cstdint>

#include "lumis/render/integrator.h"
#include "lumis/samplers/independent.h"

namespace lumis {

inline Film replay_sample_recipe(const Scene& scene, const Integrator& integrator, uint64_t seed,
                                 int spp, TraceContext& ctx) {
    const Camera& cam = scene.camera();
    Film film(cam.width(), cam.height(), integrator.technique_names());
    IndependentSampler sampler(seed);
    for (int y = 0; y < cam.height(); ++y)
        for (int x = 0; x < cam.width(); ++x)
            for (int i = 0; i < spp; ++i) {
                sampler.start_pixel_sample({x, y}, uint32_t(i));
                const Vec2 u = sampler.get_pixel2d();
                const Ray ray = cam.generate_ray({float(x) + u.x, float(y) + u.y});
                film.add({x, y}, integrator.li(scene, ray, sampler, ctx));
            }
    return film;
}

} // namespace lumis
