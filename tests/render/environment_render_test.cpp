// The environment map and the delta lights through the path tracer: a Lambertian floor of
// albedo ρ under each shows ρ/π · E, E the irradiance the light gives the floor's normal —
// computed here from the map's texels (or the light's closed form), not through the light —
// for every strategy, and for every --env-sampling mode (compensated under MIS only). This is
// MIS with an environment map at the renderer's level: BSDF directions that escape count the
// map weighted against its sampler, so every strategy converges to the same floor.
//
// Significance: each channel mean within a Šidák-corrected z over the checks of a test (α = 0.01).
#include <gtest/gtest.h>

#include <memory>

#include "lumis/bsdfs/lambert.h"
#include "lumis/lights/distant_light.h"
#include "lumis/lights/image_environment.h"
#include "lumis/lights/point_light.h"
#include "lumis/lights/spot_light.h"
#include "lumis/render/path_integrator.h"
#include "lumis/scene/scene.h"
#include "render/render_stats.h"

namespace lumis {
namespace {

constexpr float kAlbedo = 0.6f;

// A lat-long sky, bright toward its top, with a sun.
Image sky() {
    Image im(64, 32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) im.at(x, y) = Rgb(0.3f, 0.5f, 1.0f) * (1.5f - y / 32.0f);
    for (int y = 6; y < 8; ++y)
        for (int x = 10; x < 12; ++x) im.at(x, y) = Rgb(20, 18, 12);
    return im;
}

// E at a normal pointing to the map's +z, per channel, by the midpoint rule over the texels.
Rgb sky_irradiance(const Image& im) {
    const int sub = 8, w = im.width() * sub, h = im.height() * sub;
    double e[3] = {0, 0, 0};
    for (int y = 0; y < h / 2; ++y) { // the upper hemisphere: θ < π/2
        const double theta = stats::kPiD * (y + 0.5) / h;
        const double dw = std::sin(theta) * (stats::kPiD / h) * (2 * stats::kPiD / w);
        for (int x = 0; x < w; ++x) {
            const Rgb c = im.at(x / sub, y / sub);
            for (int k = 0; k < 3; ++k) e[k] += c[k] * std::cos(theta) * dw;
        }
    }
    return Rgb(float(e[0]), float(e[1]), float(e[2]));
}

// A floor at y = 0 facing +y, seen from above by a camera with a narrow field of view.
std::unique_ptr<Scene> floor_scene() {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 1, 0}, {0, 0, 0}, {0, 0, 1}), 5.0f, 4, 4));
    const float s = 1000;
    scene->add_mesh(TriangleMesh::quad({-s, 0, -s}, {-s, 0, s}, {s, 0, s}, {s, 0, -s}),
                    std::shared_ptr<const Bsdf>(std::make_shared<Lambert>(Spectrum(kAlbedo))));
    return scene;
}

void expect_floor(const Scene& scene, Strategy strategy, Rgb e, double z, uint64_t seed,
                  const std::string& what, int n = 40000) {
    const PathIntegrator integrator(PathOptions{strategy, mis::Heuristic::power, 1, 1, 1, 1});
    const Ray down(scene.to_render(Vec3(0, 1, 0)), Vec3(0, -1, 0));
    const auto s = test::estimate_li(integrator, scene, n, seed, [&](int) { return down; });
    const Rgb l = e * (kAlbedo * kInvPi);
    test::expect_channels(s, Spectrum(l.r, l.g, l.b), z, what);
}

TEST(EnvironmentRender, AFloorUnderAnEnvironmentMapShowsAlbedoTimesIrradianceOverPi) {
    const Image map = sky();
    const Rgb e = sky_irradiance(map);
    const Transform y_up = Transform::rotate(-90, {1, 0, 0}); // the map's +z to the world's +y
    struct Case {
        Strategy strategy;
        EnvSampling sampling;
    };
    const Case cases[] = {
        {Strategy::bsdf, EnvSampling::image},     {Strategy::light, EnvSampling::image},
        {Strategy::light, EnvSampling::cosine},   {Strategy::light, EnvSampling::uniform},
        {Strategy::mis, EnvSampling::image},      {Strategy::mis, EnvSampling::uniform},
        {Strategy::mis, EnvSampling::compensated}};
    const double z = test::sidak_z(0.01, int(std::size(cases)) * 3);
    uint64_t seed = 500;
    for (const Case& c : cases) {
        auto scene = floor_scene();
        scene->add_light(
            std::make_shared<ImageEnvironment>(map, EnvLayout::latlong, y_up, 1.0f, c.sampling));
        scene->commit();
        expect_floor(*scene, c.strategy, e, z, ++seed,
                     std::string(strategy_name(c.strategy)) + ", env " +
                         std::string(env_sampling_name(c.sampling)),
                     // Uniform directions rarely find the sun: they need more samples.
                     c.strategy == Strategy::light && c.sampling == EnvSampling::uniform ? 600000
                                                                                         : 200000);
    }
}

TEST(EnvironmentRender, AFloorUnderDeltaLightsShowsTheirClosedForms) {
    const double z = test::sidak_z(0.01, 3 * 3 * 2);
    uint64_t seed = 700;
    // Point light 2 above and 1 aside: E = I cos θ / d².
    const Vec3 p(1, 2, 0);
    const double d2 = 5, cos_theta = 2 / std::sqrt(5.0);
    // Distant light from 60° off the normal: E = E₀ cos 60°.
    for (Strategy strategy : {Strategy::light, Strategy::mis}) {
        {
            auto scene = floor_scene();
            scene->add_light(std::make_shared<PointLight>(scene->to_render(p), Rgb(3, 2, 1)));
            scene->commit();
            expect_floor(*scene, strategy, Rgb(3, 2, 1) * float(cos_theta / d2), z, ++seed, "point",
                         2000);
        }
        {
            auto scene = floor_scene();
            scene->add_light(std::make_shared<SpotLight>(scene->to_render(p), Vec3(-1, -2, 0),
                                                         Rgb(3, 2, 1), 30, 5));
            scene->commit();
            expect_floor(*scene, strategy, Rgb(3, 2, 1) * float(cos_theta / d2), z, ++seed,
                         "spot, on its axis", 2000);
        }
        {
            auto scene = floor_scene();
            const float a = 60 * kPi / 180;
            scene->add_light(
                std::make_shared<DistantLight>(Vec3(std::sin(a), -std::cos(a), 0), Rgb(2, 4, 6)));
            scene->commit();
            expect_floor(*scene, strategy, Rgb(2, 4, 6) * 0.5f, z, ++seed, "distant", 2000);
        }
    }
}

} // namespace
} // namespace lumis
