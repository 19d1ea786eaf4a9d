// Furnace tests of the path tracer: scenes whose radiance is known in closed form at every depth.
//
// The closed furnace: the camera at the centre of a sphere whose inside is Lambertian of albedo
// ρ (per channel) and emits Le (two-sided, so inward too). Every point sees the same radiance L,
// and L = Le + ρ L, so
//   L∞ = Le / (1 − ρ)                         (unlimited depth),
//   L_D = Le (1 − ρ^{D+1}) / (1 − ρ)          (at most D bounces: emission + D reflections).
// From inside a sphere, every technique has a simple weight: a cosine (BSDF) direction carries
// β·ρ exactly, and a uniform point of the sphere sampled by area gives f·Le·cos/p = ρ Le exactly
// (cos θ at both ends is d/2r); so cosine, bsdf and light strategies have zero variance at a
// fixed depth without roulette, and any self-occluded shadow ray or re-hit shows as variance.
//
// The open furnace: a non-emitting albedo-1 Lambertian sphere under a constant environment L,
// seen from outside. A convex surface that absorbs nothing reflects L in every direction, so
// every pixel is L, and cosine and BSDF sampling (weight exactly 1) give L at every sample.
//
// Significance: α = 0.01 per test, Šidák-corrected over the number of z checks the test makes
// (each channel of each configuration, or of each pixel, counts as one). Seeds are fixed.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "lumis/bsdfs/lambert.h"
#include "lumis/lights/constant_environment.h"
#include "lumis/materials/diffuse_material.h"
#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/sampling/warp.h"
#include "lumis/scene/scene.h"
#include "render/render_stats.h"

namespace lumis {
namespace {

constexpr Rgb kAlbedo(0.3f, 0.5f, 0.7f);
constexpr float kLe = 1.0f;

Spectrum furnace_radiance(int max_depth) {
    Spectrum s;
    for (int k = 0; k < 3; ++k) {
        const double rho = kAlbedo[k];
        const double v =
            max_depth < 0 ? kLe / (1 - rho) : kLe * (1 - std::pow(rho, max_depth + 1)) / (1 - rho);
        (k == 0 ? s.r : k == 1 ? s.g : s.b) = float(v);
    }
    return s;
}

// The closed sphere of radius 1 around the camera. `material`: DiffuseMaterial, else a Lambert
// BSDF of the same albedo.
std::unique_ptr<Scene> closed_furnace(AreaSampling sampling, bool material = true, int res = 4) {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0}), 90.0f, res, res));
    const AreaEmission emission{Rgb(kLe), sampling, true};
    const Sphere sphere({0, 0, 0}, 1.0f);
    if (material)
        scene->add_sphere(sphere, std::make_shared<DiffuseMaterial>(kAlbedo), emission);
    else
        scene->add_sphere(sphere,
                          std::shared_ptr<const Bsdf>(
                              std::make_shared<Lambert>(Spectrum(kAlbedo.r, kAlbedo.g, kAlbedo.b))),
                          emission);
    scene->commit();
    return scene;
}

// Camera rays in uniformly distributed directions from the centre (render space = world here).
std::function<Ray(int)> rays_from_centre(uint64_t seed) {
    auto rng = std::make_shared<Pcg32>(seed, 7);
    return [rng](int) {
        const Vec2 u{rng->next_float(), rng->next_float()};
        return Ray{{0, 0, 0}, sample_uniform_sphere(u)};
    };
}

struct Config {
    Strategy strategy;
    int nl = 1, nb = 1;
    AreaSampling sampling = AreaSampling::solid_angle;
    mis::Heuristic heuristic = mis::Heuristic::power;
    int n = 20000;
};

std::string name(const Config& c) {
    return fmt::format("{} nl={} nb={} {} {}", strategy_name(c.strategy), c.nl, c.nb,
                       area_sampling_name(c.sampling), mis::heuristic_name(c.heuristic));
}

