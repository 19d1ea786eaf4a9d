// ObjectBegin/ObjectInstance as pbrt-v4 defines them, by Embree instancing: an instanced scene
// answers every camera ray as the same scene with the copies written out does (point, normals,
// material, parametrisation, alpha cut-outs) while it stores the object's triangles once;
// materials come from the definition's graphics state; area lights inside objects warn and do
// not emit; nesting, redefinition and unknown objects are errors at their location, as in
// pbrt-v4, and an instance may come before its object's definition.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lumis/materials/diffuse_material.h"
#include "lumis/math/error.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "lumis/scene/pbrt/scene_builder.h"
#include "pbrt_text_test.h"
#include "support/temp_dir.h"

namespace lumis::pbrt {
namespace {

class PbrtInstances : public PbrtTextTest {
  protected:
    // The warnings loading `text` gives.
    int warnings_of(const std::string& text) {
        write("scene.pbrt", text);
        SceneBuilder builder(file("scene.pbrt"), {}, settings);
        parse_file(file("scene.pbrt"), builder);
        builder.finish();
        return builder.warnings().count();
    }
};

const std::string kCamera = R"(LookAt 7 -7 8  7 5 0  0 0 1
Camera "perspective" "float fov" [ 50 ]
Film "rgb" "integer xresolution" [ 80 ] "integer yresolution" [ 60 ]
WorldBegin
)";

// A 5 × 5 saddle z = 0.3 x y over [−1, 1]², with its normals and uv: 32 triangles.
std::string saddle(const std::string& extra = "") {
    std::string p, n, uv, idx;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) {
            const double x = -1 + 0.5 * i, y = -1 + 0.5 * j;
            p += fmt::format("{} {} {} ", x, y, 0.3 * x * y);
            const double l = std::sqrt(0.09 * (x * x + y * y) + 1);
            n += fmt::format("{} {} {} ", -0.3 * y / l, -0.3 * x / l, 1 / l);
            uv += fmt::format("{} {} ", (x + 1) / 2, (y + 1) / 2);
            if (i < 4 && j < 4) {
                const int v = 5 * j + i;
                idx += fmt::format("{} {} {} {} {} {} ", v, v + 1, v + 6, v, v + 6, v + 5);
            }
        }
    return fmt::format("Shape \"trianglemesh\" \"point3 P\" [ {}] \"normal N\" [ {}] "
                       "\"point2 uv\" [ {}] \"integer indices\" [ {}] {}\n",
                       p, n, uv, idx, extra);
}

// The object's body: its own transforms and materials, a mesh, a sphere, a disk and a quad cut
// out by a checkerboard alpha (kept where the texture is 1, gone where it is 0).
std::string thing() {
    return "  Material \"diffuse\" \"rgb reflectance\" [ 0.8 0.2 0.1 ]\n  AttributeBegin\n"
           "    Rotate 20 1 0 0\n    " +
           saddle() +
           "  AttributeEnd\n"
           "  AttributeBegin\n    Translate 0 0 1.2\n"
           "    Material \"diffuse\" \"rgb reflectance\" [ 0.1 0.3 0.9 ]\n"
           "    Shape \"sphere\" \"float radius\" 0.4\n  AttributeEnd\n"
           "  AttributeBegin\n    Translate 0 0 -0.6\n    Shape \"disk\" \"float radius\" 0.7\n"
           "  AttributeEnd\n"
           "  AttributeBegin\n    Translate 0 1.3 0.2 Rotate 80 1 0 0\n"
           "    Material \"diffuse\" \"rgb reflectance\" [ 0.55 0.5 0.5 ]\n"
           "    Shape \"trianglemesh\" \"point3 P\" [ -1 -0.5 0  1 -0.5 0  1 0.5 0  -1 0.5 0 ]\n"
           "      \"point2 uv\" [ 0 0 1 0 1 1 0 1 ] \"integer indices\" [ 0 1 2 0 2 3 ]\n"
           "      \"texture alpha\" \"cut\"\n  AttributeEnd\n";
}

