// The cost of a ray against bilinear patches (Embree user geometry calling Reshetov's
// intersection, geometry/bilinear_patch.h) and against the same patches as two triangles each
// (Embree's own triangles): a 64 × 64 grid of patches over [−1, 1]², curved (z = 0.3 xy: no patch
// is planar) or flat, hit by 4096 random rays from above (closest hit, one ray at a time, and as
// one incoherent batch). items/s is rays per second. docs/pbrt-v4.md reports the ratios:
// `lumis_bench_kernels --benchmark_filter=BilinearPatch`.
#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <vector>

#include "lumis/geometry/bilinear_patch.h"
#include "lumis/geometry/embree_scene.h"
#include "lumis/geometry/triangle_mesh.h"
#include "lumis/sampling/rng.h"

namespace {

using namespace lumis;

constexpr int kGrid = 64;

BilinearPatchMesh grid(float curvature) {
    BilinearPatchMesh m;
    for (int j = 0; j <= kGrid; ++j)
        for (int i = 0; i <= kGrid; ++i) {
            const float x = -1 + 2.0f * float(i) / kGrid, y = -1 + 2.0f * float(j) / kGrid;
            m.positions.push_back({x, y, curvature * x * y});
        }
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const uint32_t a = uint32_t(j * (kGrid + 1) + i);
            m.indices.insert(m.indices.end(), {a, a + 1, a + kGrid + 1, a + kGrid + 2});
        }
    return m;
}

TriangleMesh as_triangles(const BilinearPatchMesh& m) {
    TriangleMesh t;
    t.positions = m.positions;
    for (size_t q = 0; q < m.patch_count(); ++q) {
        const uint32_t* v = &m.indices[4 * q];
        t.indices.insert(t.indices.end(), {v[0], v[1], v[3], v[0], v[3], v[2]});
    }
    return t;
}

std::vector<Ray> rays() {
    Pcg32 rng(5, 5);
    std::vector<Ray> r;
    for (int i = 0; i < 4096; ++i) {
        const Vec3 o(2 * rng.next_float() - 1, 2 * rng.next_float() - 1, 3);
        const Vec3 to(1.8f * rng.next_float() - 0.9f, 1.8f * rng.next_float() - 0.9f, 0);
        r.push_back({o, to - o});
    }
    return r;
}

void run(benchmark::State& state, const EmbreeScene& scene, bool batch) {
    const std::vector<Ray> rs = rays();
    std::vector<std::optional<GeometryHit>> hits(rs.size());
    size_t found = 0;
    for (auto _ : state) {
        if (batch) {
            scene.intersect_batch(rs, hits, RayCoherence::incoherent);
            for (const auto& h : hits) found += h.has_value();
        } else {
            for (const Ray& r : rs) found += scene.intersect(r).has_value();
        }
    }
    benchmark::DoNotOptimize(found);
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(rs.size()));
}

void BM_BilinearPatchRays(benchmark::State& state) {
    EmbreeScene scene;
    scene.add_patches(std::make_shared<const BilinearPatchMesh>(grid(state.range(0) * 0.3f)));
    scene.commit();
    run(state, scene, state.range(1) != 0);
}

void BM_BilinearPatchAsTriangles(benchmark::State& state) {
    EmbreeScene scene;
    scene.add_mesh(as_triangles(grid(state.range(0) * 0.3f)));
    scene.commit();
    run(state, scene, state.range(1) != 0);
}

// Args: {curved, batch}.
BENCHMARK(BM_BilinearPatchRays)->Args({1, 0})->Args({1, 1})->Args({0, 0})->Args({0, 1});
BENCHMARK(BM_BilinearPatchAsTriangles)->Args({1, 0})->Args({1, 1})->Args({0, 0})->Args({0, 1});

} // namespace