const std::vector<Config>& configs() {
    static const std::vector<Config> k = {
        {Strategy::uniform, 1, 1, AreaSampling::area, mis::Heuristic::power, 60000},
        {Strategy::uniform, 1, 3, AreaSampling::area, mis::Heuristic::power, 30000},
        {Strategy::cosine, 1, 1},
        {Strategy::cosine, 1, 2},
        {Strategy::bsdf, 1, 1},
        {Strategy::bsdf, 1, 3},
        {Strategy::light, 1, 1, AreaSampling::area},
        {Strategy::light, 2, 1, AreaSampling::solid_angle},
        {Strategy::light, 3, 2, AreaSampling::area},
        {Strategy::mis, 1, 1, AreaSampling::area},
        {Strategy::mis, 1, 1, AreaSampling::solid_angle},
        {Strategy::mis, 2, 3, AreaSampling::solid_angle},
        {Strategy::mis, 3, 2, AreaSampling::area, mis::Heuristic::balance},
        {Strategy::mis, 0, 2, AreaSampling::area},
        {Strategy::mis, 2, 0, AreaSampling::solid_angle},
    };
    return k;
}

TEST(Furnace, UnlimitedDepthWithRouletteConvergesToLeOverOneMinusRho) {
    const double z = test::sidak_z(0.01, int(configs().size()) * 3);
    const Spectrum expected = furnace_radiance(-1);
    uint64_t seed = 1000;
    for (const Config& c : configs()) {
        for (bool material : {true, false}) {
            if (!material && c.strategy != Strategy::mis) continue; // the BSDF form once is enough
            const auto scene = closed_furnace(c.sampling, material);
            PathOptions o{c.strategy, c.heuristic, c.nl, c.nb, -1, PathOptions{}.rr_depth};
            const PathIntegrator integrator(o);
            ++seed;
            const auto s = test::estimate_li(integrator, *scene, c.n, seed, rays_from_centre(seed));
            test::expect_channels(s, expected, z, name(c) + (material ? "" : " (Lambert BSDF)"));
        }
    }
}

TEST(Furnace, DepthLimitedWithoutRouletteIsTheGeometricSum) {
    const int depths[] = {0, 1, 3};
    const double z = test::sidak_z(0.01, int(std::size(depths) * configs().size()) * 3);
    uint64_t seed = 2000;
    for (int depth : depths) {
        const Spectrum expected = furnace_radiance(depth);
        for (const Config& c : configs()) {
            const auto scene = closed_furnace(c.sampling);
            // rr_depth ≥ max_depth: roulette never plays.
            const PathIntegrator integrator(
                PathOptions{c.strategy, c.heuristic, c.nl, c.nb, depth, std::max(depth, 1)});
            const bool exact = c.strategy == Strategy::cosine || c.strategy == Strategy::bsdf ||
                               c.strategy == Strategy::light || depth == 0;
            ++seed;
            const auto s = test::estimate_li(integrator, *scene, exact ? 2000 : c.n / 2, seed,
                                             rays_from_centre(seed), &expected);
            const std::string what = name(c) + fmt::format(", max depth {}", depth);
            test::expect_channels(s, expected, z, what);
            // Zero variance: every sample is the closed form, to float rounding.
            if (exact) {
                EXPECT_LT(s.max_rel_dev, 1e-5) << what << ": a sample differs";
            }
        }
    }
}

