#include "lumis/scene/builtin_scenes.h"

#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/mixture.h"
#include "lumis/bsdfs/phong.h"
#include "lumis/image/image_io.h"
#include "lumis/lights/constant_environment.h"
#include "lumis/math/error.h"

namespace lumis {

namespace {

// A sphere that only emits (it reflects nothing), outward.
void add_sphere_light(Scene& scene, Vec3 center, float radius, float radiance,
                      AreaSampling sampling) {
    scene.add_sphere(Sphere(center, radius), kBlack, AreaEmission{Rgb(radiance), sampling});
}

// A plate of the Veach scene: the rectangle x ∈ [−4, 4] through the two edge points (y, z)
// given by the scene's plate files.
TriangleMesh plate(float y0, float z0, float y1, float z1) {
    return TriangleMesh::quad({4, y0, z0}, {4, y1, z1}, {-4, y1, z1}, {-4, y0, z0});
}

std::unique_ptr<Scene> build_sphere_over_plane(const SceneOptions& o) {
    return make_sphere_over_plane_scene(o);
}

} // namespace

std::unique_ptr<Scene> make_veach_mis_scene(const SceneOptions& options) {
    // Camera of the classic scene: at (0, 2, 15) looking at (0, −2, 2.5), 28° on the smaller
    // axis, 768×512. The mirror Scale(−1, 1, 1) turns pbrt's look-at (camera +x = up × dir)
    // into the right-handed view of the original, which puts the smallest light on the left.
    const Transform view =
        Transform::look_at({0, 2, 15}, {0, -2, 2.5f}, {0, 1, 0}) * Transform::scale({-1, 1, 1});
    auto scene = std::make_unique<Scene>(PerspectiveCamera(view, 28.0f, 768, 512));

    // Four lights of equal power (radius² · radiance constant), and the fill light.
    const AreaSampling ls = options.light_sampling;
    add_sphere_light(*scene, {-3.75f, 0, 0}, 0.03333f, 901.803f, ls);
    add_sphere_light(*scene, {-1.25f, 0, 0}, 0.1f, 100.0f, ls);
    add_sphere_light(*scene, {1.25f, 0, 0}, 0.3f, 11.1111f, ls);
    add_sphere_light(*scene, {3.75f, 0, 0}, 0.9f, 1.23457f, ls);
    add_sphere_light(*scene, {10, 10, 4}, 0.5f, 800.0f, ls);

    // Plates: a dark diffuse base (the original's rough-plastic diffuse reflectance) plus a
    // Phong gloss. Exponents follow the original's Beckmann roughness α = 0.005, 0.02, 0.05, 0.1
    // through n = 2/α² − 2 (Walter et al. 2007, sec. 5.2), rounded: from near-mirror (back
    // plate) to rough (front plate). ρs = 0.25 stands in for the dielectric Fresnel
    // reflectance (IOR 2) at the grazing angles the camera sees the plates from.
    const Spectrum base(0.07f, 0.09f, 0.13f);
    const float exponents[4] = {80000, 5000, 800, 200};
    const float edges[4][4] = {{-2.70651f, 0.25609f, -2.08375f, -0.526323f},
                               {-3.28825f, 1.36972f, -2.83856f, 0.476536f},
                               {-3.73096f, 2.70046f, -3.43378f, 1.74564f},
                               {-3.99615f, 4.0667f, -3.82069f, 3.08221f}};
    // --plates ggx: the same look with microfacet lobes: the dark base plus a GGX lobe of the
    // Beckmann α the exponents came from (GGX and Beckmann agree near the peak at these α),
    // reflecting by the Fresnel factor of η = 3, k = 0, whose F(0) = ((η − 1)/(η + 1))² = 0.25
    // is Phong's ρs and which rises towards grazing as the original's plastic does.
    // --plates pbrt: the conductors of ../shared/scenes/veach-mis/scene-v4.pbrt instead, GGX of
    // α = 0.01, 0.05, 0.1, 0.25 (its roughness, not remapped) with its η and k, back to front.
    const float beckmann_alpha[4] = {0.005f, 0.02f, 0.05f, 0.1f};
    const float pbrt_alpha[4] = {0.01f, 0.05f, 0.1f, 0.25f};
    const Spectrum eta(0.200438f, 0.924033f, 1.102212f), k(3.912949f, 2.452848f, 2.142188f);
    const auto ggx = [&](float alpha) {
        return MicrofacetDistribution(MicrofacetType::ggx, alpha, alpha, options.vndf);
    };
    for (int i = 0; i < 4; ++i) {
        std::shared_ptr<const Bsdf> bsdf;
        const auto diffuse = std::make_shared<Lambert>(base);
        if (options.plates == PlateModel::pbrt)
            bsdf = std::make_shared<ConductorBsdf>(ggx(pbrt_alpha[i]), eta, k);
        else if (options.plates == PlateModel::ggx)
            bsdf = std::make_shared<MixtureBsdf>(
                diffuse, std::make_shared<ConductorBsdf>(ggx(beckmann_alpha[i]), Spectrum(3.0f),
                                                         Spectrum(0.0f)));
        else
            bsdf = std::make_shared<MixtureBsdf>(
                diffuse, std::make_shared<Phong>(Spectrum(0.25f), exponents[i]));
        scene->add_mesh(plate(edges[i][0], edges[i][1], edges[i][2], edges[i][3]), bsdf);
    }

    // Floor (y = −4.14615) and back wall (z = −2), diffuse grey 0.4.
    auto grey = std::make_shared<Lambert>(Spectrum(0.4f));
    scene->add_mesh(TriangleMesh::quad({-10, -4.14615f, -10}, {-10, -4.14615f, 10},
                                       {10, -4.14615f, 10}, {10, -4.14615f, -10}),
                    grey);
    scene->add_mesh(TriangleMesh::quad({-10, -10, -2}, {10, -10, -2}, {10, 10, -2}, {-10, 10, -2}),
                    grey);
    finish_builtin_scene(*scene, options);
    return scene;
}

std::unique_ptr<Scene> make_sphere_over_plane_scene(const SceneOptions& options,
                                                    const SphereOverPlane& p) {
    // Camera straight down the −z axis onto the origin, with a narrow field of view so every
    // pixel sees points close to the origin.
    const Transform view = Transform::look_at({0, 0, 0.1f * p.height}, {0, 0, 0}, {0, 1, 0});
    auto scene = std::make_unique<Scene>(PerspectiveCamera(view, 1.0f, 16, 16));
    add_sphere_light(*scene, {0, 0, p.height}, p.radius, p.radiance, options.light_sampling);
    const float s = 100.0f * p.height; // wide enough to look infinite from the origin
    scene->add_mesh(TriangleMesh::quad({-s, -s, 0}, {s, -s, 0}, {s, s, 0}, {-s, s, 0}),
                    std::make_shared<Lambert>(Spectrum(p.albedo)));
    finish_builtin_scene(*scene, options);
    return scene;
}

std::shared_ptr<Light> make_environment(const EnvironmentMapOptions& o,
                                        std::optional<Image> given) {
    Image image = given ? std::move(*given) : read_image(o.path);
    const EnvLayout layout = o.layout                          ? *o.layout
                             : image.width() == image.height() ? EnvLayout::equal_area
                                                               : EnvLayout::latlong;
    try {
        // Map +z to the scene's +y, then turn about it.
        const Transform light_to_world =
            Transform::rotate(o.rotate_degrees, {0, 1, 0}) * Transform::rotate(-90, {1, 0, 0});
        return std::make_shared<ImageEnvironment>(std::move(image), layout, light_to_world, o.scale,
                                                  o.sampling);
    } catch (const Error& e) {
        throw Error((given ? std::string("environment") : o.path) + ": " + e.what());
    }
}

void finish_builtin_scene(Scene& scene, const SceneOptions& o) {
    if (o.environment)
        scene.add_light(
            std::make_shared<ConstantEnvironment>(*o.environment, o.environment_map.sampling));
    if (!o.environment_map.path.empty()) scene.add_light(make_environment(o.environment_map));
    scene.commit(o.light_selection ? *o.light_selection
                                   : default_light_selection(scene.lights().size()));
}

const std::vector<BuiltinScene>& builtin_scenes() {
    static const std::vector<BuiltinScene> scenes = {
        // Veach's glossy-highlights figure (thesis, ch. 9) is direct light: its estimators are the
        // comparison.
        {"veach-mis",
         "Veach's MIS comparison: four glossy plates, four sphere lights; direct light, as his "
         "figure (--max-depth 1 unless given)",
         make_veach_mis_scene, 1},
        {"cornell-box", "Bitterli's Cornell box (diffuse walls and boxes, one area light), 256x256",
         make_cornell_box_scene},
        {"area-light", "a large square light close above a floor: area vs solid-angle sampling",
         make_area_light_scene},
        {"env-spheres",
         "glossy spheres on a floor under a procedural sky with a sun (or --env FILE)",
         make_env_spheres_scene},
        {"many-lights", "a floor under 4096 small lights of different powers: light selection",
         make_many_lights_scene},
        {"materials",
         "one sphere per reflection model (Lambert to coated conductor) under a light and a sky",
         make_materials_scene},
        {"prism", "a thin white light seen through a BK7 glass prism: dispersion (--spectral)",
         make_prism_scene},
        {"overcast",
         "a diffuse sphere on a floor under a uniform sky: smooth pixels, where QMC shines",
         make_overcast_scene},
        {"sphere-over-plane",
         "closed-form check: Lambertian plane under a sphere light, L = rho L_e (r/d)^2",
         build_sphere_over_plane},
    };
    return scenes;
}

const BuiltinScene& builtin_scene(const std::string& name) {
    std::string valid;
    for (const auto& s : builtin_scenes()) {
        if (s.name == name) return s;
        valid += (valid.empty() ? "" : ", ") + s.name;
    }
    throw Error("unknown built-in scene 'builtin:" + name + "' (expected one of: " + valid + ")");
}

std::unique_ptr<Scene> make_builtin_scene(const std::string& name, const SceneOptions& options) {
    return builtin_scene(name).build(options);
}

} // namespace lumis
