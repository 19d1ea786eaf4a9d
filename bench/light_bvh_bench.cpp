// Light selection at many lights: ns per choice (sample) and per pmf query through the light BVH
// against power selection's alias table, and the BVH's build time, for N emitting triangles
// scattered over a slab above the receivers (the shape of builtin:many-lights); 8 lights for the
// cost of a handful.
#include <map>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "lumis/geometry/triangle.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/lights/light_bvh.h"
#include "lumis/lights/light_sampler.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/warp.h"

namespace {

using namespace lumis;

struct ManyLights {
    std::vector<std::unique_ptr<Light>> owned;
    std::vector<const Light*> ptrs;
    std::vector<Receiver> receivers;

    explicit ManyLights(int n) {
        Pcg32 rng(7, 3);
        auto mesh = std::make_shared<TriangleMesh>();
        for (int i = 0; i < n; ++i) {
            const Vec3 c(20 * rng.next_float() - 10, 2 + rng.next_float(),
                         20 * rng.next_float() - 10);
            for (int k = 0; k < 3; ++k) {
                mesh->indices.push_back(uint32_t(mesh->positions.size()));
                mesh->positions.push_back(
                    c + 0.05f * sample_uniform_sphere({rng.next_float(), rng.next_float()}));
            }
        }
        mesh->compute_face_normals();
        for (int i = 0; i < n; ++i) {
            owned.push_back(std::make_unique<DiffuseAreaLight>(
                std::make_shared<Triangle>(mesh, uint32_t(i)), Rgb(0.1f + 10 * rng.next_float()),
                AreaSampling::area, false));
            ptrs.push_back(owned.back().get());
        }
        for (int i = 0; i < 1024; ++i)
            receivers.push_back(
                {{20 * rng.next_float() - 10, 0, 20 * rng.next_float() - 10}, {0, 1, 0}});
    }
};

// Built once per count (8: "a handful", 1000, 10000).
const ManyLights& lights(int n) {
    static std::map<int, std::unique_ptr<const ManyLights>> built;
    auto& l = built[n];
    if (!l) l = std::make_unique<const ManyLights>(n);
    return *l;
}

void select(benchmark::State& state, LightSelection selection) {
    const ManyLights& l = lights(int(state.range(0)));
    const LightSampler sampler(l.ptrs, selection);
    Pcg32 rng;
    size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(sampler.sample(l.receivers[k], rng.next_float()));
        k = (k + 1) % l.receivers.size();
    }
    state.SetItemsProcessed(state.iterations());
}

void pmf(benchmark::State& state, LightSelection selection) {
    const ManyLights& l = lights(int(state.range(0)));
    const LightSampler sampler(l.ptrs, selection);
    Pcg32 rng;
    size_t k = 0;
    for (auto _ : state) {
        const uint32_t light = rng.next_u32() % uint32_t(l.ptrs.size());
        benchmark::DoNotOptimize(sampler.pmf(l.receivers[k], light));
        k = (k + 1) % l.receivers.size();
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_LightSelectBvh(benchmark::State& s) { select(s, LightSelection::bvh); }
void BM_LightSelectPower(benchmark::State& s) { select(s, LightSelection::power); }
void BM_LightPmfBvh(benchmark::State& s) { pmf(s, LightSelection::bvh); }
void BM_LightPmfPower(benchmark::State& s) { pmf(s, LightSelection::power); }
BENCHMARK(BM_LightSelectBvh)->Arg(8)->Arg(1000)->Arg(10000);
BENCHMARK(BM_LightSelectPower)->Arg(8)->Arg(1000)->Arg(10000);
BENCHMARK(BM_LightPmfBvh)->Arg(8)->Arg(1000)->Arg(10000);
BENCHMARK(BM_LightPmfPower)->Arg(1000)->Arg(10000);

void BM_LightBvhBuild(benchmark::State& state) {
    const ManyLights& l = lights(int(state.range(0)));
    int depth = 0;
    for (auto _ : state) depth = LightBvh(l.ptrs).depth();
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.counters["depth"] = depth;
}
BENCHMARK(BM_LightBvhBuild)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

} // namespace