// Pixels of a rendered image, each channel within a Šidák bound over all the pixels and
// channels of the test, from the film's variance layer.
TEST(Furnace, EveryPixelMatchesWithAreaAndSolidAngleSampling) {
    struct Render {
        Config c;
        int max_depth;
    };
    const std::vector<Render> renders = {
        {{Strategy::light, 1, 1, AreaSampling::area}, -1},
        {{Strategy::light, 2, 1, AreaSampling::solid_angle}, -1},
        {{Strategy::mis, 1, 1, AreaSampling::area}, -1},
        {{Strategy::mis, 2, 2, AreaSampling::solid_angle}, -1},
        {{Strategy::mis, 1, 1, AreaSampling::solid_angle}, 3},
        {{Strategy::bsdf, 1, 1, AreaSampling::solid_angle}, -1},
    };
    const int res = 4, spp = 4096;
    const double z = test::sidak_z(0.01, int(renders.size()) * res * res * 3);
    uint64_t seed = 3000;
    for (const Render& r : renders) {
        const auto scene = closed_furnace(r.c.sampling, true, res);
        const PathIntegrator integrator(PathOptions{r.c.strategy, r.c.heuristic, r.c.nl, r.c.nb,
                                                    r.max_depth,
                                                    r.max_depth < 0 ? 1 : r.max_depth});
        Film film(res, res, technique_channel_names());
        RenderOptions ro;
        ro.spp = spp;
        ro.threads = 2;
        render(*scene, integrator, IndependentSampler(++seed), film, ro);
        const Image mean = film.mean(), var = film.variance_of_mean();
        const Spectrum e = furnace_radiance(r.max_depth);
        const Rgb expected(e.r, e.g, e.b);
        std::string log;
        int bad = 0;
        for (int y = 0; y < res; ++y)
            for (int x = 0; x < res; ++x) {
                bad += test::check_pixel(mean.at(x, y), var.at(x, y), expected, z, log, x, y);
                for (int k = 0; k < 3; ++k)
                    EXPECT_LT(z * std::sqrt(var.at(x, y)[k]), 0.1 * expected[k])
                        << name(r.c) << ": too noisy to test";
            }
        EXPECT_EQ(bad, 0) << name(r.c) << ", max depth " << r.max_depth << " (z = " << z << ")\n"
                          << log;
    }
}

// The open furnace: an albedo-1 sphere under a constant environment, seen from outside.
std::unique_ptr<Scene> open_furnace(Rgb env) {
    // Camera 4 units away, 20° field of view: every camera ray hits the unit sphere.
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0}), 20.0f, 8, 8));
    scene->add_sphere(Sphere({0, 0, 0}, 1.0f),
                      std::shared_ptr<const Bsdf>(std::make_shared<Lambert>(Spectrum(1.0f))));
    scene->add_light(std::make_shared<ConstantEnvironment>(env));
    scene->commit();
    return scene;
}

TEST(Furnace, WhiteSphereUnderAConstantEnvironmentIsInvisible) {
    const Rgb env(0.5f, 1.0f, 2.0f);
    const Spectrum expected(env.r, env.g, env.b);
    const auto scene = open_furnace(env);
    const double z = test::sidak_z(0.01, int(configs().size()) * 3);
    uint64_t seed = 4000;
    for (const Config& c : configs()) {
        const PathIntegrator integrator(PathOptions{c.strategy, c.heuristic, c.nl, c.nb, -1, 1});
        const Camera& cam = scene->camera();
        int hits = 0;
        auto rng = std::make_shared<Pcg32>(++seed, 3);
        const auto ray = [&](int) {
            const Vec2 p{rng->next_float() * float(cam.width()),
                         rng->next_float() * float(cam.height())};
            return cam.generate_ray(p);
        };
        // Every camera ray hits the sphere.
        for (int i = 0; i < 100; ++i) hits += scene->intersect(ray(i)).has_value();
        ASSERT_EQ(hits, 100);
        const bool exact = c.strategy == Strategy::cosine || c.strategy == Strategy::bsdf;
        const auto s =
            test::estimate_li(integrator, *scene, exact ? 2000 : 2 * c.n, seed, ray, &expected);
        test::expect_channels(s, expected, z, name(c) + " (environment)");
        if (exact) {
            EXPECT_LT(s.max_rel_dev, 1e-5) << name(c) << ": a sample differs from L";
        }
    }
}

} // namespace
} // namespace lumis
