// Microfacet kernels: ns per visible-normal draw for each (distribution, VndfMethod), to set
// beside Lambert's whole sample() in bsdf_bench.cpp (issue 7's target: GGX visible-normal
// sampling costs at most 3× Lambert sampling). Whole BSDFs are in bsdf_bench.cpp.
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

} // namespace
