// ns per 2D sample of every sampler of the registry (default randomization), through the
// Sampler interface as the path integrator uses it: start_pixel_sample once per sample, then
// the film position and 7 further 2D requests (a path of a few vertices); items = 8 2D
// samples. Pixels cycle over a 64 × 64 image at 16 spp, so the global samplers pay their
// per-sample index computation at every start, as in a render.
#include <string>

#include <benchmark/benchmark.h>

#include "lumis/samplers/pmj02_sequence.h"
#include "lumis/samplers/samplers.h"

namespace {

void BM_Sampler2d(benchmark::State& state, const std::string& name) {
    auto sampler = lumis::make_sampler(name, "", 7);
    sampler->prepare(16, 64, 64);
    uint32_t k = 0;
    for (auto _ : state) {
        const int pixel = int(k >> 4) & 4095;
        sampler->start_pixel_sample({pixel & 63, pixel >> 6}, k & 15u);
        benchmark::DoNotOptimize(sampler->get_pixel2d());
        for (int r = 0; r < 7; ++r) {
            benchmark::DoNotOptimize(sampler->get2d());
        }
        ++k;
    }
    state.SetItemsProcessed(state.iterations() * 8);
}

const bool kRegistered = [] {
    for (const std::string& name : lumis::sampler_names())
        benchmark::RegisterBenchmark(("BM_Sampler2d/" + name).c_str(),
                                     [name](benchmark::State& s) { BM_Sampler2d(s, name); });
    return true;
}();

// The start-up cost of pmj02: its pool of kPmj02Sets sequences of kPmj02SetSize points, built
// when the sampler is made (samplers/pmj02_sequence.h).
void BM_Pmj02Pool(benchmark::State& state) {
    uint64_t seed = 0;
    for (auto _ : state) benchmark::DoNotOptimize(lumis::make_sampler("pmj02", "", seed++));
}
BENCHMARK(BM_Pmj02Pool)->Unit(benchmark::kMillisecond);

// One pmj02 sequence of 4096 points.
void BM_Pmj02Sequence(benchmark::State& state) {
    uint64_t seed = 0;
    for (auto _ : state) benchmark::DoNotOptimize(lumis::pmj02_sequence(4096, seed++));
    state.SetItemsProcessed(state.iterations() * 4096);
}
BENCHMARK(BM_Pmj02Sequence)->Unit(benchmark::kMillisecond);

} // namespace
