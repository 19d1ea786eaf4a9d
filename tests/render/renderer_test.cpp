// The renderer: determinism across threads and seeds, technique layers, interruption, and the
// thesis' result on the built-in Veach scene.
#include <gtest/gtest.h>

#include "lumis/image/metrics.h"
#include "lumis/render/direct_integrator.h"
#include "lumis/render/interrupt.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/builtin_scenes.h"
#include "render/sample_recipe.h"

namespace lumis {
namespace {

struct Result {
    Image mean;
    std::vector<NamedLayer> layers;
    RenderStats stats;
};

Result render_veach(int w, int h, int spp, uint64_t seed, int threads, DirectOptions opt = {},
                    SceneOptions scene_options = {}) {
    auto scene = make_veach_mis_scene(scene_options);
    scene->set_resolution(w, h);
    const DirectIntegrator integrator(opt);
    Film film(w, h, technique_channel_names());
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = threads;
    const RenderStats stats = render(*scene, integrator, IndependentSampler(seed), film, ro);
    return {film.mean(), film.technique_layers(), stats};
}

bool identical(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() && a.pixels() == b.pixels();
}

TEST(Renderer, BitIdenticalForAnyThreadCountAndSameSeed) {
    const Result one = render_veach(96, 64, 5, 42, 1);
    const Result two = render_veach(96, 64, 5, 42, 2);
    const Result again = render_veach(96, 64, 5, 42, 2);
    const Result other = render_veach(96, 64, 5, 43, 2);
    EXPECT_TRUE(identical(one.mean, two.mean));
    EXPECT_TRUE(identical(two.mean, again.mean));
    EXPECT_FALSE(identical(two.mean, other.mean));
    EXPECT_EQ(one.stats.camera_samples, 96u * 64u * 5u);
    EXPECT_EQ(one.stats.rays, two.stats.rays);
}

// --plates ggx keeps the Phong look: the image means agree within 8 % (measured 5 %: GGX's
// longer tails and the rising Fresnel factor), while the pbrt-v4 scene's bright conductors
// differ by 30 %.
TEST(Renderer, GgxPlatesKeepThePhongLook) {
    const auto mean_with = [](PlateModel p) {
        SceneOptions o;
        o.plates = p;
        const Image m = render_veach(96, 64, 16, 5, 2, {}, o).mean;
        double sum = 0;
        for (const Rgb& c : m.pixels()) sum += c.average();
        return sum / double(m.pixels().size());
    };
    const double phong = mean_with(PlateModel::phong);
    EXPECT_NEAR(mean_with(PlateModel::ggx) / phong, 1.0, 0.08);
    EXPECT_GT(mean_with(PlateModel::pbrt) / phong, 1.15);
}

TEST(Renderer, TechniqueLayersSumToTheImage) {
    const Result r = render_veach(64, 48, 4, 1, 2);
    ASSERT_EQ(r.layers.size(), 3u);
    double total = 0;
    for (int y = 0; y < r.mean.height(); ++y)
        for (int x = 0; x < r.mean.width(); ++x) {
            const Rgb sum = r.layers[0].image.at(x, y) + r.layers[1].image.at(x, y) +
                            r.layers[2].image.at(x, y);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(sum[c], r.mean.at(x, y)[c],
                            1e-5f * std::abs(r.mean.at(x, y)[c]) + 1e-6f);
            total += r.mean.at(x, y).g;
        }
    EXPECT_GT(total, 0);
}

TEST(Renderer, InterruptStopsEarlyWithFinishedSamplesOnly) {
    auto scene = make_veach_mis_scene({});
    scene->set_resolution(32, 32);
    const DirectIntegrator integrator({});
    Film film(32, 32);
    RenderOptions ro;
    ro.spp = 1000;
    request_interrupt();
    const RenderStats stats = render(*scene, integrator, IndependentSampler(1), film, ro);
    clear_interrupt();
    EXPECT_TRUE(stats.interrupted);
    EXPECT_LT(film.total_samples(), 32u * 32u * 1000u);
}

TEST(Renderer, MisBeatsBothTechniquesOnTheVeachScene) {
    // Veach's thesis, fig. 9.2: BSDF sampling fails on small lights and rough plates, light
    // sampling on large lights and sharp plates; MIS is good everywhere, so its error over the
    // whole image is lower than either alone at equal camera samples.
    const int w = 192, h = 128;
    DirectOptions ref_opt;
    ref_opt.light_samples = 4;
    ref_opt.bsdf_samples = 4;
    const Image reference = render_veach(w, h, 256, 999, 0, ref_opt).mean;

    auto rel_mse = [&](Strategy s) {
        DirectOptions o;
        o.strategy = s;
        return compare_images(render_veach(w, h, 8, 5, 0, o).mean, reference).overall.rel_mse;
    };
    const double bsdf = rel_mse(Strategy::bsdf);
    const double light = rel_mse(Strategy::light);
    const double mis = rel_mse(Strategy::mis);
    EXPECT_LT(mis, bsdf) << "bsdf " << bsdf << " light " << light << " mis " << mis;
    EXPECT_LT(mis, light) << "bsdf " << bsdf << " light " << light << " mis " << mis;
}

// The contract of renderer.h, sample by sample: pixel (x, y), sample i draws from sampler
// stream (seed, x, y, i), puts the camera sample at raster (x + u.x, y + u.y) with u =
// get_pixel2d() (pixel (x, y) covers [x, x+1) × [y, y+1)), and the pixel's samples reach the
// film in index order. Replaying that recipe by hand gives the renderer's film bit for bit, for
// an image that is not a multiple of the tile size and a sample count split over several passes
// (1 + 1 + 2 + 4 + 1 samples).
TEST(Renderer, FilmIsTheDocumentedSampleRecipeBitForBit) {
    const int w = 37, h = 19, spp = 9;
    const uint64_t seed = 21;
    auto scene = make_veach_mis_scene({});
    scene->set_resolution(w, h);
    const DirectIntegrator integrator({});
    Film film(w, h, technique_channel_names());
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = 2;
    const RenderStats stats = render(*scene, integrator, IndependentSampler(seed), film, ro);
    EXPECT_EQ(stats.camera_samples, uint64_t(w) * h * spp);

    TraceContext ctx;
    const Film replay = replay_sample_recipe(*scene, integrator, seed, spp, ctx);
    EXPECT_TRUE(identical(film.mean(), replay.mean()));
    EXPECT_TRUE(identical(film.variance_of_mean(), replay.variance_of_mean()));
    const auto a = film.technique_layers(), b = replay.technique_layers();
    ASSERT_EQ(a.size(), b.size());
    for (size_t t = 0; t < a.size(); ++t) EXPECT_TRUE(identical(a[t].image, b[t].image)) << t;
    EXPECT_EQ(stats.rays, ctx.rays);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) ASSERT_EQ(film.samples({x, y}), uint64_t(spp)) << x << "," << y;
}

// RenderOptions::on_pass: the passes end at every power of two, the film seen there is the
// n-spp render bit for bit (so a study keeps all its counts from one render), and returning
// false stops the render after that pass.
TEST(Renderer, PassesEndAtEveryPowerOfTwoWithTheFilmOfThatCount) {
    const int w = 21, h = 13;
    auto scene = make_veach_mis_scene({});
    scene->set_resolution(w, h);
    const DirectIntegrator integrator({});
    Film film(w, h);
    RenderOptions ro;
    ro.spp = 64;
    ro.threads = 2;
    std::vector<int> seen;
    ro.on_pass = [&](int spp, const Film& f) {
        seen.push_back(spp);
        if (spp == 4 || spp == 32) {
            Film alone(w, h);
            RenderOptions ra = ro;
            ra.spp = spp;
            ra.on_pass = nullptr;
            render(*scene, integrator, IndependentSampler(3), alone, ra);
            EXPECT_TRUE(identical(f.mean(), alone.mean())) << spp;
            EXPECT_TRUE(identical(f.variance_of_mean(), alone.variance_of_mean())) << spp;
        }
        return spp < 48;
    };
    const RenderStats stats = render(*scene, integrator, IndependentSampler(3), film, ro);
    EXPECT_EQ(seen, (std::vector<int>{1, 2, 4, 8, 16, 32, 48}));
    EXPECT_EQ(stats.spp_done, 48);
    EXPECT_FALSE(stats.interrupted);
    EXPECT_EQ(film.total_samples(), uint64_t(w) * h * 48);
}

} // namespace
} // namespace lumis
