// Texture kernels: ns per evaluation of an image texture through OpenImageIO's texture system
// (a 512² 8-bit sRGB image written to a temporary file, bilinear and EWA filters, zero and
// pixel-sized footprints at random uv) and of a checkerboard, against a constant texture (one
// virtual call: what a textured material pays on top of a constant one).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "lumis/image/image8.h"
#include "lumis/image/png_io.h"
#include "lumis/sampling/rng.h"
#include "lumis/textures/checkerboard_texture.h"
#include "lumis/textures/image_texture.h"

namespace {

using namespace lumis;

std::shared_ptr<const TextureFile> image_file(TextureFilter filter) {
    static const std::string path = [] {
        Image8 im(512, 512);
        for (int y = 0; y < 512; ++y)
            for (int x = 0; x < 512; ++x) im.set(x, y, uint8_t(x), uint8_t(y), uint8_t(x ^ y));
        const std::string p =
            (std::filesystem::temp_directory_path() / "lumis_texture_bench.png").string();
        write_png8(p, im);
        return p;
    }();
    TextureFileOptions o;
    o.filter = filter;
    return std::make_shared<TextureFile>(path, o);
}

template <typename Tex>
void run(benchmark::State& state, const Tex& tex, float footprint) {
    Pcg32 rng;
    TextureEvalContext c;
    c.dudx = c.dvdy = footprint;
    for (auto _ : state) {
        c.uv = {rng.next_float(), rng.next_float()};
        benchmark::DoNotOptimize(tex.evaluate(c));
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_ImageTextureBilinear(benchmark::State& state) {
    run(state, ImageTexture<Rgb>(image_file(TextureFilter::bilinear), {}),
        float(state.range(0)) / 512);
}
BENCHMARK(BM_ImageTextureBilinear)->Arg(0)->Arg(1)->Arg(8);

void BM_ImageTextureEwa(benchmark::State& state) {
    run(state, ImageTexture<Rgb>(image_file(TextureFilter::ewa), {}), float(state.range(0)) / 512);
}
BENCHMARK(BM_ImageTextureEwa)->Arg(0)->Arg(1)->Arg(8);

void BM_CheckerboardTexture(benchmark::State& state) {
    const CheckerboardTexture<Rgb> t(TextureMapping2D::uv(8, 8, 0, 0), constant_texture(Rgb(1.0f)),
                                     constant_texture(Rgb(0.0f)));
    run(state, t, 0.001f);
}
BENCHMARK(BM_CheckerboardTexture);

void BM_ConstantTexture(benchmark::State& state) {
    const std::shared_ptr<const SpectrumTexture> t = constant_texture(Rgb(0.5f));
    run(state, *t, 0);
}
BENCHMARK(BM_ConstantTexture);

} // namespace
