// Light sampling: ns per sample_li for every light type and sampling mode, seen from receivers
// under the light; and for the environment map, the cost of building its distribution against
// the cost of reading its file (the target: building takes less time than reading).
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "lumis/geometry/disk.h"
#include "lumis/geometry/rectangle.h"
#include "lumis/geometry/sphere.h"
#include "lumis/geometry/triangle.h"
#include "lumis/image/image_io.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/lights/distant_light.h"
#include "lumis/lights/image_environment.h"
#include "lumis/lights/point_light.h"
#include "lumis/lights/procedural_sky.h"
#include "lumis/lights/spot_light.h"
#include "lumis/sampling/rng.h"

namespace {

using namespace lumis;

const SampledWavelengths kRgb = SampledWavelengths::rgb();

// Receivers on a floor under the lights, normals up.
std::vector<Receiver> receivers() {
    std::vector<Receiver> r;
    Pcg32 rng(3, 1);
    for (int i = 0; i < 256; ++i)
        r.push_back({{4 * rng.next_float() - 2, 0, 4 * rng.next_float() - 2}, {0, 1, 0}});
    return r;
}

void run(benchmark::State& state, const Light& light) {
    const auto refs = receivers();
    Pcg32 rng(5, 2);
    size_t i = 0;
    for (auto _ : state) {
        const auto ls =
            light.sample_li(refs[i++ & 255], {rng.next_float(), rng.next_float()}, kRgb);
        benchmark::DoNotOptimize(ls);
    }
}

std::shared_ptr<const Triangle> big_triangle() {
    auto m = std::make_shared<TriangleMesh>();
    m->positions = {{-1, 1, -1}, {1, 1, -1}, {0, 1, 1}};
    m->indices = {0, 1, 2};
    return std::make_shared<Triangle>(m, 0);
}

void BM_TriangleLight(benchmark::State& state) {
    const auto mode = AreaSampling(state.range(0));
    run(state, DiffuseAreaLight(big_triangle(), Rgb(1), mode, true));
    state.SetLabel(std::string(area_sampling_name(mode)));
}
BENCHMARK(BM_TriangleLight)
    ->Arg(int(AreaSampling::area))
    ->Arg(int(AreaSampling::solid_angle))
    ->Arg(int(AreaSampling::projected));

void BM_SphereLight(benchmark::State& state) {
    const auto mode = AreaSampling(state.range(0));
    run(state, DiffuseAreaLight(std::make_shared<Sphere>(Vec3(0, 2, 0), 0.5f), Rgb(1), mode));
    state.SetLabel(std::string(area_sampling_name(mode)));
}
BENCHMARK(BM_SphereLight)->Arg(int(AreaSampling::area))->Arg(int(AreaSampling::solid_angle));

// A 2 × 2 rectangle and a disk of radius 1 at height 1 over the receivers, facing them.
void BM_RectangleLight(benchmark::State& state) {
    const auto mode = AreaSampling(state.range(0));
    run(state,
        DiffuseAreaLight(std::make_shared<Rectangle>(Vec3(-1, 1, -1), Vec3(2, 0, 0), Vec3(0, 0, 2)),
                         Rgb(1), mode, true));
    state.SetLabel(std::string(area_sampling_name(mode)));
}
BENCHMARK(BM_RectangleLight)
    ->Arg(int(AreaSampling::area))
    ->Arg(int(AreaSampling::solid_angle))
    ->Arg(int(AreaSampling::projected));

void BM_DiskLight(benchmark::State& state) {
    const auto mode = AreaSampling(state.range(0));
    run(state,
        DiffuseAreaLight(std::make_shared<Disk>(Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(1, 0, 0), 1.0f),
                         Rgb(1), mode));
    state.SetLabel(std::string(area_sampling_name(mode)));
}
BENCHMARK(BM_DiskLight)->Arg(int(AreaSampling::area))->Arg(int(AreaSampling::solid_angle));

void BM_PointLight(benchmark::State& state) { run(state, PointLight({0, 2, 0}, Rgb(1))); }
BENCHMARK(BM_PointLight);
void BM_SpotLight(benchmark::State& state) {
    run(state, SpotLight({0, 2, 0}, {0, -1, 0}, Rgb(1), 60, 10));
}
BENCHMARK(BM_SpotLight);
void BM_DistantLight(benchmark::State& state) { run(state, DistantLight({0, -1, 0.3f}, Rgb(1))); }
BENCHMARK(BM_DistantLight);

// A 2048 × 1024 map (the procedural sky at that size), each --env-sampling mode.
const Image& big_sky() {
    static const Image sky = make_procedural_sky({2048, 1024});
    return sky;
}

void BM_EnvironmentMap(benchmark::State& state) {
    const auto mode = EnvSampling(state.range(0));
    const ImageEnvironment env(big_sky(), EnvLayout::latlong, Transform::rotate(-90, {1, 0, 0}), 1,
                               mode);
    run(state, env);
    state.SetLabel(std::string(env_sampling_name(mode)) + ", 2048x1024");
}
BENCHMARK(BM_EnvironmentMap)
    ->Arg(int(EnvSampling::uniform))
    ->Arg(int(EnvSampling::cosine))
    ->Arg(int(EnvSampling::image))
    ->Arg(int(EnvSampling::compensated));

// Building the distribution of the shared 1k map, against reading it.
const std::string kMap = std::string(LUMIS_SHARED_DIR) + "/envmaps/venice_sunset_1k.hdr";

void BM_EnvironmentRead(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(read_image(kMap));
    state.SetLabel("read venice_sunset_1k.hdr");
}
BENCHMARK(BM_EnvironmentRead)->Unit(benchmark::kMillisecond);

void BM_EnvironmentBuild(benchmark::State& state) {
    const Image map = read_image(kMap);
    for (auto _ : state)
        benchmark::DoNotOptimize(
            ImageEnvironment(map, EnvLayout::latlong, {}, 1, EnvSampling::image));
    state.SetLabel("build the image distribution of the same map");
}
BENCHMARK(BM_EnvironmentBuild)->Unit(benchmark::kMillisecond);

} // namespace
