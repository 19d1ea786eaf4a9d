// Procedural texture kernels: ns per evaluation of Perlin noise and of pbrt-v4's noise textures
// at random points of [0, 64)³, with a zero footprint (every octave: fbm and wrinkled at
// pbrt-v4's default 8) and with a footprint of 1/16 (3 octaves resolved, the rest left out).
#include <benchmark/benchmark.h>

#include "lumis/sampling/rng.h"
#include "lumis/textures/dots_texture.h"
#include "lumis/textures/marble_texture.h"
#include "lumis/textures/noise.h"
#include "lumis/textures/noise_textures.h"

namespace {

using namespace lumis;

template <typename Tex>
void run(benchmark::State& state, const Tex& tex) {
    Pcg32 rng;
    TextureEvalContext c;
    c.dpdx = Vec3(1.0f / float(state.range(0)), 0, 0); // range 0: none
    if (state.range(0) == 0) c.dpdx = {};
    for (auto _ : state) {
        c.p = 64.0f * Vec3(rng.next_float(), rng.next_float(), rng.next_float());
        c.uv = {c.p.x, c.p.y};
        benchmark::DoNotOptimize(tex.evaluate(c));
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_PerlinNoise(benchmark::State& state) {
    Pcg32 rng;
    for (auto _ : state) {
        const Vec3 p = 64.0f * Vec3(rng.next_float(), rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(perlin_noise(p));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PerlinNoise);

void BM_FBmTexture(benchmark::State& state) { run(state, FBmTexture({}, 8, 0.5f)); }
BENCHMARK(BM_FBmTexture)->Arg(0)->Arg(16);

void BM_WrinkledTexture(benchmark::State& state) { run(state, WrinkledTexture({}, 8, 0.5f)); }
BENCHMARK(BM_WrinkledTexture)->Arg(0)->Arg(16);

void BM_WindyTexture(benchmark::State& state) { run(state, WindyTexture({})); }
BENCHMARK(BM_WindyTexture)->Arg(0);

void BM_MarbleTexture(benchmark::State& state) { run(state, MarbleTexture({}, 8, 0.5f, 1, 0.2f)); }
BENCHMARK(BM_MarbleTexture)->Arg(0);

void BM_DotsTexture(benchmark::State& state) {
    run(state, DotsTexture<Rgb>({}, constant_texture(Rgb(1.0f)), constant_texture(Rgb(0.0f))));
}
BENCHMARK(BM_DotsTexture)->Arg(0);

} // namespace
