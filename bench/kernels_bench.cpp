// Kernel throughput: samples per second of the warps, BSDF sampling and light sampling.
// Whole-render speed against raw Embree is `lumis bench` (apps/lumis/bench_command.cpp).
#include <vector>

#include <benchmark/benchmark.h>

#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/phong.h"
#include "lumis/geometry/sphere.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/warp.h"

namespace {

using namespace lumis;

void BM_CosineHemisphere(benchmark::State& state) {
    Pcg32 rng;
    for (auto _ : state) {
        const Vec2 u(rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(sample_cosine_hemisphere(u));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CosineHemisphere);

void BM_PhongSample(benchmark::State& state) {
    const Phong phong(Spectrum(0.5f), float(state.range(0)));
    const Vec3 wo = normalize(Vec3(0.3f, 0.1f, 0.9f));
    Pcg32 rng;
    for (auto _ : state) {
        const Vec2 u(rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(phong.sample(wo, 0.5f, u));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PhongSample)->Arg(10)->Arg(1000)->Arg(80000);

// eval_pdf at directions inside the lobe, as MIS calls it at a light sample (the directions are
// drawn beforehand, so that only eval_pdf is timed).
void BM_PhongEvalPdf(benchmark::State& state) {
    const float n = float(state.range(0));
    const Phong phong(Spectrum(0.5f), n);
    const Vec3 wo = normalize(Vec3(0.3f, 0.1f, 0.9f));
    const Frame lobe(Vec3(-wo.x, -wo.y, wo.z));
    Pcg32 rng;
    std::vector<Vec3> wis(1024);
    for (Vec3& wi : wis)
        wi = lobe.to_world(sample_power_cosine({rng.next_float(), rng.next_float()}, n));
    size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(phong.eval_pdf(wo, wis[k]));
        k = (k + 1) % wis.size();
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PhongEvalPdf)->Arg(10)->Arg(1000)->Arg(80000);

void BM_SphereLightSample(benchmark::State& state) {
    const AreaSampling mode = state.range(0) ? AreaSampling::solid_angle : AreaSampling::area;
    const DiffuseAreaLight light(std::make_shared<Sphere>(Vec3(0, 0, 3), 0.5f), Rgb(1.0f), mode);
    const Receiver ref{{0, 0, 0}, {0, 0, 1}};
    Pcg32 rng;
    for (auto _ : state) {
        const Vec2 u(rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(light.sample_li(ref, u, SampledWavelengths::rgb()));
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(std::string(area_sampling_name(mode)));
}
BENCHMARK(BM_SphereLightSample)->Arg(0)->Arg(1);

} // namespace
