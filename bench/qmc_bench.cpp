// ns per sample of the quasi-Monte Carlo building blocks (samplers/radical_inverse.h,
// sobol_matrices.h, owen_scramble.h, sobol_02.h), next to PCG32's next_float, the independent
// sampler's generator. Each iteration produces one 1D value (sobol_02: one 2D point), index
// advancing, so the timings include the per-index work (digit loops, set bits) of a real run.
#include <cstdint>

#include <benchmark/benchmark.h>

#include "lumis/samplers/owen_scramble.h"
#include "lumis/samplers/radical_inverse.h"
#include "lumis/samplers/sobol_02.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/sampling/rng.h"

namespace {

using namespace lumis;

void BM_Pcg32NextFloat(benchmark::State& state) {
    Pcg32 rng;
    for (auto _ : state) benchmark::DoNotOptimize(rng.next_float());
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Pcg32NextFloat);

// Radical inverse in base 2 (bit reversal), 3 and 8161 (the 1024th prime), unscrambled.
void BM_RadicalInverse(benchmark::State& state) {
    const auto base = uint32_t(state.range(0));
    uint64_t a = 0;
    for (auto _ : state) benchmark::DoNotOptimize(radical_inverse(base, a++ & 0xfffff));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RadicalInverse)->Arg(2)->Arg(3)->Arg(8161);

void BM_RadicalInversePermuted(benchmark::State& state) {
    const DigitPermutations perms(uint32_t(state.range(0)), 7);
    uint64_t a = 0;
    for (auto _ : state) benchmark::DoNotOptimize(scrambled_radical_inverse(a++ & 0xfffff, perms));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RadicalInversePermuted)->Arg(2)->Arg(3)->Arg(8161);

void BM_RadicalInverseOwen(benchmark::State& state) {
    const auto base = uint32_t(state.range(0));
    uint64_t a = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(owen_scrambled_radical_inverse(base, a++ & 0xfffff, 7));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RadicalInverseOwen)->Arg(2)->Arg(3)->Arg(13)->Arg(8161);

// Sobol' in dimension 5 (a typical path dimension), indices below 2^20.
template <typename R>
void sobol_loop(benchmark::State& state, R randomize) {
    uint32_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(sobol_sample(i++ & 0xfffff, 5, randomize));
    state.SetItemsProcessed(state.iterations());
}
void BM_SobolPlain(benchmark::State& state) { sobol_loop(state, NoRandomizer{}); }
void BM_SobolXor(benchmark::State& state) { sobol_loop(state, XorRandomizer{0x9e3779b9u}); }
void BM_SobolOwen(benchmark::State& state) { sobol_loop(state, OwenRandomizer{0x9e3779b9u}); }
void BM_SobolFastOwen(benchmark::State& state) {
    sobol_loop(state, FastOwenRandomizer{0x9e3779b9u});
}
BENCHMARK(BM_SobolPlain);
BENCHMARK(BM_SobolXor);
BENCHMARK(BM_SobolOwen);
BENCHMARK(BM_SobolFastOwen);

// One shuffled, Owen-scrambled 2D point (two dimensions, an index shuffle).
void BM_Sobol02Point(benchmark::State& state) {
    const Sobol02 seq(7);
    uint32_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(seq(i++ & 0xfffff));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Sobol02Point);

} // namespace
