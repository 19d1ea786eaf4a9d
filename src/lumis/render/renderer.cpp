#include "lumis/render/renderer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>

#include "lumis/math/error.h"
#include "lumis/render/interrupt.h"
#include "lumis/render/progress.h"

namespace lumis {

namespace {

struct Tile {
    int x0, y0, x1, y1;
};

std::vector<Tile> make_tiles(const PixelBounds& b) {
    std::vector<Tile> tiles;
    for (int y = b.y0; y < b.y1; y += kTileSize)
        for (int x = b.x0; x < b.x1; x += kTileSize)
            tiles.push_back({x, y, std::min(x + kTileSize, b.x1), std::min(y + kTileSize, b.y1)});
    return tiles;
}

// Samples per pixel of each pass: small first passes so an early Ctrl-C still has samples
// everywhere, growing to bound the per-pass overhead. Passes of 1, 1, 2, 4, 8 and then 16 end at
// every power of two (1, 2, 4, 8, 16, 32, 48, 64, …), where a study keeps the image
// (RenderOptions::on_pass).
std::vector<int> make_passes(int spp) {
    std::vector<int> passes;
    // At most 6 + spp/16 of them, reserved so that the render allocates the same at any spp
    // (the bench counts what grows with it).
    passes.reserve(size_t(spp) / 16 + 6);
    int batch = 1, done = 0;
    while (done < spp) {
        const int n = std::min(batch, spp - done);
        passes.push_back(n);
        done += n;
        if (done > 1) batch = std::min(batch * 2, 16);
    }
    return passes;
}

struct ThreadState {
    std::unique_ptr<Sampler> sampler;
    std::unique_ptr<Integrator::Workspace> workspace;
    TraceContext trace;
    // One sample index of a tile: its camera samples, their filter weights and values.
    std::vector<CameraSample> samples;
    std::vector<float> weights;
    std::vector<SampleValue> values;
};

// A sample's value scaled so that its largest channel is at most `clamp` (techniques alike, so
// that they still sum to the value).
void clamp_value(SampleValue& v, float clamp) {
    const float m = v.value.max_component();
    if (clamp <= 0 || !(m > clamp)) return;
    const float s = clamp / m;
    v.value *= s;
    for (Spectrum& t : v.techniques) t *= s;
}

// Sample `index` of every pixel of a tile: the camera rays are drawn first, then the integrator
// estimates them together (tracing them as a batch), and each pixel receives its value.
void render_tile_sample(const Scene& scene, const Integrator& integrator, const Filter& filter,
                        const Tile& tile, uint32_t index, Film& film, float clamp, bool spectral,
                        ThreadState& ts) {
    const size_t n = size_t(tile.x1 - tile.x0) * size_t(tile.y1 - tile.y0);
    ts.samples.resize(n);
    ts.weights.resize(n);
    size_t k = 0;
    for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x, ++k)
            ts.weights[k] = make_camera_sample(scene.camera(), filter, *ts.sampler, {x, y}, index,
                                               ts.samples[k], spectral);
    ts.values.resize(n);
    integrator.li_batch(scene, ts.samples, first_integrator_dimension(scene.camera(), spectral),
                        *ts.sampler, *ts.workspace, ts.values, ts.trace);
    for (k = 0; k < n; ++k) {
        clamp_value(ts.values[k], clamp);
        film.add(ts.samples[k].pixel, ts.values[k], ts.weights[k], ts.samples[k].lambda);
    }
}

} // namespace

float make_camera_sample(const Camera& camera, const Filter& filter, Sampler& sampler,
                         PixelCoord pixel, uint32_t index, CameraSample& out, bool spectral) {
    sampler.start_pixel_sample(pixel, index);
    const FilterSample fs = filter.sample(sampler.get_pixel2d());
    const Vec2 raster{float(pixel.x) + 0.5f + fs.p.x, float(pixel.y) + 0.5f + fs.p.y};
    // A thin lens takes the next two dimensions (camera.sample_dimensions()).
    out.ray = camera.has_lens() ? camera.generate_ray(raster, sampler.get2d())
                                : camera.generate_ray(raster);
    out.pixel = pixel;
    out.index = index;
    out.lambda =
        spectral ? SampledWavelengths::sample_visible(sampler.get1d()) : SampledWavelengths::rgb();
    return fs.weight;
}

uint32_t first_integrator_dimension(const Camera& camera, bool spectral) {
    return uint32_t(camera.sample_dimensions()) + (spectral ? 1 : 0);
}

RenderStats render(const Scene& scene, const Integrator& integrator, const Sampler& sampler,
                   Film& film, const RenderOptions& options) {
    if (options.spp <= 0) throw Error("samples per pixel must be >= 1");
    if (film.width() != scene.camera().width() || film.height() != scene.camera().height())
        throw Error("film and camera resolutions differ");
    film.set_sensor(scene.sensor());
    const PixelBounds all{0, film.width(), 0, film.height()};
    const PixelBounds crop = options.crop.empty() ? all : options.crop;
    if (crop.x0 < 0 || crop.y0 < 0 || crop.x1 > film.width() || crop.y1 > film.height())
        throw Error("the crop window reaches outside the image");
    const std::vector<Tile> tiles = make_tiles(crop);
    const BoxFilter box;
    const Filter& filter = options.filter ? *options.filter : box;
    const std::vector<int> passes = make_passes(options.spp);
    if (options.ray_log) options.ray_log->assign(tiles.size(), {});

    const int threads =
        options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
    tbb::task_arena arena(threads);
    // The sampler learns the render's spp and image size once (samplers/sampler.h); each thread
    // clones the prepared one.
    const std::unique_ptr<Sampler> prepared = sampler.clone();
    prepared->prepare(options.spp, film.width(), film.height());
    tbb::enumerable_thread_specific<ThreadState> state([&] {
        return ThreadState{prepared->clone(), integrator.make_workspace(), {}, {}, {}, {}};
    });
    Progress progress(uint64_t(crop.x1 - crop.x0) * (crop.y1 - crop.y0) * options.spp,
                      options.progress);
    std::atomic<bool> stopped{false};

    const auto start = std::chrono::steady_clock::now();
    int first_index = 0;
    for (const int pass_spp : passes) {
        arena.execute([&] {
            tbb::parallel_for(size_t(0), tiles.size(), [&](size_t t) {
                if (interrupt_requested()) {
                    stopped = true;
                    return;
                }
                ThreadState& ts = state.local();
                ts.trace.log = options.ray_log ? &(*options.ray_log)[t] : nullptr;
                const Tile& tile = tiles[t];
                for (int i = first_index; i < first_index + pass_spp; ++i)
                    render_tile_sample(scene, integrator, filter, tile, uint32_t(i), film,
                                       options.clamp, options.spectral, ts);
                progress.advance(uint64_t(tile.x1 - tile.x0) * (tile.y1 - tile.y0) * pass_spp);
            });
        });
        if (stopped || interrupt_requested()) break;
        first_index += pass_spp;
        if (options.on_pass && !options.on_pass(first_index, film)) break;
    }
    progress.finish();

    RenderStats stats;
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const ThreadState& ts : state) stats.rays += ts.trace.rays;
    stats.camera_samples = film.total_samples() + film.dropped_samples();
    stats.spp_done = first_index;
    stats.interrupted = stopped || interrupt_requested();
    return stats;
}

} // namespace lumis
