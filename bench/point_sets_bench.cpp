// The point-set lab's kernels: generating each registered set of 1024 and 4096 points, and the
// periodogram of 4096 points over a 256² frequency grid (the target: under 2 s on one
// core), with the O(N²) measures next to it.
#include <string>

#include <benchmark/benchmark.h>

#include "lumis/samplers/discrepancy.h"
#include "lumis/samplers/point_sets.h"
#include "lumis/samplers/point_spectrum.h"

namespace {

using namespace lumis;

void BM_GeneratePointSet(benchmark::State& state, std::string name) {
    const PointSetGenerator g = make_point_set(name);
    uint64_t seed = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(g({uint32_t(state.range(0)), seed++, {0, 1}, {}}));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void register_generators() {
    for (const PointSetInfo& info : point_set_infos())
        benchmark::RegisterBenchmark(("BM_Generate/" + std::string(info.name)).c_str(),
                                     BM_GeneratePointSet, std::string(info.name))
            ->Arg(1024)
            ->Arg(4096)
            ->Unit(benchmark::kMillisecond);
}
const int kRegistered = (register_generators(), 0);

void BM_Periodogram(benchmark::State& state) {
    const auto points = make_point_set("independent")({uint32_t(state.range(0)), 1, {0, 1}, {}});
    for (auto _ : state) {
        Periodogram p(int(state.range(1)));
        p.add(points);
        benchmark::DoNotOptimize(p.at(1, 1));
    }
}
BENCHMARK(BM_Periodogram)->Args({4096, 256})->Args({1024, 128})->Unit(benchmark::kMillisecond);

void BM_StarDiscrepancy(benchmark::State& state) {
    const auto points = make_point_set("sobol")({uint32_t(state.range(0)), 1, {0, 1}, {}});
    for (auto _ : state) benchmark::DoNotOptimize(star_discrepancy(points));
}
BENCHMARK(BM_StarDiscrepancy)->Arg(4096)->Unit(benchmark::kMillisecond);

void BM_L2StarDiscrepancy(benchmark::State& state) {
    const auto points = make_point_set("sobol")({uint32_t(state.range(0)), 1, {0, 1}, {}});
    for (auto _ : state) benchmark::DoNotOptimize(l2_star_discrepancy(points));
}
BENCHMARK(BM_L2StarDiscrepancy)->Arg(4096)->Unit(benchmark::kMillisecond);

} // namespace
