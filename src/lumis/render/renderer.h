// The renderer: splits the image into 16×16 tiles and renders them on oneTBB worker threads,
// in passes of a few samples per pixel so that an interrupted render has an image of finished
// samples everywhere. Pixel (x, y), sample i always uses sampler stream (seed, x, y, i) and a
// pixel's samples are added in index order, so the image is bit-identical for any thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/render/film.h"
#include "lumis/render/integrator.h"
#include "lumis/samplers/sampler.h"
#include "lumis/scene/scene.h"

namespace lumis {

struct RenderOptions {
    int spp = 16;
    int threads = 0; // 0: all hardware threads
    bool progress = false;
    // Sample values whose largest channel exceeds this are scaled down to it (0: off). Biased:
    // it trades the energy of rare bright paths (fireflies) for less variance.
    float clamp = 0;
    // With a log, every traced ray is recorded per tile (for the raw-Embree benchmark).
    std::vector<std::vector<TracedRay>>* ray_log = nullptr;
};

struct RenderStats {
    double seconds = 0;
    uint64_t rays = 0;
    uint64_t camera_samples = 0;
    bool interrupted = false;
};

inline constexpr int kTileSize = 16;

RenderStats render(const Scene& scene, const Integrator& integrator, const Sampler& sampler,
                   Film& film, const RenderOptions& options);

} // namespace lumis
