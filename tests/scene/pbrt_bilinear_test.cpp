// pbrt-v4's "bilinearmesh" read as exact patches: a curved patch is hit on z = xy itself (not
// on two triangles), with pbrt-v4's uv; a parallelogram is two triangles, an emitting rectangle
// one rectangle light and an emitting curved patch one patch light; the patches work inside
// ObjectBegin/ObjectInstance and with an alpha texture there; ReverseOrientation flips them; a
// PLY file's quads are patches too, as pbrt-v4 reads them.
#include <gtest/gtest.h>

#include <string>

#include "lumis/lights/diffuse_area_light.h"
#include "pbrt_text_test.h"

namespace lumis::pbrt {
namespace {

const std::string kCamera = R"(LookAt 0.5 0.5 5  0.5 0.5 0  0 1 0
Camera "perspective" "float fov" [ 40 ]
Film "rgb" "integer xresolution" [ 32 ] "integer yresolution" [ 32 ]
WorldBegin
)";
// z = xy over the unit square.
const std::string kSaddle =
    R"(Shape "bilinearmesh" "point3 P" [ 0 0 0  1 0 0  0 1 0  1 1 1 ] "integer indices" [ 0 1 2 3 ])";

class PbrtBilinear : public PbrtTextTest {
  protected:
    std::optional<SurfaceHit> down(const Scene& s, float x, float y) {
        return s.intersect(s.to_render(Ray{{x, y, 5}, {0, 0, -1}}));
    }
};

TEST_F(PbrtBilinear, ACurvedPatchIsHitOnTheSurfaceWithPbrtsUv) {
    const auto scene = load(kCamera + kSaddle + "\n");
    EXPECT_EQ(scene->embree().triangle_count(), 0u);
    auto hit = down(*scene, 0.3f, 0.6f);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(scene->to_world(hit->si.p).z, 0.18f, 1e-6f); // two triangles would give 0.3
    scene->parametrise(hit->si);
    EXPECT_NEAR(hit->si.uv.x, 0.3f, 1e-6f);
    EXPECT_NEAR(hit->si.uv.y, 0.6f, 1e-6f);
    EXPECT_GT(hit->si.ng.z, 0);
    const auto reversed = load(kCamera + "ReverseOrientation\n" + kSaddle + "\n");
    EXPECT_LT(down(*reversed, 0.3f, 0.6f)->si.ng.z, 0);
}

TEST_F(PbrtBilinear, AParallelogramIsTwoTrianglesThatKeepThePatchUv) {
    const auto scene =
        load(kCamera + R"(Shape "bilinearmesh" "point3 P" [ 0 0 0  1 0 0  0.5 1 0  1.5 1 0 ]
)");
    EXPECT_EQ(scene->embree().triangle_count(), 2u);
    // p = (u + v/2, v): at (0.9, 0.2), u = 0.8, v = 0.2 (in the triangle p00 p11 p01 too).
    for (const Vec2 at : {Vec2(0.9f, 0.2f), Vec2(0.6f, 0.8f)}) {
        auto hit = down(*scene, at.x, at.y);
        ASSERT_TRUE(hit);
        scene->parametrise(hit->si);
        EXPECT_NEAR(hit->si.uv.x, at.x - at.y / 2, 1e-6f);
        EXPECT_NEAR(hit->si.uv.y, at.y, 1e-6f);
    }
}

TEST_F(PbrtBilinear, EmittingPatchesAreRectangleAndPatchLights) {
    const auto scene = load(kCamera + R"(AttributeBegin
AreaLightSource "diffuse" "rgb L" [ 1 1 1 ]
Shape "bilinearmesh" "point3 P" [ 0 0 0  1 0 0  0 1 0  1 1 0   0 0 1  1 0 1  0 1 1  1 1 2 ]
    "integer indices" [ 0 1 2 3  4 5 6 7 ]
AttributeEnd
)");
    ASSERT_EQ(scene->lights().size(), 2u);
    std::vector<std::string> kinds;
    for (const auto& l : scene->lights())
        kinds.emplace_back(dynamic_cast<const DiffuseAreaLight&>(*l).shape().kind());
    EXPECT_EQ(kinds, (std::vector<std::string>{"rectangle", "bilinear patch"}));
    const auto hit = down(*scene, 0.5f, 0.5f);
    ASSERT_TRUE(hit && hit->light);
    EXPECT_EQ(hit->light, scene->lights()[1].get()); // the curved patch above the rectangle
}

TEST_F(PbrtBilinear, PatchesWorkInInstancesWithAnAlphaTexture) {
    // u < 0.5 is cut out (checkerboard 0 there, 1 beyond).
    const auto scene = load(kCamera + R"(Texture "a" "float" "checkerboard" "float uscale" [ 2 ]
    "float tex1" [ 0 ] "float tex2" [ 1 ]
ObjectBegin "saddle"
Shape "bilinearmesh" "point3 P" [ 0 0 0  1 0 0  0 1 0  1 1 1 ] "texture alpha" "a"
ObjectEnd
AttributeBegin
Translate 0 0 1
ObjectInstance "saddle"
AttributeEnd
)");
    EXPECT_FALSE(down(*scene, 0.25f, 0.6f));
    auto hit = down(*scene, 0.75f, 0.6f);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(scene->to_world(hit->si.p).z, 1.45f, 1e-5f);
    scene->parametrise(hit->si);
    EXPECT_NEAR(hit->si.uv.x, 0.75f, 1e-5f);
    EXPECT_GT(hit->si.ng.z, 0);
}

TEST_F(PbrtBilinear, APlyFilesQuadsAreBilinearPatchesAsInPbrtV4) {
    // A curved quad (boundary order f0 f1 f2 f3 = p00 p10 p11 p01 of z = xy), a flat one and a
    // triangle beside them.
    write("mesh.ply", R"(ply
format ascii 1.0
element vertex 11
property float x
property float y
property float z
element face 3
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
1 1 1
0 1 0
2 0 0
3 0 0
3 1 0
2 1 0
4 0 0
5 0 0
4 1 0
4 0 1 2 3
4 4 5 6 7
3 8 9 10
)");
    const auto scene = load(kCamera + R"(Shape "plymesh" "string filename" "mesh.ply")" + "\n");
    EXPECT_EQ(scene->embree().triangle_count(), 3u); // the flat quad's two and the triangle
    auto hit = down(*scene, 0.3f, 0.6f);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(scene->to_world(hit->si.p).z, 0.18f, 1e-6f);
    EXPECT_GT(hit->si.ng.z, 0);
    scene->parametrise(hit->si);
    EXPECT_NEAR(hit->si.uv.x, 0.3f, 1e-6f);
    EXPECT_NEAR(hit->si.uv.y, 0.6f, 1e-6f);
    EXPECT_TRUE(down(*scene, 2.5f, 0.5f));
    EXPECT_TRUE(down(*scene, 4.2f, 0.2f));
    EXPECT_FALSE(down(*scene, 4.8f, 0.8f));
}

TEST_F(PbrtBilinear, BadIndicesAreErrorsAtTheirLocation) {
    EXPECT_NE(error_of(kCamera + R"(Shape "bilinearmesh" "point3 P" [ 0 0 0  1 0 0  0 1 0  1 1 1 ]
    "integer indices" [ 0 1 2 ])")
                  .find("multiple of 4"),
              std::string::npos);
    EXPECT_NE(error_of(kCamera + R"(Shape "bilinearmesh" "point3 P" [ 0 0 0  1 0 0  0 1 0  1 1 1 ]
    "integer indices" [ 0 1 2 7 ])")
                  .find("index 7 is out of range"),
              std::string::npos);
}

} // namespace
} // namespace lumis::pbrt
