// Dielectric kernels: ns per sample() and eval_pdf() of the rough dielectric (GGX heitz, α 0.3,
// from outside and from inside) and per sample() of the smooth one, for comparison with the
// conductor's in microfacet_bench.cpp.
#include <benchmark/benchmark.h>

#include "lumis/bsdfs/dielectric.h"
#include "lumis/sampling/rng.h"

namespace {

using namespace lumis;

// Argument: 1 the viewer outside (wo.z > 0), −1 inside.
Vec3 wo_for(int64_t side) { return normalize(Vec3(0.5f, 0.3f, 0.8f * float(side))); }

void BM_DielectricRoughSample(benchmark::State& state) {
    const DielectricBsdf b(1.5f, MicrofacetDistribution(MicrofacetType::ggx, 0.3f, 0.3f));
    const Vec3 wo = wo_for(state.range(0));
    Pcg32 rng;
    for (auto _ : state) {
        const float ul = rng.next_float();
        const Vec2 u(rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(b.sample(wo, ul, u));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DielectricRoughSample)->Arg(1)->Arg(-1);

void BM_DielectricRoughEvalPdf(benchmark::State& state) {
    const DielectricBsdf b(1.5f, MicrofacetDistribution(MicrofacetType::ggx, 0.3f, 0.3f));
    const Vec3 wo = wo_for(state.range(0));
    Pcg32 rng;
    for (auto _ : state) {
        const Vec3 wi = normalize(
            Vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f));
        benchmark::DoNotOptimize(b.eval_pdf(wo, wi));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DielectricRoughEvalPdf)->Arg(1)->Arg(-1);

void BM_DielectricSmoothSample(benchmark::State& state) {
    const DielectricBsdf b(1.5f, MicrofacetDistribution(MicrofacetType::ggx, 0, 0));
    const Vec3 wo = wo_for(state.range(0));
    Pcg32 rng;
    for (auto _ : state) benchmark::DoNotOptimize(b.sample(wo, rng.next_float(), {0.5f, 0.5f}));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DielectricSmoothSample)->Arg(1)->Arg(-1);

} // namespace
