// builtin:materials: one sphere per reflection model of bsdfs/, left to right, on a grey floor
// (left to right as the camera sees them) under a sphere light and the procedural sky: Lambert,
// modified Phong, Blinn–Phong, a rough and a smooth conductor (gold, copper), a rough and a smooth
// dielectric (glass), a thin dielectric, diffuse transmission, coated diffuse and coated conductor
// (pbrt-v4's layered models), and pbrt-v4's mix (half the points the first sphere's red Lambert,
// half the gold). y-up; the sky turns and samples as --env-* say.
#include <memory>

#include "lumis/bsdfs/blinn_phong.h"
#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/coated_diffuse.h"
#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/dielectric.h"
#include "lumis/bsdfs/diffuse_transmission.h"
#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/phong.h"
#include "lumis/bsdfs/thin_dielectric.h"
#include "lumis/lights/procedural_sky.h"
#include "lumis/materials/bsdf_material.h"
#include "lumis/materials/mix_material.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {

namespace {

MicrofacetDistribution ggx(float roughness, VndfMethod vndf) {
    const float a = roughness_to_alpha(roughness);
    return MicrofacetDistribution(MicrofacetType::ggx, a, a, vndf);
}

// Gold's and copper's η and k at R, G, B (pbrt-v4's metal-Au and metal-Cu spectra, reduced).
ConductorBsdf gold(float roughness, VndfMethod vndf) {
    return ConductorBsdf(ggx(roughness, vndf), Spectrum(0.16f, 0.42f, 1.37f),
                         Spectrum(3.47f, 2.40f, 1.82f));
}
ConductorBsdf copper(float roughness, VndfMethod vndf) {
    return ConductorBsdf(ggx(roughness, vndf), Spectrum(0.27f, 0.68f, 1.22f),
                         Spectrum(3.61f, 2.62f, 2.29f));
}

template <typename B>
std::shared_ptr<const Material> share(B b) {
    return std::make_shared<BsdfMaterial>(std::make_shared<B>(std::move(b)));
}

} // namespace

std::unique_ptr<Scene> make_materials_scene(const SceneOptions& options) {
    const Transform view = Transform::look_at({0, 1.9f, 11.5f}, {0, 0.45f, 0}, {0, 1, 0});
    auto scene = std::make_unique<Scene>(PerspectiveCamera(view, 22.0f, 720, 240));
    scene->add_mesh(TriangleMesh::quad({-30, 0, -30}, {-30, 0, 30}, {30, 0, 30}, {30, 0, -30}),
                    std::make_shared<Lambert>(Spectrum(0.45f)));
    const VndfMethod v = options.vndf == VndfMethod::bounded ? VndfMethod::heitz : options.vndf;
    const LayerParams layer;
    const auto red = share(Lambert(Spectrum(0.7f, 0.2f, 0.15f)));
    const std::shared_ptr<const Material> models[] = {
        red,
        share(Phong(Spectrum(0.8f), 200)),
        share(BlinnPhong(Spectrum(0.8f), 200)),
        share(gold(0.1f, options.vndf)),
        share(copper(0, options.vndf)),
        share(DielectricBsdf(1.5f, ggx(0.05f, v))),
        share(DielectricBsdf(1.5f, ggx(0, v))),
        share(ThinDielectricBsdf(1.5f)),
        share(DiffuseTransmissionBsdf(Spectrum(0.3f), Spectrum(0.5f, 0.6f, 0.3f))),
        share(make_coated_diffuse(DielectricBsdf(1.5f, ggx(0.02f, v)), Spectrum(0.15f, 0.3f, 0.6f),
                                  layer)),
        share(make_coated_conductor(DielectricBsdf(1.5f, ggx(0, v)),
                                    ConductorBsdf(ggx(0.3f, options.vndf),
                                                  Spectrum(0.27f, 0.68f, 1.22f) / 1.5f,
                                                  Spectrum(3.61f, 2.62f, 2.29f) / 1.5f),
                                    layer)),
        std::make_shared<MixMaterial>(red, share(gold(0.1f, options.vndf)), 0.5f),
    };
    const int n = int(std::size(models));
    for (int i = 0; i < n; ++i)
        scene->add_sphere(Sphere({0.55f * (n - 1) - 1.1f * i, 0.5f, 0}, 0.5f), models[i]);
    scene->add_sphere(Sphere({-2.0f, 5.0f, 3.0f}, 0.6f), kBlack,
                      AreaEmission{Rgb(40.0f), options.light_sampling});
    if (!options.environment && options.environment_map.path.empty())
        scene->add_light(make_environment(options.environment_map, make_procedural_sky()));
    finish_builtin_scene(*scene, options);
    return scene;
}

} // namespace lumis
