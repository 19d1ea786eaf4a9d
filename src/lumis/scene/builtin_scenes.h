// Built-in scenes, named builtin:NAME on the command line. One registry maps each name to the
// function that builds it; an unknown name lists the valid ones.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lumis/bsdfs/layered.h"
#include "lumis/bsdfs/microfacet.h"
#include "lumis/lights/image_environment.h"
#include "lumis/lights/light.h"
#include "lumis/lights/light_sampler.h"
#include "lumis/scene/scene.h"

namespace lumis {

// An environment map around the scene (lights/image_environment.h). Built-in scenes are y-up:
// the map's +z (its top row, for lat-long) turns to +y, then the map turns by `rotate_degrees`
// about that up axis.
struct EnvironmentMapOptions {
    std::string path; // empty: none (the scenes with a sky of their own use the rest for it)
    float scale = 1;
    float rotate_degrees = 0;
    std::optional<EnvLayout> layout; // none: equal-area if the image is square, else lat-long
    EnvSampling sampling = EnvSampling::image;
};

// The Veach scene's plates: Phong lobes over a dark diffuse base (the classic look), the same
// look with GGX lobes, or the GGX conductors of the pbrt-v4 version of the scene.
enum class PlateModel { phong, ggx, pbrt };

// Choices that shape how a scene is built rather than how it is rendered.
struct SceneOptions {
    PlateModel plates = PlateModel::phong;
    VndfMethod vndf = VndfMethod::heitz; // how microfacet BSDFs draw their visible normals
    // How the pbrt reader's coated materials weigh a walk's exit (bsdfs/layered.h): as pbrt-v4
    // does by default, to make pbrt-v4's picture.
    LayeredExitWeight layered_exit = LayeredExitWeight::pbrt_v4;
    AreaSampling light_sampling = AreaSampling::solid_angle;
    // None: the scene's default, default_light_selection() of its emitter count (uniform for a
    // handful, the BVH beyond).
    std::optional<LightSelection> light_selection;
    // A constant environment of this radiance around the scene (none when absent).
    std::optional<Rgb> environment;
    EnvironmentMapOptions environment_map;
};

// The environment light of the options' map, read from its file (errors name the file), or of
// `image` when one is given.
std::shared_ptr<Light> make_environment(const EnvironmentMapOptions& options,
                                        std::optional<Image> image = std::nullopt);

// The lecture's light-sampling scenes (lecture_scenes.cpp).
std::unique_ptr<Scene> make_area_light_scene(const SceneOptions& options);
std::unique_ptr<Scene> make_env_spheres_scene(const SceneOptions& options);
std::unique_ptr<Scene> make_many_lights_scene(const SceneOptions& options);
// The samplers' smooth scene: a diffuse sphere on a floor under a uniform sky (lecture_scenes.cpp).
std::unique_ptr<Scene> make_overcast_scene(const SceneOptions& options);
// One sphere per reflection model of bsdfs/ (materials_scene.cpp).
std::unique_ptr<Scene> make_materials_scene(const SceneOptions& options);
// Dispersion: a thin white light seen through a BK7 prism (prism_scene.cpp).
std::unique_ptr<Scene> make_prism_scene(const SceneOptions& options);
// builtin:prism's layout in world space, which its tests trace by Snell's law: the prism's
// cross-section (apex, base corners b and c, in the xz plane, from y = −half_height to
// half_height), the camera, and the strip (centre ± across ± up: across and up are half-extents).
struct PrismLayout {
    Vec3 apex, base_b, base_c;
    float half_height;
    Vec3 eye, target;
    float fov_degrees;
    int width, height;
    Vec3 strip_centre, strip_across, strip_up;
};
const PrismLayout& prism_layout();
// builtin:prism with the strip emitting `strip` (a narrow band, say, to see where one wavelength
// goes) instead of white; RGB mode films its reduction.
std::unique_ptr<Scene> make_prism_scene(const SceneOptions& options, const SceneSpectrum& strip);

struct BuiltinScene {
    std::string name;
    std::string summary;
    std::unique_ptr<Scene> (*build)(const SceneOptions&);
    // The path depth the scene is rendered at unless told otherwise (as a scene file's
    // Integrator says it): empty for lumis' default.
    std::optional<int> max_depth = {};
};
// The built-in scene of that name (without "builtin:"); throws lumis::Error listing the names.
const BuiltinScene& builtin_scene(const std::string& name);

const std::vector<BuiltinScene>& builtin_scenes();
// What every built-in scene does last: adds the options' environment, commits.
void finish_builtin_scene(Scene& scene, const SceneOptions& options);
std::unique_ptr<Scene> make_builtin_scene(const std::string& name, const SceneOptions& options);

// Veach's multiple-importance-sampling scene (thesis fig. 9.2), classic four-light layout.
std::unique_ptr<Scene> make_veach_mis_scene(const SceneOptions& options);

// Bitterli's Cornell box (cornell_box.cpp), 256×256.
std::unique_ptr<Scene> make_cornell_box_scene(const SceneOptions& options);

// The closed-form test: a Lambertian square of albedo `albedo` at z = 0 facing +z, under a sphere
// light of radius `radius` and radiance `radiance` centred at height `height` straight above the
// origin, seen by a camera looking straight down at the origin. Its outgoing radiance at the
// origin is albedo · radiance · (radius / height)² (Lambert: L = ρ E / π with E = π L (r/d)²).
struct SphereOverPlane {
    float albedo = 0.5f;
    float radius = 0.5f;
    float height = 2.0f;
    float radiance = 4.0f;
};
std::unique_ptr<Scene> make_sphere_over_plane_scene(const SceneOptions& options,
                                                    const SphereOverPlane& params = {});

} // namespace lumis
