// The renderer: splits the image into 16×16 tiles and renders them on oneTBB worker threads,
// in passes of a few samples per pixel so that an interrupted render has an image of finished
// samples everywhere. Pixel (x, y), sample i always uses sampler stream (seed, x, y, i) and a
// pixel's samples are added in index order, so the image is bit-identical for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "lumis/render/film.h"
#include "lumis/render/filter.h"
#include "lumis/render/integrator.h"
#include "lumis/samplers/sampler.h"
#include "lumis/scene/scene.h"

namespace lumis {

// A window of pixels, pbrt's pixel bounds: x0 ≤ x < x1, y0 ≤ y < y1.
struct PixelBounds {
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    bool contains(PixelCoord p) const { return p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1; }
};

struct RenderOptions {
    int spp = 16;
    // The pixel filter the film positions are drawn from (filter importance sampling); null for
    // the box of radius 0.5, the pixel itself.
    std::shared_ptr<const Filter> filter;
    // Only these pixels are rendered (empty: the whole image).
    PixelBounds crop;
    int threads = 0; // 0: all hardware threads
    bool progress = false;
    // Sample values whose largest channel exceeds this are scaled down to it (0: off). Biased:
    // it trades the energy of rare bright paths (fireflies) for less variance.
    float clamp = 0;
    // Spectral mode: four wavelengths per camera sample instead of R, G, B (math/wavelengths.h).
    bool spectral = false;
    // With a log, every traced ray is recorded per tile (for the raw-Embree benchmark).
    std::vector<std::vector<TracedRay>>* ray_log = nullptr;
    // Called after each pass, on the calling thread, with the samples per pixel finished so far
    // and the film holding exactly those: a study keeps the image at every power of two (the
    // passes end at each of them). Returning false stops the render there (not "interrupted").
    std::function<bool(int spp_done, const Film& film)> on_pass;
};

struct RenderStats {
    double seconds = 0;
    uint64_t rays = 0;
    uint64_t camera_samples = 0;
    int spp_done = 0; // samples per pixel of the passes finished
    bool interrupted = false;
};

inline constexpr int kTileSize = 16;

// Camera sample `index` of `pixel`, as the renderer draws it: the sampler is started at (pixel,
// index), get_pixel2d() draws the filter offset p and its weight w = f/p (render/filter.h), and
// the ray leaves through raster position pixel + (0.5, 0.5) + p. In spectral mode the next
// get1d() (dimension camera.sample_dimensions()) draws the sample's four wavelengths
// (SampledWavelengths::sample_visible), and the integrator starts one dimension later
// (first_integrator_dimension). Returns the weight.
float make_camera_sample(const Camera& camera, const Filter& filter, Sampler& sampler,
                         PixelCoord pixel, uint32_t index, CameraSample& out,
                         bool spectral = false);
uint32_t first_integrator_dimension(const Camera& camera, bool spectral);

RenderStats render(const Scene& scene, const Integrator& integrator, const Sampler& sampler,
                   Film& film, const RenderOptions& options);

} // namespace lumis
