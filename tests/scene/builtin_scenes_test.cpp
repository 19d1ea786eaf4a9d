// Built-in scenes: the Veach scene has the classic layout, and the registry rejects typos
// with the list of valid names.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/geometry/rectangle.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/math/error.h"
#include "lumis/scene/builtin_scenes.h"
#include "lumis/scene/scene_loader.h"

namespace lumis {
namespace {

// The sphere a built-in sphere light emits from (render space).
const Sphere& sphere_of(const Light& l) {
    return dynamic_cast<const Sphere&>(dynamic_cast<const DiffuseAreaLight&>(l).shape());
}

// The BSDF at a hit, through its material.
const Bsdf* bsdf_of(const SurfaceHit& hit) {
    static thread_local ScratchBuffer scratch;
    return hit.material ? hit.material->bsdf(hit.si, SampledWavelengths::rgb(), scratch) : nullptr;
}

TEST(BuiltinScenes, VeachSceneHasFourEqualPowerLightsAndAFillLight) {
    const auto scene = make_veach_mis_scene({});
    ASSERT_EQ(scene->lights().size(), 5u);
    std::vector<const DiffuseAreaLight*> spheres;
    for (const auto& l : scene->lights()) {
        const auto* s = dynamic_cast<const DiffuseAreaLight*>(l.get());
        ASSERT_NE(s, nullptr);
        ASSERT_NE(dynamic_cast<const Sphere*>(&s->shape()), nullptr);
        spheres.push_back(s);
    }
    // The four row lights: equal power (radius² · radiance constant), small ones on the left.
    for (int i = 0; i < 4; ++i) {
        // 1e-2: the scene file rounds the radii (0.03333² · 901.803 = 1.0018).
        EXPECT_NEAR(spheres[i]->power() / spheres[0]->power(), 1.0, 1e-2);
        if (i > 0) {
            EXPECT_GT(sphere_of(*spheres[i]).center.x, sphere_of(*spheres[i - 1]).center.x);
            EXPECT_GT(sphere_of(*spheres[i]).radius, sphere_of(*spheres[i - 1]).radius);
        }
    }
    EXPECT_EQ(scene->camera().width(), 768);
    EXPECT_EQ(scene->camera().height(), 512);
}

TEST(BuiltinScenes, SmallestLightIsOnTheLeftOfTheImage) {
    const auto scene = make_veach_mis_scene({});
    const auto& cam = scene->camera();
    // Scan the row through the lights' height for the first emitter seen from the left.
    const Sphere& smallest = sphere_of(*scene->lights()[0]);
    bool found = false;
    for (int y = 0; y < cam.height() && !found; ++y)
        for (int x = 0; x < cam.width() / 2 && !found; ++x) {
            const auto hit = scene->intersect(cam.generate_ray({x + 0.5f, y + 0.5f}));
            if (hit && hit->light == scene->lights()[0].get()) found = true;
        }
    EXPECT_TRUE(found) << "the light of radius " << smallest.radius
                       << " should be seen in the left half";
}

TEST(BuiltinScenes, CameraSeesThePlatesInTheLowerMiddle) {
    const auto scene = make_veach_mis_scene({});
    const auto& cam = scene->camera();
    const auto hit = scene->intersect(cam.generate_ray({384, 400}));
    ASSERT_TRUE(hit.has_value());
    EXPECT_NE(bsdf_of(*hit), nullptr);
    EXPECT_EQ(hit->light, nullptr);
}

// The classic layout light by light (pbrt-v3-scenes veach-mis): the four row lights, small to
// large from left to right, and the fill light up and to the right.
TEST(BuiltinScenes, VeachLightsHaveTheClassicPositionsSizesAndRadiance) {
    const auto scene = make_veach_mis_scene({});
    const struct {
        Vec3 center;
        float radius, radiance;
    } expected[5] = {{{-3.75f, 0, 0}, 0.03333f, 901.803f},
                     {{-1.25f, 0, 0}, 0.1f, 100.0f},
                     {{1.25f, 0, 0}, 0.3f, 11.1111f},
                     {{3.75f, 0, 0}, 0.9f, 1.23457f},
                     {{10, 10, 4}, 0.5f, 800.0f}};
    ASSERT_EQ(scene->lights().size(), 5u);
    for (int i = 0; i < 5; ++i) {
        const Sphere& l = sphere_of(*scene->lights()[i]);
        EXPECT_EQ(l.center, scene->to_render(expected[i].center)) << "light " << i;
        EXPECT_FLOAT_EQ(l.radius, expected[i].radius) << "light " << i;
        const auto& emitter = dynamic_cast<const DiffuseAreaLight&>(*scene->lights()[i]);
        EXPECT_EQ(emitter.radiance(), Rgb(expected[i].radiance)) << "light " << i;
        EXPECT_EQ(emitter.sampling(), AreaSampling::solid_angle) << "light " << i;
    }
    // The scene option reaches every light.
    SceneOptions by_area;
    by_area.light_sampling = AreaSampling::area;
    const auto area_scene = make_veach_mis_scene(by_area);
    for (const auto& l : area_scene->lights())
        EXPECT_EQ(dynamic_cast<const DiffuseAreaLight&>(*l).sampling(), AreaSampling::area);
}

// Looking at each plate's middle (x = 0, halfway between its edges) from the camera: the plate
// is a diffuse base (0.07, 0.09, 0.13) plus a Phong lobe ρs = 0.25. At wo = wi = normal the Phong
// lobe is at its peak ρs (n+2)/(2π), which gives the exponent n: 80000, 5000, 800, 200 from the
// back plate to the front one. 60° away from the mirror direction only the base is left.
TEST(BuiltinScenes, VeachPlatesGoFromSharpAtTheBackToRoughAtTheFront) {
    const auto scene = make_veach_mis_scene({});
    const float edges[4][4] = {{-2.70651f, 0.25609f, -2.08375f, -0.526323f},
                               {-3.28825f, 1.36972f, -2.83856f, 0.476536f},
                               {-3.73096f, 2.70046f, -3.43378f, 1.74564f},
                               {-3.99615f, 4.0667f, -3.82069f, 3.08221f}};
    const float exponents[4] = {80000, 5000, 800, 200};
    const Vec3 eye(0, 2, 15);
    const Vec3 normal(0, 0, 1), off_mirror(std::sin(1.0472f), 0, std::cos(1.0472f));
    for (int i = 0; i < 4; ++i) {
        const Vec3 middle(0, 0.5f * (edges[i][0] + edges[i][2]),
                          0.5f * (edges[i][1] + edges[i][3]));
        const auto hit = scene->intersect(scene->to_render(Ray{eye, normalize(middle - eye)}));
        ASSERT_TRUE(hit.has_value()) << "plate " << i;
        ASSERT_NEAR(distance(hit->si.p, scene->to_render(middle)), 0, 1e-3f)
            << "plate " << i << " is hidden";
        ASSERT_NE(bsdf_of(*hit), nullptr);
        const Spectrum peak = bsdf_of(*hit)->eval(normal, normal);
        const double n = (peak.g - 0.09 / kPi) * 2 * kPi / 0.25 - 2;
        EXPECT_NEAR(n, exponents[i], 1e-3 * exponents[i]) << "plate " << i;
        const Spectrum base = bsdf_of(*hit)->eval(normal, off_mirror);
        EXPECT_NEAR(base.r, 0.07f / kPi, 1e-6f) << "plate " << i;
        EXPECT_NEAR(base.g, 0.09f / kPi, 1e-6f) << "plate " << i;
        EXPECT_NEAR(base.b, 0.13f / kPi, 1e-6f) << "plate " << i;
    }
    // Floor and back wall: grey Lambert 0.4.
    for (const Vec3 target : {Vec3(0, -4.14615f, 8), Vec3(-6, 6, -2)}) {
        const auto hit = scene->intersect(scene->to_render(Ray{eye, normalize(target - eye)}));
        ASSERT_TRUE(hit.has_value());
        ASSERT_NEAR(distance(hit->si.p, scene->to_render(target)), 0, 1e-3f);
        EXPECT_NEAR(bsdf_of(*hit)->eval(normal, off_mirror).g, 0.4f / kPi, 1e-6f);
    }
}

// The camera: at (0, 2, 15) looking at (0, −2, 2.5), 28° across the image height (the smaller
// axis of 768×512): the top and bottom edge centres are 14° off the view direction.
TEST(BuiltinScenes, VeachCameraHasTwentyEightDegreesAcrossTheHeight) {
    const auto scene = make_veach_mis_scene({});
    const auto& cam = scene->camera();
    ASSERT_NE(cam.perspective(), nullptr);
    EXPECT_FLOAT_EQ(cam.perspective()->fov_degrees(), 28.0f);
    const Vec3 view = normalize(Vec3(0, -4, -12.5f));
    const Ray centre = cam.generate_ray({384, 256});
    EXPECT_NEAR(distance(centre.o, scene->to_render(Vec3(0, 2, 15))), 0, 1e-5f);
    EXPECT_NEAR(dot(centre.d, view), 1, 1e-6f);
    const float half = 14 * kPi / 180;
    EXPECT_NEAR(std::acos(dot(cam.generate_ray({384, 0}).d, view)), half, 1e-4f);
    EXPECT_NEAR(std::acos(dot(cam.generate_ray({384, 512}).d, view)), half, 1e-4f);
    EXPECT_GT(cam.generate_ray({384, 0}).d.y, centre.d.y); // the image top looks up
    EXPECT_NEAR(std::acos(dot(cam.generate_ray({0, 256}).d, view)),
                std::atan(1.5f * std::tan(half)), 1e-4f);
}

// Every parameter of the closed-form scene is used: the light's centre, radius and radiance, the
// plane's albedo, and the camera straight above the origin looking down.
TEST(BuiltinScenes, SphereOverPlaneUsesEveryParameter) {
    const SphereOverPlane p{0.8f, 0.25f, 3.0f, 10.0f};
    SceneOptions options;
    options.light_sampling = AreaSampling::area;
    const auto scene = make_sphere_over_plane_scene(options, p);
    ASSERT_EQ(scene->lights().size(), 1u);
    const Sphere& light = sphere_of(*scene->lights()[0]);
    EXPECT_EQ(light.center, scene->to_render(Vec3(0, 0, 3.0f)));
    EXPECT_FLOAT_EQ(light.radius, 0.25f);
    const auto& emitter = dynamic_cast<const DiffuseAreaLight&>(*scene->lights()[0]);
    EXPECT_EQ(emitter.radiance(), Rgb(10.0f));
    EXPECT_EQ(emitter.sampling(), AreaSampling::area);

    const auto& cam = scene->camera();
    const Ray centre = cam.generate_ray({0.5f * cam.width(), 0.5f * cam.height()});
    EXPECT_NEAR(centre.d.z, -1, 1e-6f);
    const auto hit = scene->intersect(centre);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(length(hit->si.p - scene->to_render(Vec3(0, 0, 0))), 0, 1e-5f);
    ASSERT_NE(bsdf_of(*hit), nullptr);
    EXPECT_EQ(hit->light, nullptr);
    const Vec3 n(0, 0, 1), wi = normalize(Vec3(0.3f, -0.2f, 0.9f));
    EXPECT_NEAR(bsdf_of(*hit)->eval(n, wi).g, 0.8f / kPi, 1e-6f);
    // The emitter is seen from below.
    const auto up = scene->intersect(scene->to_render(Ray{{0, 0, 0.1f}, {0, 0, 1}}));
    ASSERT_TRUE(up.has_value());
    EXPECT_EQ(up->light, scene->lights()[0].get());
    EXPECT_NEAR(up->si.t, 3.0f - 0.25f - 0.1f, 1e-5f);
}

// builtin:materials: a camera ray through the middle of each sphere, in order from the left of
// the image, finds that model's BSDF (by its description).
TEST(BuiltinScenes, MaterialsSceneShowsEveryModelLeftToRight) {
    const auto scene = make_materials_scene({});
    const char* const models[] = {
        "lambert",    "phong", "blinn-phong",          "conductor", "conductor", "dielectric",
        "dielectric", "thin",  "diffuse transmission", "layered",   "layered"};
    const Camera& camera = scene->camera();
    const int n = int(std::size(models));
    int found = 0;
    for (int x = 0, k = 0; x < camera.width() && k < n; ++x) {
        const auto hit = scene->intersect(camera.generate_ray(Vec2(x + 0.5f, 123.5f)));
        if (!hit || scene->to_world(hit->si.p).y < 0.01f) continue; // the sky or the floor
        const Bsdf* b = bsdf_of(*hit);
        ASSERT_NE(b, nullptr);
        // A sphere's first pixel: the model expected next (spheres are ~60 pixels wide).
        if (b->describe().rfind(models[k], 0) == 0) {
            ++found;
            ++k;
            x += 40;
        }
    }
    EXPECT_EQ(found, n);
}

// The lecture's area light is a rectangle: ONE light, which a hit on either of its two triangles
// finds. The Cornell box's light keeps its two triangles, as its scene file and pbrt-v4 do.
TEST(BuiltinScenes, RectangleLightsAreOneLightFoundFromBothTriangles) {
    const auto cornell = make_cornell_box_scene({});
    EXPECT_EQ(cornell->lights().size(), 2u);
    for (const auto& scene : {make_area_light_scene({})}) {
        std::vector<uint32_t> rectangles;
        for (uint32_t i = 0; i < scene->lights().size(); ++i) {
            const auto* area = dynamic_cast<const DiffuseAreaLight*>(&scene->light(i));
            if (area && dynamic_cast<const Rectangle*>(&area->shape())) rectangles.push_back(i);
        }
        ASSERT_EQ(rectangles.size(), 1u);
        const auto& r = dynamic_cast<const Rectangle&>(
            dynamic_cast<const DiffuseAreaLight&>(scene->light(rectangles[0])).shape());
        // Straight at a point on either side of the diagonal: one in each triangle.
        std::vector<unsigned> primitives;
        for (Vec2 ab : {Vec2(0.9f, 0.1f), Vec2(0.1f, 0.9f)}) {
            const Vec3 p = r.corner() + r.ex() * ab.x + r.ey() * ab.y;
            const Vec3 o = p + r.normal() * 0.1f;
            const auto hit = scene->intersect(Ray{o, -r.normal()});
            ASSERT_TRUE(hit);
            EXPECT_EQ(hit->light_index, rectangles[0]);
            EXPECT_EQ(hit->light, &scene->light(rectangles[0]));
            primitives.push_back(hit->si.primitive_id);
        }
        EXPECT_NE(primitives[0], primitives[1]);
    }
}

TEST(BuiltinScenes, UnknownNameListsTheValidOnes) {
    try {
        make_builtin_scene("veach", {});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("veach-mis"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("sphere-over-plane"), std::string::npos);
    }
}

// Veach's figure is direct light: the scene asks for depth 1, as a scene file's Integrator would
// (the command line still overrides it); the others keep lumis' default.
TEST(BuiltinScenes, VeachSceneAsksForDirectLightOnly) {
    EXPECT_EQ(load_scene("builtin:veach-mis", {}).settings.max_depth, std::optional<int>(1));
    EXPECT_FALSE(load_scene("builtin:cornell-box", {}).settings.max_depth);
}

} // namespace
} // namespace lumis