const std::string kCut = "Texture \"cut\" \"float\" \"checkerboard\" \"float uscale\" 4 "
                         "\"float vscale\" 2\n";

// Where the instances go: rotations, uniform scales (spheres and disks keep their shape, as in
// the copies) for `thing`; non-uniform scales and mirrors for the saddle alone.
const std::vector<std::string> kThingPlacements = {
    "Translate 0 0 0",
    "Translate 4 0 0.5 Rotate 70 0 0 1 Scale 1.3 1.3 1.3",
    "Translate 8 1 0 Rotate 35 1 1 0",
    "Translate 12 0 0 Rotate -120 0.2 1 0.3 Scale 0.7 0.7 0.7",
    "Translate 2 6 0 Rotate 180 0 1 0",
    "Translate 7 6 1 Rotate 45 1 0 0 Rotate 30 0 0 1",
};
const std::vector<std::string> kSaddlePlacements = {
    "Translate 0 11 0 Scale 2 0.5 1",
    "Translate 5 11 0 Rotate 30 1 2 3 Scale 1 1.5 3",
    "Translate 10 11 0 Scale -1 1 1",
    "Translate 14 11 0 Rotate 60 0 1 0 Scale 1 -2 0.5",
};

std::string instanced_file() {
    std::string s = kCamera + kCut + "ObjectBegin \"thing\"\n" + thing() +
                    "ObjectEnd\nObjectBegin \"saddle\"\n  " + saddle() + "ObjectEnd\n";
    for (const auto& t : kThingPlacements)
        s += "AttributeBegin\n  " + t + "\n  ObjectInstance \"thing\"\nAttributeEnd\n";
    for (const auto& t : kSaddlePlacements)
        s += "AttributeBegin\n  " + t + "\n  ObjectInstance \"saddle\"\nAttributeEnd\n";
    return s;
}

std::string copies_file() {
    std::string s = kCamera + kCut;
    for (const auto& t : kThingPlacements)
        s += "AttributeBegin\n  " + t + "\n" + thing() + "AttributeEnd\n";
    for (const auto& t : kSaddlePlacements)
        s += "AttributeBegin\n  " + t + "\n  " + saddle() + "AttributeEnd\n";
    return s;
}

float reflectance_r(const Material* m) {
    const auto* d = dynamic_cast<const DiffuseMaterial*>(m);
    return d ? d->reflectance().r : -1;
}

