// Microfacet kernels: ns per visible-normal draw for each (distribution, VndfMethod), per
// conductor sample() and eval_pdf(), beside Lambert's sample() (issue 7's target: GGX
// visible-normal sampling costs at most 3× Lambert sampling).
#include <vector>

#include <benchmark/benchmark.h>

#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/microfacet.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/warp.h"

namespace {

using namespace lumis;

const Vec3 kWo = normalize(Vec3(0.5f, 0.3f, 0.8f)); // θo ≈ 36°
constexpr float kAlpha = 0.3f;

void BM_LambertSample(benchmark::State& state) {
    const Lambert lambert(Spectrum(0.5f));
    Pcg32 rng;
    for (auto _ : state) {
        const Vec2 u(rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(lambert.sample(kWo, 0.5f, u));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LambertSample);

// Arguments: distribution (0 ggx, 1 beckmann), VndfMethod (0 full … 3 bounded).
void BM_SampleWm(benchmark::State& state) {
    const auto type = MicrofacetType(state.range(0));
    const auto method = VndfMethod(state.range(1));
    const MicrofacetDistribution d(type, kAlpha, kAlpha, method);
    Pcg32 rng;
    for (auto _ : state) {
        const Vec2 u(rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(d.sample_wm(kWo, u));
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(std::string(microfacet_type_name(type)) + " " +
                   std::string(vndf_method_name(method)));
}
BENCHMARK(BM_SampleWm)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({0, 3})
    ->Args({1, 0})
    ->Args({1, 1});

void BM_ConductorSample(benchmark::State& state) {
    const auto type = MicrofacetType(state.range(0));
    const auto method = VndfMethod(state.range(1));
    const ConductorBsdf b(MicrofacetDistribution(type, kAlpha, kAlpha, method),
                          Spectrum(0.18f, 0.42f, 1.37f), Spectrum(3.42f, 2.35f, 1.77f));
    Pcg32 rng;
    for (auto _ : state) {
        const Vec2 u(rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(b.sample(kWo, 0.5f, u));
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(std::string(microfacet_type_name(type)) + " " +
                   std::string(vndf_method_name(method)));
}
BENCHMARK(BM_ConductorSample)->Args({0, 1})->Args({0, 2})->Args({0, 3})->Args({1, 1});

// eval_pdf at directions drawn beforehand from the lobe, as MIS calls it at a light sample.
void BM_ConductorEvalPdf(benchmark::State& state) {
    const auto type = MicrofacetType(state.range(0));
    const ConductorBsdf b(MicrofacetDistribution(type, kAlpha, kAlpha, VndfMethod::heitz),
                          Spectrum(0.18f, 0.42f, 1.37f), Spectrum(3.42f, 2.35f, 1.77f));
    Pcg32 rng;
    std::vector<Vec3> wis;
    while (wis.size() < 1024)
        if (const auto s = b.sample(kWo, 0.5f, {rng.next_float(), rng.next_float()}))
            wis.push_back(s->wi);
    size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(b.eval_pdf(kWo, wis[k]));
        k = (k + 1) % wis.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(std::string(microfacet_type_name(type)));
}
BENCHMARK(BM_ConductorEvalPdf)->Arg(0)->Arg(1);

} // namespace
