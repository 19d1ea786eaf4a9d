// The lecture's scenes: for light sampling, a large area light close above a floor, glossy
// spheres under a sky, and a floor under a few thousand small lights; for the samplers, a diffuse
// sphere under an overcast sky. Each is y-up.
#include <cmath>
#include <memory>

#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/phong.h"
#include "lumis/lights/constant_environment.h"
#include "lumis/lights/procedural_sky.h"
#include "lumis/sampling/rng.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {

namespace {

// A square floor at y = 0, ±half wide, facing +y.
TriangleMesh floor_quad(float half) {
    return TriangleMesh::quad({-half, 0, -half}, {-half, 0, half}, {half, 0, half},
                              {half, 0, -half});
}

std::shared_ptr<const Bsdf> grey(float albedo) {
    return std::make_shared<Lambert>(Spectrum(albedo));
}

} // namespace

std::unique_ptr<Scene> make_area_light_scene(const SceneOptions& options) {
    // The camera looks along the floor past the light: under it the r⁻² term makes area
    // sampling noisy; far from it the light is small and BSDF sampling rarely finds it.
    const Transform view = Transform::look_at({0, 1.2f, 5.5f}, {0, 0.1f, 0}, {0, 1, 0});
    auto scene = std::make_unique<Scene>(PerspectiveCamera(view, 45.0f, 400, 300));
    scene->add_mesh(floor_quad(20), grey(0.5f));
    // A 2 × 2 light 0.25 above the floor, two-sided so that the camera sees it glow.
    const float h = 0.25f;
    scene->add_mesh(TriangleMesh::quad({-1, h, -1}, {1, h, -1}, {1, h, 1}, {-1, h, 1}), kBlack,
                    Transform(), AreaEmission{Rgb(4.0f), options.light_sampling, true});
    finish_builtin_scene(*scene, options);
    return scene;
}

std::unique_ptr<Scene> make_env_spheres_scene(const SceneOptions& options) {
    const Transform view = Transform::look_at({0, 1.6f, 7.5f}, {0, 0.6f, 0}, {0, 1, 0});
    auto scene = std::make_unique<Scene>(PerspectiveCamera(view, 35.0f, 480, 240));
    scene->add_mesh(floor_quad(50), grey(0.4f));
    // From rough to nearly a mirror: Phong exponents over two decades per step. Purely glossy
    // (no diffuse base), so that the spheres and the diffuse floor make the lecture's contrast:
    // BSDF sampling wins on the sharp lobes, environment sampling (the sun) on the floor.
    const float exponents[5] = {10, 50, 300, 2000, 20000};
    for (int i = 0; i < 5; ++i)
        scene->add_sphere(Sphere({-3.0f + 1.5f * i, 0.6f, 0}, 0.6f),
                          std::make_shared<Phong>(Spectrum(0.8f), exponents[i]));
    // With no environment of the user's, the procedural sky, turned and sampled as --env-* say.
    if (!options.environment && options.environment_map.path.empty())
        scene->add_light(make_environment(options.environment_map, make_procedural_sky()));
    finish_builtin_scene(*scene, options);
    return scene;
}

std::unique_ptr<Scene> make_many_lights_scene(const SceneOptions& options) {
    const Transform view = Transform::look_at({0, 9, 14}, {0, 0, 0}, {0, 1, 0});
    auto scene = std::make_unique<Scene>(PerspectiveCamera(view, 40.0f, 400, 300));
    scene->add_mesh(floor_quad(30), grey(0.6f));
    // 4096 small downward-facing triangles at heights 0.3–2.3 over a 16 × 16 area, radiances
    // spread log-uniformly over two decades and tinted, so power selection has something to
    // weigh and a light BVH something to cull.
    Pcg32 rng(2026, 12);
    TriangleMesh lights;
    std::vector<float> radiance;
    for (int i = 0; i < 4096; ++i) {
        const Vec3 c(16 * rng.next_float() - 8, 0.3f + 2 * rng.next_float(),
                     16 * rng.next_float() - 8);
        const float s = 0.06f;
        // Wound so that the normal points down, toward the floor.
        const uint32_t k = uint32_t(lights.positions.size());
        lights.positions.insert(lights.positions.end(),
                                {c + Vec3(-s, 0, -s), c + Vec3(s, 0, -s), c + Vec3(0, 0, s)});
        lights.indices.insert(lights.indices.end(), {k, k + 1, k + 2});
        radiance.push_back(std::pow(10.0f, 2 * rng.next_float()));
    }
    // One emitter per triangle, each its own radiance: one mesh per light.
    for (size_t i = 0; i < radiance.size(); ++i) {
        TriangleMesh one;
        one.positions.assign(lights.positions.begin() + 3 * i,
                             lights.positions.begin() + 3 * i + 3);
        one.indices = {0, 1, 2};
        const float r = radiance[i];
        const Rgb tint = i % 3 == 0 ? Rgb(1, 0.6f, 0.3f) : i % 3 == 1 ? Rgb(0.4f, 0.7f, 1) : Rgb(1);
        scene->add_mesh(one, kBlack, Transform(), AreaEmission{tint * r, options.light_sampling});
    }
    finish_builtin_scene(*scene, options);
    return scene;
}

std::unique_ptr<Scene> make_overcast_scene(const SceneOptions& options) {
    // The camera looks down at the sphere so that the floor fills the frame: no horizon, no
    // light in view, only soft shadows. Every pixel's integrand (visibility times cosine over
    // the sky) is smooth, where QMC converges fast and ZSobol's screen-space blue noise shows.
    const Transform view = Transform::look_at({0, 3, 3.5f}, {0, 0.4f, 0}, {0, 1, 0});
    auto scene = std::make_unique<Scene>(PerspectiveCamera(view, 40.0f, 256, 256));
    scene->add_mesh(floor_quad(50), grey(0.5f));
    scene->add_sphere(Sphere({0, 0.7f, 0}, 0.7f), grey(0.7f));
    // The overcast sky: one radiance from every direction (unless --env-constant or --env
    // gives another).
    if (!options.environment && options.environment_map.path.empty())
        scene->add_light(std::make_shared<ConstantEnvironment>(Rgb(1)));
    finish_builtin_scene(*scene, options);
    return scene;
}

} // namespace lumis