// Every camera ray of an 80 × 60 image (through pixel centres) against both scenes: the same
// hits to float rounding, except a few rays that graze an edge and meet a surface in one scene
// only or another surface behind it (at most 0.5 %).
TEST_F(PbrtInstances, AnswerEveryRayAsTheCopiesWrittenOutDo) {
    const auto instanced = load(instanced_file());
    const auto copies = load(copies_file());
    // The objects' triangles (thing: its saddle and the cut-out quad; the saddle), once.
    EXPECT_EQ(instanced->embree().triangle_count(), 34u + 32u);
    EXPECT_EQ(copies->embree().triangle_count(),
              kThingPlacements.size() * 34 + kSaddlePlacements.size() * 32);
    const Camera& camera = instanced->camera();
    int rays = 0, hits = 0, different = 0, cut = 0;
    for (int y = 0; y < 60; ++y)
        for (int x = 0; x < 80; ++x) {
            const Ray ray = camera.generate_ray({x + 0.5f, y + 0.5f});
            ++rays;
            auto a = instanced->intersect(ray);
            auto b = copies->intersect(ray);
            if (!a && !b) continue;
            if (!a || !b || std::abs(a->si.t - b->si.t) > 1e-4f * b->si.t) {
                ++different;
                continue;
            }
            ++hits;
            SurfaceInteraction& s = a->si;
            SurfaceInteraction& c = b->si;
            EXPECT_NE(s.instance_id, kNoInstance);
            EXPECT_EQ(c.instance_id, kNoInstance);
            for (int k = 0; k < 3; ++k)
                ASSERT_NEAR(s.p[k], c.p[k], 1e-4f * (1 + std::abs(c.p[k]))) << x << ", " << y;
            EXPECT_GT(dot(s.ng, c.ng), 1 - 1e-5f) << x << ", " << y;
            // Under a non-uniform scale (the saddle alone, pbrt's default material) the copy
            // interpolates its vertex normals transformed and renormalised one by one
            // (TriangleMesh::transformed), the instance transforms the interpolated normal, as
            // pbrt-v4 does for both: the directions differ by up to 1° there, and ∂n/∂u too.
            const bool stretched = reflectance_r(a->material) == 0.5f;
            EXPECT_GT(dot(s.ns, c.ns), 1 - (stretched ? 2e-4f : 1e-5f)) << x << ", " << y;
            EXPECT_EQ(reflectance_r(a->material), reflectance_r(b->material)) << x << ", " << y;
            // A sphere's uv: the instance's is pbrt-v4's, about the object's axes; a sphere in the
            // world (the copy) keeps only its centre and radius, so its uv is about the world's.
            if (reflectance_r(a->material) == 0.1f) continue;
            instanced->parametrise(s);
            copies->parametrise(c);
            EXPECT_NEAR(s.uv.x, c.uv.x, 1e-4f) << x << ", " << y;
            EXPECT_NEAR(s.uv.y, c.uv.y, 1e-4f) << x << ", " << y;
            EXPECT_LT(length(s.dpdu - c.dpdu), 1e-3f * (1 + length(c.dpdu))) << x << ", " << y;
            EXPECT_LT(length(s.dpdv - c.dpdv), 1e-3f * (1 + length(c.dpdv))) << x << ", " << y;
            if (!stretched) {
                EXPECT_LT(length(s.dndu - c.dndu), 1e-3f * (1 + length(c.dndu))) << x << ", " << y;
            }
            // A hit on the cut-out quad lies where its checkerboard is 1: squares (⌊4u⌋, ⌊2v⌋)
            // of even sum.
            if (reflectance_r(a->material) == 0.55f) {
                ++cut;
                EXPECT_EQ((int(std::floor(4 * s.uv.x)) + int(std::floor(2 * s.uv.y))) % 2, 0)
                    << x << ", " << y;
            }
        }
    EXPECT_GT(hits, rays / 8) << "of " << rays;
    EXPECT_LE(different, rays / 200) << "of " << rays;
    EXPECT_GT(cut, 0);
}

TEST_F(PbrtInstances, MaterialsComeFromTheDefinitionsGraphicsState) {
    const auto scene = load(kCamera + R"(
Material "diffuse" "rgb reflectance" [ 0.3 0 0 ]
ObjectBegin "inherits"
  Shape "sphere" "float radius" 0.5
ObjectEnd
ObjectBegin "own"
  Material "diffuse" "rgb reflectance" [ 0.6 0 0 ]
  Shape "sphere" "float radius" 0.5
ObjectEnd
Material "diffuse" "rgb reflectance" [ 0.9 0 0 ]
AttributeBegin Translate 0 0 0 ObjectInstance "inherits" AttributeEnd
AttributeBegin Translate 3 0 0 ObjectInstance "own" AttributeEnd
Translate 6 0 0 Shape "sphere" "float radius" 0.5
)");
    for (const auto& [x, r] : {std::pair{0.0f, 0.3f}, {3.0f, 0.6f}, {6.0f, 0.9f}}) {
        const auto hit = scene->intersect(scene->to_render(Ray{{x, 0, 5}, {0, 0, -1}}));
        ASSERT_TRUE(hit) << x;
        EXPECT_FLOAT_EQ(reflectance_r(hit->material), r) << x;
    }
}

