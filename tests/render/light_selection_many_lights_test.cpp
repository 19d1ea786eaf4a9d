// Light selection on builtin:many-lights (4096 small emitters of radiances over two decades):
// at equal spp the light BVH's relative MSE is lower than power selection's, which is lower than
// uniform's, averaged over seeds (one render's relMSE varies a lot from seed to seed). All three
// are unbiased (tests/lights/light_bvh_test.cpp, light_selection_test.cpp); this is the variance
// they buy, on the scene built for it. The time per sample is the bench's, not a test's.
#include <cstdio>

#include <gtest/gtest.h>

#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {
namespace {

Image render_direct(const Scene& scene, int spp, uint64_t seed) {
    PathOptions o;
    o.max_depth = 1;
    const PathIntegrator integrator(o);
    Film film(scene.camera().width(), scene.camera().height());
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = 2;
    render(scene, integrator, IndependentSampler(seed), film, ro);
    return film.mean();
}

double rel_mse(const Image& a, const Image& ref) {
    double sum = 0;
    for (size_t i = 0; i < ref.pixels().size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double r = ref.pixels()[i][c], e = double(a.pixels()[i][c]) - r;
            sum += e * e / (r * r + 1e-2);
        }
    return sum / (3.0 * double(ref.pixels().size()));
}

std::unique_ptr<Scene> many_lights(LightSelection selection) {
    SceneOptions o;
    o.light_selection = selection;
    auto scene = make_many_lights_scene(o);
    scene->set_resolution(48, 36);
    return scene;
}

TEST(ManyLights, TheBvhBeatsPowerWhichBeatsUniformSelection) {
    // The reference: BVH selection at high spp, with a seed no estimate uses.
    const Image reference = render_direct(*many_lights(LightSelection::bvh), 512, 9999);
    const LightSelection kinds[3] = {LightSelection::uniform, LightSelection::power,
                                     LightSelection::bvh};
    double err[3] = {0, 0, 0};
    constexpr int seeds = 4;
    for (int k = 0; k < 3; ++k) {
        const auto scene = many_lights(kinds[k]);
        for (int seed = 0; seed < seeds; ++seed)
            err[k] += rel_mse(render_direct(*scene, 8, uint64_t(seed)), reference) / seeds;
    }
    if (stats::verbose())
        std::fprintf(stderr, "relMSE at 8 spp: uniform %.4g, power %.4g, bvh %.4g\n", err[0],
                     err[1], err[2]);
    EXPECT_LT(err[2], 0.7 * err[1]) << "bvh " << err[2] << " vs power " << err[1];
    EXPECT_LT(err[1], err[0]) << "power " << err[1] << " vs uniform " << err[0];
}

TEST(ManyLights, AutoSelectionPicksTheBvhForManyEmittersAndUniformForFew) {
    EXPECT_EQ(default_light_selection(4096), LightSelection::bvh);
    EXPECT_EQ(default_light_selection(5), LightSelection::uniform);
    const auto scene = make_many_lights_scene({});
    EXPECT_EQ(scene->light_sampler().selection(), LightSelection::bvh);
    EXPECT_EQ(make_cornell_box_scene({})->light_sampler().selection(), LightSelection::uniform);
}

} // namespace
} // namespace lumis
