// `lumis bench SCENE`: how close the renderer comes to the ray rate of bare Embree traversal.
// It renders the scene (timed), records every ray the same render traces, replays those rays
// through rtcIntersect1 / rtcOccluded1 alone (no shading, same threads, same tile order), and
// prints both rates and their ratio; then it renders with one thread for the scaling figure.
// A second replay traces the rays in the renderer's own batches, through the same batch queries,
// so that the time the renderer spends outside traversal shows too.
// All figures come from one run, so they are comparable on a noisy machine.
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <unistd.h>

#include <algorithm>

#include <chrono>
#include <memory>

#include "allocation_counter.h"
#include "commands.h"
#include "lumis/math/error.h"
#include "render_options.h"

namespace lumis::cli {

namespace {

struct BenchArgs {
    RenderSetup setup;
    bool json = false;
    int repeats = 5;
};

double timed_render(const Scene& scene, const Integrator& integrator, const Sampler& sampler,
                    const RenderOptions& options) {
    Film film(scene.camera().width(), scene.camera().height());
    return render(scene, integrator, sampler, film, options).seconds;
}

// Traces the logged rays through bare Embree queries; returns the seconds taken.
double replay_raw(const Scene& scene, const std::vector<std::vector<TracedRay>>& log, int threads) {
    const EmbreeScene& embree = scene.embree();
    tbb::task_arena arena(threads);
    const auto start = std::chrono::steady_clock::now();
    arena.execute([&] {
        tbb::parallel_for(size_t(0), log.size(), [&](size_t t) {
            unsigned sink = 0;
            for (const TracedRay& tr : log[t])
                sink += tr.kind == RayKind::shadow ? unsigned(embree.occluded(tr.ray))
                                                   : embree.raw_intersect(tr.ray);
            // Keep the queries from being optimised away.
            if (sink == 0xdeadbeefu) fmt::print(stderr, " ");
        });
    });
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Traces one tile's rays through the same batch queries the renderer calls: each run of rays of
// one kind as one batch, coherent for camera and shadow rays, incoherent for BSDF rays.
unsigned trace_tile_batched(const EmbreeScene& embree, const std::vector<TracedRay>& rays) {
    std::vector<Ray> run;
    std::vector<std::optional<GeometryHit>> hits;
    std::vector<uint8_t> blocked;
    unsigned sink = 0;
    for (size_t i = 0; i < rays.size();) {
        const RayKind kind = rays[i].kind;
        run.clear();
        for (; i < rays.size() && rays[i].kind == kind; ++i) run.push_back(rays[i].ray);
        if (kind == RayKind::shadow) {
            blocked.resize(run.size());
            embree.occluded_batch(run, blocked, RayCoherence::coherent);
            sink += blocked[0];
        } else {
            hits.resize(run.size());
            embree.intersect_batch(run, hits,
                                   kind == RayKind::camera ? RayCoherence::coherent
                                                           : RayCoherence::incoherent);
            sink += hits[0].has_value();
        }
    }
    return sink;
}

double replay_batched(const Scene& scene, const std::vector<std::vector<TracedRay>>& log,
                      int threads) {
    tbb::task_arena arena(threads);
    const auto start = std::chrono::steady_clock::now();
    arena.execute([&] {
        tbb::parallel_for(size_t(0), log.size(), [&](size_t t) {
            if (trace_tile_batched(scene.embree(), log[t]) == 0xdeadbeefu) fmt::print(stderr, " ");
        });
    });
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The replay needs every ray in memory. Refuse up front, with the figure, a log that could take
// more than half the machine's memory: past that the kernel's OOM killer, not an error message,
// would end the run.
void check_log_fits(const Scene& scene, const RenderSetup& s) {
    // The first vertex's rays, and for a path two per further vertex, of which a path under
    // roulette makes a handful on average: 8 assumed.
    constexpr double kFurtherVertices = 8;
    const bool path = s.integrator == "path";
    const double rays_per_sample =
        1.0 + s.light_samples + s.bsdf_samples + (path ? 2.0 * kFurtherVertices : 0.0);
    const int spp = s.spp;

    const double bytes = double(scene.camera().width()) * scene.camera().height() * spp *
                         rays_per_sample * sizeof(TracedRay);
    const double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    if (memory > 0 && bytes > 0.5 * memory)
        throw Error(fmt::format("bench keeps every ray for the replay: up to {:.1f} GB here, more "
                                "than half of this machine's {:.1f} GB; lower --spp or "
                                "--resolution",
                                bytes * 1e-9, memory * 1e-9));
}

int run_bench(const BenchArgs& a) {
    RenderSetup s = a.setup;
    s.quiet = true;
    const auto scene = load_scene(s);
    const auto integrator_ptr = make_integrator(s);
    const Integrator& integrator = *integrator_ptr;
    RenderSetup loud = s; // its --spp warning is not quieted
    loud.quiet = a.setup.quiet;
    const auto sampler = make_sampler(loud);
    RenderOptions options = render_options(s);
    sampler->prepare(options.spp, scene->camera().width(), scene->camera().height());
    const int threads = s.threads > 0 ? s.threads : tbb::this_task_arena::max_concurrency();
    options.threads = threads;

    // One untimed render records the rays (and counts them).
    check_log_fits(*scene, s);
    std::vector<std::vector<TracedRay>> log;
    RenderOptions logging = options;
    logging.ray_log = &log;
    Film scratch(scene->camera().width(), scene->camera().height());
    const uint64_t ray_count = render(*scene, integrator, *sampler, scratch, logging).rays;
    uint64_t shading_points = 0; // rays that can end at a vertex: camera and BSDF rays
    for (const auto& tile : log)
        for (const TracedRay& r : tile) shading_points += r.kind != RayKind::shadow;

    // Heap allocations: a render's fixed set-up (film, thread state, the first samples growing
    // the scratch buffers) is the same at 1 spp and at --spp; what grows with the sample count is
    // what shading allocates.
    RenderOptions one_spp = options;
    one_spp.spp = 1;
    start_counting_allocations();
    timed_render(*scene, integrator, *sampler, one_spp);
    const uint64_t allocs_one = stop_counting_allocations();
    start_counting_allocations();
    timed_render(*scene, integrator, *sampler, options);
    const uint64_t allocs = stop_counting_allocations();
    const double per_shading_point = s.spp > 1 ? (double(allocs) - double(allocs_one)) /
                                                     (double(shading_points) * (s.spp - 1) / s.spp)
                                               : 0.0;

    // The three timings alternate, so that load from elsewhere on the machine falls on all of
    // them alike; the best of each counts.
    RenderOptions single = options;
    single.threads = 1;
    double render_seconds = 1e300, raw_seconds = 1e300, batched_seconds = 1e300,
           one_seconds = 1e300;
    for (int r = 0; r < a.repeats; ++r) {
        render_seconds =
            std::min(render_seconds, timed_render(*scene, integrator, *sampler, options));
        raw_seconds = std::min(raw_seconds, replay_raw(*scene, log, threads));
        batched_seconds = std::min(batched_seconds, replay_batched(*scene, log, threads));
        one_seconds = std::min(one_seconds, timed_render(*scene, integrator, *sampler, single));
    }

    const double rays = double(ray_count);
    const double render_rate = rays / render_seconds, raw_rate = rays / raw_seconds;
    const double batched_rate = rays / batched_seconds;
    const double ratio = render_rate / raw_rate, scaling = one_seconds / render_seconds;
    // The part of the render not spent in the traversal the renderer itself asks for.
    const double outside = std::max(0.0, 1.0 - batched_seconds / render_seconds);
    const double camera_samples =
        double(scene->camera().width()) * scene->camera().height() * s.spp;
    if (a.json) {
        nlohmann::json j = {{"scene", s.scene},
                            {"spp", s.spp},
                            {"threads", threads},
                            {"rays", ray_count},
                            {"render_seconds", render_seconds},
                            {"raw_seconds", raw_seconds},
                            {"render_rays_per_second", render_rate},
                            {"raw_rays_per_second", raw_rate},
                            {"render_to_raw_ratio", ratio},
                            {"batched_raw_seconds", batched_seconds},
                            {"batched_raw_rays_per_second", batched_rate},
                            {"render_time_outside_traversal", outside},
                            {"one_thread_seconds", one_seconds},
                            {"thread_scaling", scaling},
                            {"camera_samples_per_second", camera_samples / render_seconds},
                            {"allocations_per_render", allocs},
                            {"allocations_per_render_at_1_spp", allocs_one},
                            {"allocations_per_shading_point", per_shading_point}};
        fmt::print("{}\n", j.dump(2));
        return 0;
    }
    fmt::print("scene {}  {}x{}  {} spp  {}\n", s.scene, scene->camera().width(),
               scene->camera().height(), s.spp, integrator.describe());
    fmt::print("sampler {}\n", sampler->describe());
    fmt::print("rays traced            {:>12}\n", ray_count);
    fmt::print("camera samples/s        {:>9.0f} k  ({} threads)\n",
               camera_samples / render_seconds * 1e-3, threads);
    fmt::print("renderer ({} threads)   {:>9.2f} Mrays/s  ({:.3f} s)\n", threads,
               render_rate * 1e-6, render_seconds);
    fmt::print("raw Embree ({} threads) {:>9.2f} Mrays/s  ({:.3f} s)\n", threads, raw_rate * 1e-6,
               raw_seconds);
    fmt::print("renderer / raw          {:>9.3f}   (target >= 0.6)\n", ratio);
    fmt::print("raw, batched as rendered {:>8.2f} Mrays/s  ({:.3f} s)\n", batched_rate * 1e-6,
               batched_seconds);
    fmt::print("render time outside it  {:>9.0f} %   (shading, sampling, film)\n", 100 * outside);
    fmt::print("renderer, 1 thread      {:>9.2f} Mrays/s  ({:.3f} s)\n", rays / one_seconds * 1e-6,
               one_seconds);
    fmt::print("{} threads / 1 thread    {:>9.3f}x  (target >= 1.8 on 2 threads)\n", threads,
               scaling);
    fmt::print("heap allocations        {:>9}   per render ({} at 1 spp: set-up)\n", allocs,
               allocs_one);
    fmt::print("  per shading point     {:>9.2g}   (target 0)\n", per_shading_point);
    return 0;
}

} // namespace

Run add_bench_command(CLI::App& app) {
    auto args = std::make_shared<BenchArgs>();
    args->setup.spp = 8;
    CLI::App* cmd = app.add_subcommand(
        "bench", "renderer ray rate against raw Embree traversal of the same rays");
    cmd->add_option("scene", args->setup.scene, "a .pbrt file or builtin:NAME")
        ->capture_default_str();
    cmd->add_flag("--json", args->json, "print the figures as JSON");
    cmd->add_option("--repeats", args->repeats, "timed runs of each kind; the best counts")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    add_render_options(*cmd, args->setup);
    return [cmd, args]() -> int {
        if (!*cmd) return -1;
        note_given_options(*cmd, args->setup);
        return run_bench(*args);
    };
}

} // namespace lumis::cli