// pbrt-v4: "Area lights not supported with object instancing" (a warning); its instances do not
// emit. Lights stay outside instances.
TEST_F(PbrtInstances, AreaLightsInsideAnObjectWarnAndDoNotEmit) {
    const std::string text = kCamera + R"(
ObjectBegin "lamp"
  AreaLightSource "diffuse" "rgb L" [ 4 4 4 ]
  Shape "sphere" "float radius" 0.5
ObjectEnd
ObjectInstance "lamp"
)";
    EXPECT_EQ(warnings_of(text), 1);
    const auto scene = load(text);
    EXPECT_TRUE(scene->lights().empty());
    const auto hit = scene->intersect(scene->to_render(Ray{{0, 0, 5}, {0, 0, -1}}));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->light, nullptr);
}

TEST_F(PbrtInstances, AnInstanceMayComeBeforeItsDefinitionAndAnEmptyOneDrawsNothing) {
    const auto scene = load(kCamera + R"(
ObjectInstance "later"
ObjectBegin "empty"
ObjectEnd
AttributeBegin Translate 3 0 0 ObjectInstance "empty" AttributeEnd
ObjectBegin "later"
  Shape "sphere" "float radius" 0.5
ObjectEnd
)");
    EXPECT_TRUE(scene->intersect(scene->to_render(Ray{{0, 0, 5}, {0, 0, -1}})));
    EXPECT_FALSE(scene->intersect(scene->to_render(Ray{{3, 0, 5}, {0, 0, -1}})));
}

// The errors pbrt-v4 gives (ErrorExitDeferred in its scene.cpp), at the directive.
TEST_F(PbrtInstances, NestingRedefinitionAndUnknownObjectsAreErrors) {
    struct Case {
        std::string text, expected, then; // `then` follows `expected` in the message
    };
    const std::vector<Case> cases = {
        {kCamera + "ObjectBegin \"a\"\nObjectBegin \"b\"\n",
         "scene.pbrt:6:1: ObjectBegin \"b\" inside the definition of \"a\" (at ",
         "scene.pbrt:5:1): objects cannot be nested"},
        {kCamera + "ObjectBegin \"a\"\nObjectEnd\nObjectBegin \"b\"\nObjectInstance \"a\"\n",
         "scene.pbrt:8:1: ObjectInstance inside the definition of \"b\" (at ",
         "scene.pbrt:7:1): objects cannot be nested"},
        {kCamera + "ObjectBegin \"a\"\nObjectEnd\nObjectBegin \"a\"\nObjectEnd\n",
         "scene.pbrt:7:1: object 'a' is already defined (at ", "scene.pbrt:5:1)"},
        {kCamera + "ObjectEnd\n", "scene.pbrt:5:1: ObjectEnd without a matching ObjectBegin", ""},
        {kCamera + "ObjectBegin \"a\"\nAttributeBegin\nObjectEnd\n",
         "scene.pbrt:7:1: ObjectEnd while the AttributeBegin of ", "scene.pbrt:6:1 is open"},
        {kCamera + "ObjectBegin \"a\"\nAttributeEnd\n",
         "scene.pbrt:6:1: AttributeEnd closes the ObjectBegin of ", "scene.pbrt:5:1"},
        {kCamera + "ObjectBegin \"a\"\n", "scene.pbrt:5:1: ObjectBegin \"a\" is never closed", ""},
        {kCamera + "ObjectBegin \"a\"\nObjectEnd\nObjectInstance \"b\"\n",
         "scene.pbrt:7:1: object 'b' is not defined", ""},
    };
    for (const Case& c : cases) {
        const std::string what = error_of(c.text);
        const size_t at = what.find(c.expected);
        EXPECT_NE(at, std::string::npos)
            << "scene:\n"
            << c.text << "\nerror: '" << what << "'\nexpected: " << c.expected;
        EXPECT_NE(what.find(c.then, at), std::string::npos) << what;
    }
}

} // namespace
} // namespace lumis::pbrt
