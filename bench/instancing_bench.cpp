// ObjectInstance at scale: 10⁴ instances of a 10³-triangle object (a torus), written as a pbrt-v4
// file by the benchmark itself, loaded and rendered (path tracing, depth 3, 160×120 at 8 spp, both
// threads). Reported: load and render seconds, the triangles the scene stores and the process's
// peak resident memory (run this benchmark alone, in its own process, for that figure to be its
// own: `lumis_bench_kernels --benchmark_filter=PbrtInstances`). The scene file is left in the
// temporary directory, so that `lumis render` can be timed on it as well.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/sampling/rng.h"
#include "lumis/scene/scene.h"
#include "lumis/scene/scene_loader.h"

namespace {

using namespace lumis;

constexpr int kRings = 25, kSegments = 20; // 2 · 25 · 20 = 10³ triangles
constexpr int kGrid = 100;                 // 100 × 100 = 10⁴ instances

// A torus of radii 1 and 0.35 about +z, with vertex normals.
std::string torus_text() {
    std::string p, n, idx;
    for (int i = 0; i < kRings; ++i)
        for (int j = 0; j < kSegments; ++j) {
            const double a = 2 * M_PI * i / kRings, b = 2 * M_PI * j / kSegments;
            const double cx = std::cos(a), cy = std::sin(a);
            p += fmt::format("{:.6f} {:.6f} {:.6f} ", (1 + 0.35 * std::cos(b)) * cx,
                             (1 + 0.35 * std::cos(b)) * cy, 0.35 * std::sin(b));
            n += fmt::format("{:.6f} {:.6f} {:.6f} ", std::cos(b) * cx, std::cos(b) * cy,
                             std::sin(b));
            const int i1 = (i + 1) % kRings, j1 = (j + 1) % kSegments;
            const int v00 = i * kSegments + j, v10 = i1 * kSegments + j, v01 = i * kSegments + j1,
                      v11 = i1 * kSegments + j1;
            idx += fmt::format("{} {} {} {} {} {} ", v00, v10, v11, v00, v11, v01);
        }
    return fmt::format("  Shape \"trianglemesh\" \"point3 P\" [ {}]\n    \"normal N\" [ {}]\n"
                       "    \"integer indices\" [ {}]\n",
                       p, n, idx);
}

std::string instances_scene() {
    std::string s = "LookAt 150 -60 90  150 150 0  0 0 1\nCamera \"perspective\" \"float fov\" 40\n"
                    "Sampler \"independent\"\nWorldBegin\n"
                    "LightSource \"distant\" \"point3 from\" [ 1 -1 3 ] \"rgb L\" [ 3 3 3 ]\n"
                    "LightSource \"infinite\" \"rgb L\" [ 0.3 0.3 0.4 ]\n"
                    "Shape \"trianglemesh\" \"point3 P\" [ -10 -10 -0.4 310 -10 -0.4 310 310 -0.4 "
                    "-10 310 -0.4 ] \"integer indices\" [ 0 1 2 0 2 3 ]\n"
                    "ObjectBegin \"torus\"\n  Material \"diffuse\" \"rgb reflectance\" [ 0.7 0.4 "
                    "0.2 ]\n" +
                    torus_text() + "ObjectEnd\n";
    Pcg32 rng(11, 3);
    for (int y = 0; y < kGrid; ++y)
        for (int x = 0; x < kGrid; ++x)
            s += fmt::format("AttributeBegin Translate {} {} 0 Rotate {:.2f} {:.3f} {:.3f} 1 "
                             "ObjectInstance \"torus\" AttributeEnd\n",
                             3 * x, 3 * y, 360 * rng.next_float(), rng.next_float() - 0.5f,
                             rng.next_float() - 0.5f);
    return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_PbrtInstances(benchmark::State& state) {
    const std::string path =
        (std::filesystem::temp_directory_path() / "lumis_bench_instances.pbrt").string();
    std::ofstream(path) << instances_scene();
    double load = 0, render_s = 0, triangles = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        LoadedScene loaded = load_scene(path, {});
        load += seconds_since(t0);
        triangles = double(loaded.scene->embree().triangle_count());
        loaded.scene->set_resolution(160, 120);
        const PathIntegrator integrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 3});
        Film film(160, 120);
        RenderOptions ro;
        ro.spp = 8;
        ro.threads = 2;
        const auto t1 = std::chrono::steady_clock::now();
        render(*loaded.scene, integrator, IndependentSampler(1), film, ro);
        render_s += seconds_since(t1);
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double n = double(state.iterations());
    state.counters["load_s"] = load / n;
    state.counters["render_s"] = render_s / n;
    state.counters["peak_rss_MB"] = double(usage.ru_maxrss) / 1024;
    state.counters["triangles"] = triangles;
}
BENCHMARK(BM_PbrtInstances)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace
