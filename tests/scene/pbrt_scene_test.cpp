// The pbrt-v4 scene builder: transforms compose as pbrt's, the camera frames an image as pbrt-v4
// frames it, the render directives map to lumis' settings with pbrt-v4's defaults, lights are
// normalised as pbrt-v4 normalises them, and a bad scene names its file, line and column. The
// shared Cornell box file builds the same scene as the hand-transcribed builtin:cornell-box.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/coated_diffuse.h"
#include "lumis/geometry/disk.h"
#include "lumis/geometry/rectangle.h"
#include "lumis/image/image_io.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/lights/light.h"
#include "lumis/materials/diffuse_material.h"
#include "lumis/math/blackbody.h"
#include "lumis/math/error.h"
#include "lumis/sampling/equal_area.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "lumis/scene/pbrt/scene_builder.h"
#include "pbrt_text_test.h"
#include "support/temp_dir.h"

namespace lumis::pbrt {
namespace {

const std::string kShared = LUMIS_SHARED_DIR;

class PbrtScene : public PbrtTextTest {};

const std::string kCamera = R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 64 ] "integer yresolution" [ 32 ]
WorldBegin
)";

// Distance along the world-space ray (o, d) to the first hit, or -1.
float hit_distance(const Scene& scene, Vec3 o, Vec3 d) {
    const auto hit = scene.intersect(scene.to_render(Ray{o, normalize(d)}));
    return hit ? hit->si.t : -1.0f;
}

TEST_F(PbrtScene, TransformsComposeAsPbrtsDo) {
    // CTM ← CTM · T: the last transform written applies to the shape first.
    const auto scene = load(kCamera + R"(
AttributeBegin
  Translate 10 0 0
  Scale 2 2 2
  Shape "sphere" "float radius" 0.5
AttributeEnd
AttributeBegin
  Rotate 90 0 0 1
  Translate 0 -20 0
  Shape "sphere" "float radius" 1
AttributeEnd
AttributeBegin
  Translate 100 100 100
  Transform [ 1 0 0 0  0 1 0 0  0 0 1 0  0 30 0 1 ]
  ConcatTransform [ 1 0 0 0  0 1 0 0  0 0 1 0  0 0 2 1 ]
  Shape "sphere" "float radius" 1
AttributeEnd
)");
    // Sphere 1: centre (10, 0, 0), radius 1 (scaled by 2).
    EXPECT_NEAR(hit_distance(*scene, {10, 0, -5}, {0, 0, 1}), 4.0f, 1e-4f);
    // Sphere 2: Rotate 90 about z takes (0, −20, 0) to (20, 0, 0).
    EXPECT_NEAR(hit_distance(*scene, {20, 0, -5}, {0, 0, 1}), 4.0f, 1e-4f);
    // Sphere 3: Transform replaces the CTM (translation last, as pbrt writes it), then (0, 0, 2).
    EXPECT_NEAR(hit_distance(*scene, {0, 30, -5}, {0, 0, 1}), 6.0f, 1e-4f);
}

TEST_F(PbrtScene, AttributeEndRestoresTheTransformAndNamedSystemsAreKept) {
    const auto scene = load(kCamera + R"(
AttributeBegin
  Translate 0 5 0
  CoordinateSystem "up5"
AttributeEnd
AttributeBegin
  Translate 50 0 0
  CoordSysTransform "up5"
  Shape "sphere" "float radius" 1
AttributeEnd
TransformBegin
  Translate 0 -7 0
TransformEnd
Shape "sphere" "float radius" 0.5
)");
    EXPECT_NEAR(hit_distance(*scene, {0, 5, -5}, {0, 0, 1}), 4.0f, 1e-4f);
    EXPECT_NEAR(hit_distance(*scene, {0, 0, -5}, {0, 0, 1}), 4.5f, 1e-4f);
    EXPECT_LT(hit_distance(*scene, {50, 0, -5}, {0, 0, 1}), 0);
}

TEST_F(PbrtScene, TheCameraFramesTheImageAsPbrtDoes) {
    // pbrt's LookAt: camera +x = up × view direction, so with up +y looking down +z, image right
    // is world +x; the field of view spans the shorter (vertical) axis.
    const auto scene = load(R"(LookAt 0 0 0  0 0 1  0 1 0
Camera "perspective" "float fov" [ 90 ]
Film "rgb" "integer xresolution" [ 200 ] "integer yresolution" [ 100 ]
WorldBegin
)");
    const Camera& c = scene->camera();
    const Vec3 left = c.generate_ray({0, 50}).d, top = c.generate_ray({100, 0}).d;
    EXPECT_NEAR(left.x, -2 / std::sqrt(5.0f), 1e-5f);
    EXPECT_NEAR(left.z, 1 / std::sqrt(5.0f), 1e-5f);
    EXPECT_NEAR(top.y, 1 / std::sqrt(2.0f), 1e-5f);
    // A mirror before the LookAt (common in pbrt files) flips the image left to right.
    const auto mirrored = load(R"(Scale -1 1 1
LookAt 0 0 0  0 0 1  0 1 0
Camera "perspective" "float fov" [ 90 ]
Film "rgb" "integer xresolution" [ 200 ] "integer yresolution" [ 100 ]
WorldBegin
)");
    EXPECT_NEAR(mirrored->camera().generate_ray({0, 50}).d.x, 2 / std::sqrt(5.0f), 1e-5f);
}

// pbrt-v4's orthographic camera: the screen window in camera-space units (by default
// [-a, a] x [-1, 1] for aspect a), rays along the view direction; the scene is in render space
// (the camera at the origin). Here camera space is world space moved by (0, 0, -5).
TEST_F(PbrtScene, AnOrthographicCameraFramesAsPbrtV4) {
    const auto scene = load(R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "orthographic"
Film "rgb" "integer xresolution" [ 200 ] "integer yresolution" [ 100 ]
WorldBegin
)");
    const Camera& c = scene->camera();
    ASSERT_NE(c.orthographic(), nullptr);
    EXPECT_EQ(c.sample_dimensions(), 2u);
    const Vec3 o = scene->to_render(Vec3(0, 0, -5));
    const auto expect_ray = [&](Vec2 raster, Vec3 origin) {
        const Ray r = c.generate_ray(raster);
        EXPECT_NEAR(distance(r.o, o + origin), 0, 1e-5f) << raster.x << " " << raster.y;
        EXPECT_NEAR(distance(r.d, {0, 0, 1}), 0, 1e-6f);
    };
    expect_ray({0, 0}, {-2, 1, 0}); // the top-left corner: x0 = -2, y1 = 1
    expect_ray({200, 100}, {2, -1, 0});
    expect_ray({50.5f, 25.25f}, {-0.99f, 0.495f, 0});
    // A screen window and a lens: every lens point sees the lensless ray's point on the plane
    // of focus, and the lens is centred on the camera's axis (pbrt-v4).
    const auto lens = load(R"(Camera "orthographic" "float screenwindow" [ -1 3 0 2 ]
  "float lensradius" 0.5 "float focaldistance" 4
Film "rgb" "integer xresolution" [ 100 ] "integer yresolution" [ 50 ]
WorldBegin
)");
    const Camera& l = lens->camera();
    EXPECT_EQ(l.sample_dimensions(), 4u);
    const Vec3 focus(0, 1.6f, 4); // raster (25, 10): x = -1 + 25 * 4/100, y = 2 - 10 * 2/50
    for (const Vec2 u : {Vec2(0.5f, 0.5f), Vec2(1, 0.5f), Vec2(0.1f, 0.8f)}) {
        const Ray r = l.generate_ray({25, 10}, u);
        EXPECT_NEAR(distance(r.o + r.d * ((focus.z - r.o.z) / r.d.z), focus), 0, 1e-5f);
    }
    EXPECT_NEAR(length(l.generate_ray({25, 10}, {0.5f, 0.5f}).o), 0, 1e-6f);
    // The concentric map takes (1, 1/2) to (1, 0): the lens point (r, 0, 0).
    EXPECT_NEAR(distance(l.generate_ray({25, 10}, {1, 0.5f}).o, {0.5f, 0, 0}), 0, 1e-6f);
}

// pbrt-v4's frameaspectratio: the screen window [−f, f] × [−1, 1] (f > 1) or [−1, 1] × [−1/f,
// 1/f] of the frame's aspect f instead of the image's, so a square image of a wide frame is
// squeezed; "screenwindow" still wins. Camera rays at the raster corners, in units of tan(fov/2).
TEST_F(PbrtScene, FrameAspectRatioSetsTheScreenWindow) {
    const auto corner = [&](const std::string& camera, Vec2 raster) {
        const auto scene = load("LookAt 0 0 0  0 0 1  0 1 0\n" + camera + R"(
Film "rgb" "integer xresolution" [ 100 ] "integer yresolution" [ 100 ]
WorldBegin
)");
        const Vec3 d = scene->camera().generate_ray(raster).d;
        return Vec2(d.x / d.z, d.y / d.z);
    };
    const auto expect = [](Vec2 a, Vec2 b) {
        EXPECT_NEAR(a.x, b.x, 1e-5f);
        EXPECT_NEAR(a.y, b.y, 1e-5f);
    };
    const std::string wide =
        R"(Camera "perspective" "float fov" [ 90 ] "float frameaspectratio" 2)";
    expect(corner(wide, {0, 0}), {-2, 1}); // top left
    expect(corner(wide, {100, 100}), {2, -1});
    expect(corner(wide, {50, 50}), {0, 0});
    const std::string tall =
        R"(Camera "perspective" "float fov" [ 90 ] "float frameaspectratio" 0.5)";
    expect(corner(tall, {0, 0}), {-1, 2});
    expect(corner(tall, {100, 100}), {1, -2});
    // Without it, the square image's own aspect: [−1, 1]²; the screen window overrides it.
    expect(corner(R"(Camera "perspective" "float fov" [ 90 ])", {0, 0}), {-1, 1});
    expect(corner(wide + R"( "float screenwindow" [ 0 1 0 1 ])", {0, 0}), {0, 1});
    // The orthographic camera takes it too (its window in camera-space units).
    const auto ortho = load(R"(Camera "orthographic" "float frameaspectratio" 4
Film "rgb" "integer xresolution" [ 10 ] "integer yresolution" [ 10 ]
WorldBegin
)");
    EXPECT_NEAR(ortho->camera().generate_ray({0, 0}).o.x, -4, 1e-5f);
    EXPECT_NE(error_of(R"(Camera "perspective" "float frameaspectratio" 0
WorldBegin
)")
                  .find("scene.pbrt:1:22: frameaspectratio must be positive"),
              std::string::npos);
}

TEST_F(PbrtScene, AScreenWindowAndALensReachTheCamera) {
    const auto scene = load(R"(Camera "perspective" "float fov" [ 90 ] "float lensradius" 0.5
  "float focaldistance" 3 "float screenwindow" [ 0 1 0 1 ]
Film "rgb" "integer xresolution" [ 10 ] "integer yresolution" [ 10 ]
WorldBegin
)");
    const Camera& c = scene->camera();
    EXPECT_EQ(c.sample_dimensions(), 4u);
    // The screen window [0,1]²: the top-left raster corner looks along (0, 1, 1) (camera space
    // is world space here); every lens point sees the same point of the plane of focus.
    for (Vec2 u : {Vec2{0.1f, 0.2f}, Vec2{0.9f, 0.7f}}) {
        const Ray r = c.generate_ray({0, 0}, u);
        const Vec3 at_focus = r.o + r.d * ((3 - r.o.z) / r.d.z);
        EXPECT_NEAR(at_focus.x, 0, 1e-4f);
        EXPECT_NEAR(at_focus.y, 3, 1e-4f);
        EXPECT_NEAR(r.o.z, 0, 1e-6f);
        EXPECT_LE(std::hypot(r.o.x, r.o.y), 0.5f + 1e-6f);
    }
}

TEST_F(PbrtScene, RenderDirectivesBecomeSettingsWithPbrtsDefaults) {
    load(kCamera);
    // pbrt-v4's defaults: zsobol at 16 spp, volpath (path here) to depth 5, a Gaussian filter.
    EXPECT_EQ(settings.sampler, "zsobol");
    EXPECT_EQ(settings.spp, 16);
    EXPECT_EQ(settings.integrator, "path");
    EXPECT_EQ(settings.max_depth, 5);
    EXPECT_EQ(settings.filter, "gaussian");
    EXPECT_FLOAT_EQ(*settings.filter_radius, 1.5f);

    settings = {};
    load(R"(Sampler "stratified" "integer xsamples" 3 "integer ysamples" 5
Integrator "simplepath" "integer maxdepth" 7
PixelFilter "triangle"
Film "rgb" "string filename" "x.png" "float cropwindow" [ 0.25 0.75 0 0.5 ]
Camera "perspective"
WorldBegin
)");
    EXPECT_EQ(settings.sampler, "stratified");
    EXPECT_EQ(settings.spp, 15);
    EXPECT_EQ(settings.max_depth, 7);
    EXPECT_EQ(settings.strategy, "light");
    EXPECT_EQ(settings.filter, "triangle");
    EXPECT_FLOAT_EQ(*settings.filter_radius, 2.0f); // pbrt-v4's triangle default
    EXPECT_EQ(settings.output, "x.png");
    ASSERT_TRUE(settings.crop_window);
    EXPECT_FLOAT_EQ((*settings.crop_window)[1], 0.75f);
}

TEST_F(PbrtScene, AreaLightsAreNormalisedAsPbrtV4Does) {
    // "power" sets the scale to Φ / (π A) (one-sided). pbrt-v4 normalises by the illuminant
    // alone, not by the RGB multiplier (SpectrumToPhotometric), so L = 2 emits 2Φ: we match it.
    const auto scene = load(kCamera + R"(
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 2 2 2 ] "float power" [ 10 ]
  Shape "sphere" "float radius" 0.5
AttributeEnd
AttributeBegin
  Translate 5 0 0
  AreaLightSource "diffuse" "blackbody L" [ 3000 ] "float scale" [ 7 ]
  Shape "sphere" "float radius" 0.5
AttributeEnd
)");
    ASSERT_EQ(scene->lights().size(), 2u);
    const auto* a = dynamic_cast<const DiffuseAreaLight*>(scene->lights()[0].get());
    const auto* b = dynamic_cast<const DiffuseAreaLight*>(scene->lights()[1].get());
    ASSERT_TRUE(a && b);
    const float area = 4 * kPi * 0.25f;
    EXPECT_NEAR(a->radiance().r, 2 * 10 / (kPi * area), 1e-4f);
    // A blackbody has luminance 1 before its scale.
    const Rgb L = b->radiance();
    EXPECT_NEAR(0.2126f * L.r + 0.7152f * L.g + 0.0722f * L.b, 7.0f, 0.02f);
    EXPECT_GT(L.r, L.b); // 3000 K is orange
}

// A narrow band (here 500–510 nm, a green outside the sRGB gamut) reduces to an RGB with a
// negative channel; the light loads, emitting that colour clipped to the gamut in RGB mode.
TEST_F(PbrtScene, AnOutOfGamutSpectralLightIsClippedNotRefused) {
    const auto scene = load(kCamera + R"(
AreaLightSource "diffuse" "spectrum L" [ 490 0 495 1 510 1 515 0 ]
Shape "sphere" "float radius" 0.5
LightSource "point" "spectrum I" [ 490 0 495 1 510 1 515 0 ]
)");
    ASSERT_EQ(scene->lights().size(), 2u);
    const auto* a = dynamic_cast<const DiffuseAreaLight*>(scene->lights()[0].get());
    ASSERT_TRUE(a);
    const Rgb L = a->radiance();
    EXPECT_GE(std::min({L.r, L.g, L.b}), 0.0f);
    EXPECT_EQ(L.r, 0.0f); // the channel the band's reduction makes negative
    EXPECT_GT(L.g, 1.0f);
}

// Point, spot and distant lights given a blackbody keep it for --spectral: at sampled wavelengths
// their emission goes as Planck's law (the ratio of any two lanes within 1e-4), not as the
// smooth uplift of its RGB (off by several %); RGB mode sees the RGB.
TEST_F(PbrtScene, DeltaLightsKeepTheirSpectra) {
    const auto scene = load(kCamera + R"(
LightSource "point" "blackbody I" [ 3000 ] "point3 from" [ 0 0 3 ]
LightSource "spot" "blackbody I" [ 3000 ] "point3 from" [ 0 0 3 ] "point3 to" [ 0 0 0 ]
LightSource "distant" "blackbody L" [ 3000 ] "point3 from" [ 0 0 3 ] "point3 to" [ 0 0 0 ]
)");
    ASSERT_EQ(scene->lights().size(), 3u);
    const Receiver at{{0, 0, 0}, {0, 0, 1}};
    const SampledWavelengths lambda = SampledWavelengths::sample_visible(0.3f);
    for (size_t k = 0; k < 3; ++k) {
        SCOPED_TRACE(scene->lights()[k]->describe());
        const auto s = scene->lights()[k]->sample_li(at, {0.5f, 0.5f}, lambda);
        ASSERT_TRUE(s);
        for (int i = 1; i < 4; ++i)
            EXPECT_NEAR(s->li[i] / s->li[0],
                        planck(lambda.lambda(i), 3000) / planck(lambda.lambda(0), 3000),
                        1e-4 * s->li[i] / s->li[0])
                << "lane " << i << " at " << lambda.lambda(i) << " nm";
        const auto rgb = scene->lights()[k]->sample_li(at, {0.5f, 0.5f}, SampledWavelengths::rgb());
        ASSERT_TRUE(rgb);
        EXPECT_GT(rgb->li.r, rgb->li.b); // 3000 K is orange
    }
}

// As pbrt-v4 samples them: an emitting triangle-mesh quad is two triangle lights, an emitting
// bilinear patch that is a rectangle one rectangle light.
TEST_F(PbrtScene, QuadLightsAreSampledAsPbrtV4SamplesThem) {
    const std::string quad = R"("point3 P" [ -1 -1 3  1 -1 3  1 1 3  -1 1 3 ])";
    const auto triangles = load(kCamera + R"(
AreaLightSource "diffuse" "rgb L" [ 1 1 1 ]
Shape "trianglemesh" "integer indices" [ 0 1 2  0 2 3 ] )" +
                                quad + "\n");
    EXPECT_EQ(triangles->lights().size(), 2u);
    const auto patch = load(kCamera + R"(
AreaLightSource "diffuse" "rgb L" [ 1 1 1 ]
Shape "bilinearmesh" "integer indices" [ 0 1 3 2 ] )" +
                            quad + "\n");
    ASSERT_EQ(patch->lights().size(), 1u);
    const auto* light = dynamic_cast<const DiffuseAreaLight*>(patch->lights()[0].get());
    ASSERT_TRUE(light);
    EXPECT_TRUE(dynamic_cast<const Rectangle*>(&light->shape()));
}

// A whole disk is an exact Disk (one light), placed, scaled and turned as pbrt-v4 places it,
// its inner radius a hole; a partial disk (phimax) stays tessellated.
TEST_F(PbrtScene, DisksAreExactDisksAndOneLight) {
    const auto scene = load(kCamera + R"(
AttributeBegin
  Translate 0 0 2
  Scale 2 2 2
  Rotate 180 1 0 0
  AreaLightSource "diffuse" "rgb L" [ 1 1 1 ] "float power" [ 10 ]
  Shape "disk" "float radius" 0.5 "float innerradius" 0.25 "float height" 0.1
AttributeEnd
AttributeBegin
  Translate 0 3 2
  ReverseOrientation
  AreaLightSource "diffuse" "rgb L" [ 1 1 1 ]
  Shape "disk" "float radius" 0.5
AttributeEnd
AttributeBegin
  Translate 0 -3 2
  AreaLightSource "diffuse" "rgb L" [ 1 1 1 ]
  Shape "disk" "float radius" 0.5 "float phimax" 180
AttributeEnd
)");
    ASSERT_GT(scene->lights().size(), 3u); // the half disk is triangles
    const auto* a = dynamic_cast<const DiffuseAreaLight*>(scene->lights()[0].get());
    const auto* b = dynamic_cast<const DiffuseAreaLight*>(scene->lights()[1].get());
    ASSERT_TRUE(a && b);
    const auto* da = dynamic_cast<const Disk*>(&a->shape());
    const auto* db = dynamic_cast<const Disk*>(&b->shape());
    ASSERT_TRUE(da && db);
    // Rotated half a turn about x: the normal is −z, the height 0.1 (scaled to 0.2) below z = 2.
    EXPECT_LT(length(scene->to_world(da->center()) - Vec3(0, 0, 1.8f)), 1e-5f);
    EXPECT_LT(length(da->normal() - Vec3(0, 0, -1)), 1e-6f);
    EXPECT_FLOAT_EQ(da->radius(), 1.0f);
    EXPECT_FLOAT_EQ(da->inner_radius(), 0.5f);
    EXPECT_NEAR(a->radiance().r, 10 / (kPi * da->area()), 1e-4f);
    EXPECT_LT(length(db->normal() - Vec3(0, 0, -1)), 1e-6f); // ReverseOrientation
    // Exact: a ray just inside the rim hits, one through the hole does not.
    EXPECT_NEAR(hit_distance(*scene, {0.999f, 0, -5}, {0, 0, 1}), 6.8f, 1e-4f);
    EXPECT_EQ(hit_distance(*scene, {1.001f, 0, -5}, {0, 0, 1}), -1.0f);
    EXPECT_EQ(hit_distance(*scene, {0.4f, 0, -5}, {0, 0, 1}), -1.0f);
    const auto hit = scene->intersect(scene->to_render(Ray{{0.7f, 0.1f, -5}, {0, 0, 1}}));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->light, a);
}

// The BSDF a material builds at the point the ray (o, d) hits first.
const Bsdf* bsdf_at(const Scene& scene, Vec3 o, Vec3 d, ScratchBuffer& scratch) {
    const auto hit = scene.intersect(scene.to_render(Ray{o, normalize(d)}));
    if (!hit || !hit->material) return nullptr;
    return hit->material->bsdf(hit->si, SampledWavelengths{}, scratch);
}

TEST_F(PbrtScene, CoatedMaterialsTakePbrtV4sParameters) {
    const auto scene = load(kCamera + R"(
AttributeBegin
  Translate -2 0 0
  Material "coateddiffuse" "rgb reflectance" [ 0.2 0.4 0.6 ] "float thickness" 0.1
    "integer maxdepth" 5 "integer nsamples" 2 "float g" 0.3 "rgb albedo" [ 0.5 0.5 0.5 ]
  Shape "sphere" "float radius" 1
AttributeEnd
AttributeBegin
  Translate 2 0 0
  Material "coatedconductor" "float interface.eta" 1.25 "rgb reflectance" [ 0.25 0.5 0.75 ]
  Shape "sphere" "float radius" 1
AttributeEnd
)");
    ScratchBuffer scratch;
    const auto* d =
        dynamic_cast<const CoatedDiffuseBsdf*>(bsdf_at(*scene, {-2, 0, -5}, {0, 0, 1}, scratch));
    ASSERT_NE(d, nullptr);
    EXPECT_FLOAT_EQ(d->top().eta(), 1.5f); // pbrt-v4's default
    EXPECT_FLOAT_EQ(d->params().thickness, 0.1f);
    EXPECT_EQ(d->params().max_depth, 5);
    EXPECT_EQ(d->params().n_samples, 2);
    EXPECT_FLOAT_EQ(d->params().g, 0.3f);
    EXPECT_NEAR(d->params().albedo.g, 0.5f, 1e-6f);
    const auto* c =
        dynamic_cast<const CoatedConductorBsdf*>(bsdf_at(*scene, {2, 0, -5}, {0, 0, 1}, scratch));
    ASSERT_NE(c, nullptr);
    EXPECT_FLOAT_EQ(c->top().eta(), 1.25f);
    EXPECT_FLOAT_EQ(c->params().thickness, 0.01f); // pbrt-v4's default
    // A reflectance r is the conductor η = 1, k = 2√r / √(1 − r), both relative to the coat.
    EXPECT_NEAR(c->bottom().eta().r, 1 / 1.25f, 1e-6f);
    EXPECT_NEAR(c->bottom().k().r, 2 * 0.5f / std::sqrt(0.75f) / 1.25f, 1e-5f);
    EXPECT_NEAR(c->bottom().k().b, 2 * std::sqrt(0.75f) / 0.5f / 1.25f, 1e-5f);
}

// pbrt-v4's infinite light: the map is in its equal-area square layout, texel (x, y) (y from the
// top row) seen along the light-space direction EqualAreaSquareToSphere((x + ½, y + ½) / n),
// turned into the world by the CTM at the LightSource; "illuminance" scales the map to
// E / (2π/n² Σ_upper Y cos θ), pbrt-v4's formula, which is π/2 for a white map.
TEST_F(PbrtScene, InfiniteLightMapsAreOrientedAndNormalisedAsPbrtV4s) {
    const int n = 16;
    Image map(n, n);
    map.at(3, 5) = Rgb(100.0f);
    write_image(file("spot.pfm"), map);
    Image white(64, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) white.at(x, y) = Rgb(1.0f);
    write_image(file("white.pfm"), white);
    const auto scene = load(kCamera + R"(
AttributeBegin
  Rotate 90 1 0 0
  LightSource "infinite" "string filename" "spot.pfm"
AttributeEnd
)");
    ASSERT_EQ(scene->lights().size(), 1u);
    const Light& env = *scene->lights()[0];
    const Vec3 l = equal_area_square_to_sphere(Vec2(3.5f / n, 5.5f / n));
    const Vec3 w(l.x, -l.z, l.y); // Rotate 90 about x: (x, y, z) → (x, −z, y)
    EXPECT_NEAR(env.le_escaped(w, SampledWavelengths{}).r, 100.0f, 1e-3f);
    EXPECT_EQ(env.le_escaped(-w, SampledWavelengths{}).r, 0.0f);
    EXPECT_EQ(env.le_escaped(Vec3(l.x, l.y, l.z) * -1.0f, SampledWavelengths{}).g, 0.0f);

    const auto lit = load(kCamera + R"(
LightSource "infinite" "string filename" "white.pfm" "float illuminance" 10
)");
    ASSERT_EQ(lit->lights().size(), 1u);
    EXPECT_NEAR(lit->lights()[0]->le_escaped(Vec3(0, 0, 1), SampledWavelengths{}).r, 10 / (kPi / 2),
                0.01f * 10 / (kPi / 2));
}

TEST_F(PbrtScene, NamedMaterialsAndInstancesAreFound) {
    const auto scene = load(kCamera + R"(
MakeNamedMaterial "red" "string type" "diffuse" "rgb reflectance" [ 0.8 0.1 0.1 ]
ObjectBegin "ball"
  NamedMaterial "red"
  Shape "sphere" "float radius" 1
ObjectEnd
AttributeBegin
  Translate -3 0 0
  ObjectInstance "ball"
AttributeEnd
AttributeBegin
  Translate 3 0 0
  ObjectInstance "ball"
AttributeEnd
)");
    for (float x : {-3.0f, 3.0f}) {
        const auto hit = scene->intersect(scene->to_render(Ray{{x, 0, -5}, {0, 0, 1}}));
        ASSERT_TRUE(hit) << x;
        const auto* m = dynamic_cast<const DiffuseMaterial*>(hit->material);
        ASSERT_NE(m, nullptr);
        EXPECT_FLOAT_EQ(m->reflectance().r, 0.8f);
    }
    EXPECT_LT(hit_distance(*scene, {0, 0, -5}, {0, 0, 1}), 0); // the definition itself is not drawn
}

TEST_F(PbrtScene, ErrorsNameTheFileLineAndColumn) {
    struct Case {
        std::string text, expected;
    };
    const std::vector<Case> cases = {
        {kCamera + "NamedMaterial \"nope\"\n",
         "scene.pbrt:5:1: named material 'nope' is not defined"},
        {kCamera + "Camera \"perspective\"\n",
         "scene.pbrt:5:1: Camera must come before WorldBegin"},
        {"Shape \"sphere\"\n", "scene.pbrt:1:1: Shape is only allowed after WorldBegin"},
        {kCamera + "AttributeEnd\n", "scene.pbrt:5:1: AttributeEnd without a matching"},
        {kCamera + "AttributeBegin\n", "scene.pbrt:5:1: AttributeBegin is never closed"},
        {kCamera + "Shape \"plymesh\" \"string filename\" \"missing.ply\"\n", "missing.ply"},
        {kCamera + "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0] \"integer indices\" [0 "
                   "1 5]\n",
         "scene.pbrt:5:53: trianglemesh: index 5 is out of range"},
        {kCamera + "Material \"diffuse\" \"texture reflectance\" \"nope\"\n",
         "texture 'nope' is not defined"},
        {kCamera + "Scale 1 0 1\n", "scene.pbrt:5:1: Scale by 0"},
        {kCamera + "Texture \"c\" \"float\" \"checkerboard\"\n"
                   "Material \"dielectric\" \"texture eta\" \"c\"\n",
         "scene.pbrt:6:23: \"eta\" takes a constant here, not the varying texture 'c'"},
        {"Camera \"realistic\"\nWorldBegin\n",
         "scene.pbrt:1:1: Camera \"realistic\" is not supported"},
        {"Camera \"orthographic\" \"float screenwindow\" [ 0 1 0 ]\nWorldBegin\n",
         "scene.pbrt:1:23: screenwindow expects 4 values"},
        {"\nCamera \"orthographic\" \"float lensradius\" -1\nWorldBegin\n",
         "scene.pbrt:2:1: camera lens radius must be >= 0"},
        {"Camera \"orthographic\" \"float screenwindow\" [ 1 0 0 1 ]\nWorldBegin\n",
         "scene.pbrt:1:1: camera screen window must have x0 < x1"},
        {kCamera + "ObjectInstance \"nope\"\n", "scene.pbrt:5:1: object 'nope' is not defined"},
    };
    for (const Case& c : cases) {
        const std::string what = error_of(c.text);
        EXPECT_NE(what.find(c.expected), std::string::npos)
            << "scene:\n"
            << c.text << "\nerror: '" << what << "'\nexpected: " << c.expected;
    }
}

// pbrt-v4's PixelSensor (film.cpp, PixelSensor::Create): imaging ratio = exposure time (the
// camera's shutter interval) × ISO / 100; a white balance only when asked for.
TEST_F(PbrtScene, FilmIsoShutterAndWhiteBalanceMakeThePixelSensor) {
    EXPECT_TRUE(load(kCamera)->sensor().is_identity());
    const auto scene = load(R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "perspective" "float shutteropen" 0.25 "float shutterclose" 0.75
Film "rgb" "float iso" 400 "float whitebalance" 3000
WorldBegin
)");
    EXPECT_FLOAT_EQ(scene->sensor().imaging_ratio, 2.0f);
    ASSERT_TRUE(scene->sensor().white_balance);
    const Rgb w = *scene->sensor().white_balance * Rgb(1, 1, 1);
    EXPECT_LT(w.r, 1.0f); // a warm light taken for white: red goes down, blue up
    EXPECT_GT(w.b, 1.0f);
    EXPECT_FALSE(
        load("Film \"rgb\" \"float whitebalance\" 0\nWorldBegin\n")->sensor().white_balance);

    EXPECT_NE(error_of("Camera \"perspective\" \"float shutteropen\" 1 \"float shutterclose\" "
                       "1\nWorldBegin\n")
                  .find("scene.pbrt:1:"),
              std::string::npos);
    EXPECT_NE(error_of("Film \"rgb\" \"float iso\" 0\nWorldBegin\n").find("scene.pbrt:1:"),
              std::string::npos);
    EXPECT_NE(error_of("Film \"rgb\" \"float whitebalance\" -5\nWorldBegin\n")
                  .find("must be a temperature"),
              std::string::npos);

    // A camera's measured sensor is not available: a warning, and the CIE observer records.
    write("scene.pbrt", R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "perspective"
Film "rgb" "string sensor" "canon_eos_5d_mkiv"
WorldBegin
Shape "sphere"
)");
    SceneBuilder builder(file("scene.pbrt"), {}, settings);
    parse_file(file("scene.pbrt"), builder);
    EXPECT_TRUE(builder.finish()->sensor().is_identity());
    EXPECT_EQ(builder.warnings().count(), 1);
}

TEST_F(PbrtScene, UnusedAndUnsupportedParametersWarnOnceEach) {
    write("scene.pbrt", kCamera + R"(
Shape "sphere" "float radius" 1 "float radiuss" 2
Shape "sphere" "float radius" 1 "float radiuss" 2
Shape "curve" "point3 P" [ 0 0 0 1 1 1 2 2 2 3 3 3 ]
)");
    SceneBuilder builder(file("scene.pbrt"), {}, settings);
    parse_file(file("scene.pbrt"), builder);
    const auto scene = builder.finish();
    EXPECT_EQ(builder.warnings().count(), 3); // radiuss twice (said once), curve once
}

// Attribute "shape" gives defaults to the shapes after it (a sphere without its own radius takes
// it), and, as in pbrt-v4, a default a shape does not read is not reported.
TEST_F(PbrtScene, AttributesAreDefaultsThatAreNotReportedUnused) {
    write("scene.pbrt", kCamera + R"(
AttributeBegin
  Attribute "shape" "float radius" 0.5
  Shape "sphere"
  Shape "trianglemesh" "point3 P" [ 5 0 0 6 0 0 5 1 0 ] "integer indices" [ 0 1 2 ]
AttributeEnd
Translate 0 3 0
Shape "sphere"
)");
    SceneBuilder builder(file("scene.pbrt"), {}, settings);
    parse_file(file("scene.pbrt"), builder);
    const auto scene = builder.finish();
    EXPECT_EQ(builder.warnings().count(), 0);
    EXPECT_NEAR(hit_distance(*scene, {0, 0, -5}, {0, 0, 1}), 4.5f, 1e-4f);
    EXPECT_NEAR(hit_distance(*scene, {0, 3, -5}, {0, 0, 1}), 4.0f, 1e-4f); // pbrt's radius 1
}

// The shared scene file and the hand transcription in cornell_box.cpp are the same scene: the
// same camera rays hit the same surfaces at the same distances with the same materials.
TEST(PbrtCornellBox, TheFileBuildsTheBuiltinScene) {
    SceneFileSettings settings;
    const auto file = load_pbrt_scene(kShared + "/scenes/cornell-box/scene-v4.pbrt", {}, settings);
    const auto builtin = make_cornell_box_scene({});
    file->set_resolution(256, 256);
    EXPECT_EQ(settings.max_depth, 65);
    EXPECT_EQ(settings.spp, 64);
    EXPECT_EQ(file->lights().size(), builtin->lights().size());
    int hits = 0;
    for (int y = 0; y < 256; y += 8)
        for (int x = 0; x < 256; x += 8) {
            const Vec2 p{float(x) + 0.5f, float(y) + 0.5f};
            const Ray a = file->camera().generate_ray(p), b = builtin->camera().generate_ray(p);
            ASSERT_LT(length(a.d - b.d), 1e-5f);
            const auto ha = file->intersect(a), hb = builtin->intersect(b);
            ASSERT_EQ(bool(ha), bool(hb)) << x << "," << y;
            if (!ha) continue;
            ++hits;
            EXPECT_NEAR(ha->si.t, hb->si.t, 1e-4f * hb->si.t) << x << "," << y;
            EXPECT_EQ(bool(ha->light), bool(hb->light));
            const auto* ma = dynamic_cast<const DiffuseMaterial*>(ha->material);
            const auto* mb = dynamic_cast<const DiffuseMaterial*>(hb->material);
            ASSERT_TRUE(ma && mb);
            EXPECT_EQ(ma->reflectance().r, mb->reflectance().r);
            EXPECT_EQ(ma->reflectance().g, mb->reflectance().g);
        }
    EXPECT_GT(hits, 900);
}

} // namespace
} // namespace lumis::pbrt
