// Layered BSDF kernels: ns per eval(), pdf() and sample() of pbrt-v4's coated diffuse with a
// rough coat (the killeroo's roughness 0.15, α = 0.39, over reflectance (0.4, 0.5, 0.4); default
// slab: thickness 0.01, no scattering, maxdepth 10, nsamples 1). Each call is a random walk, so
// these are tens of times a single microfacet lobe's (microfacet_bench.cpp, dielectric_bench.cpp).
#include <benchmark/benchmark.h>

#include "lumis/bsdfs/coated_diffuse.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/warp.h"

namespace {

using namespace lumis;

CoatedDiffuseBsdf rough_coated_diffuse() {
    const MicrofacetDistribution d(MicrofacetType::ggx, roughness_to_alpha(0.15f),
                                   roughness_to_alpha(0.15f));
    return make_coated_diffuse(DielectricBsdf(1.5f, d), Spectrum(0.4f, 0.5f, 0.4f));
}

const Vec3 kWo = normalize(Vec3(0.5f, 0.3f, 0.8f));

void BM_CoatedDiffuseEval(benchmark::State& state) {
    const CoatedDiffuseBsdf b = rough_coated_diffuse();
    Pcg32 rng;
    for (auto _ : state) {
        const Vec3 wi = sample_cosine_hemisphere({rng.next_float(), rng.next_float()});
        benchmark::DoNotOptimize(b.eval(kWo, wi));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CoatedDiffuseEval);

void BM_CoatedDiffusePdf(benchmark::State& state) {
    const CoatedDiffuseBsdf b = rough_coated_diffuse();
    Pcg32 rng;
    for (auto _ : state) {
        const Vec3 wi = sample_cosine_hemisphere({rng.next_float(), rng.next_float()});
        benchmark::DoNotOptimize(b.pdf(kWo, wi));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CoatedDiffusePdf);

void BM_CoatedDiffuseSample(benchmark::State& state) {
    const CoatedDiffuseBsdf b = rough_coated_diffuse();
    Pcg32 rng;
    for (auto _ : state) {
        const float ul = rng.next_float();
        const Vec2 u(rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(b.sample(kWo, ul, u));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CoatedDiffuseSample);

} // namespace
