// Built-in scenes: the Veach scene has the classic layout, and the registry rejects typos
// with the list of valid names.
#include <gtest/gtest.h>

#include "lumis/lights/sphere_light.h"
#include "lumis/math/error.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {
namespace {

TEST(BuiltinScenes, VeachSceneHasFourEqualPowerLightsAndAFillLight) {
    const auto scene = make_veach_mis_scene({});
    ASSERT_EQ(scene->lights().size(), 5u);
    std::vector<const SphereLight*> spheres;
    for (const auto& l : scene->lights()) {
        const auto* s = dynamic_cast<const SphereLight*>(l.get());
        ASSERT_NE(s, nullptr);
        spheres.push_back(s);
    }
    // The four row lights: equal power (radius² · radiance constant), small ones on the left.
    for (int i = 0; i < 4; ++i) {
        // 1e-2: the scene file rounds the radii (0.03333² · 901.803 = 1.0018).
        EXPECT_NEAR(spheres[i]->power() / spheres[0]->power(), 1.0, 1e-2);
        if (i > 0) {
            EXPECT_GT(spheres[i]->sphere().center.x, spheres[i - 1]->sphere().center.x);
            EXPECT_GT(spheres[i]->sphere().radius, spheres[i - 1]->sphere().radius);
        }
    }
    EXPECT_EQ(scene->camera().width(), 768);
    EXPECT_EQ(scene->camera().height(), 512);
}

TEST(BuiltinScenes, SmallestLightIsOnTheLeftOfTheImage) {
    const auto scene = make_veach_mis_scene({});
    const auto& cam = scene->camera();
    // Scan the row through the lights' height for the first emitter seen from the left.
    const Sphere smallest = dynamic_cast<const SphereLight&>(*scene->lights()[0]).sphere();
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
    EXPECT_NE(hit->bsdf, nullptr);
    EXPECT_EQ(hit->light, nullptr);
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

} // namespace
} // namespace lumis
