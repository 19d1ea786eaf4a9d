// The pixel footprint at a surface point (Scene::set_footprint, after pbrt-v4's
// Camera::Approximate_dp_dxy): its size worked out by hand for a fronto-parallel plane, its
// growth with distance and with the obliquity of the plane, pbrt-v4's scale max(1/8, 1/√spp), the
// uv derivatives it gives, and its effect on an image texture: a wide footprint reads a coarse
// MIP level (the mean of a fine checker of texels), a narrow one the texel itself.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "image/texel_checks.h"
#include "lumis/image/png_io.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "lumis/scene/scene.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

// Camera at the origin looking down +z, 45° field of view, n × n pixels.
PerspectiveCamera camera(int n = 16) { return PerspectiveCamera(Transform{}, 45, n, n); }

TEST(Footprint, AFrontoParallelPlaneAheadMatchesTheHandComputedSize) {
    // One raster step on the z = 1 plane is s = 2 tan 22.5° / 16. Along the film's diagonal the
    // smallest change of the unit direction for one step is at the corner raster (16, 16),
    // direction (t, −t, 1) with t = tan 22.5°: the chord between the unit vectors of (t, −t, 1)
    // and (t + s, −t, 1), 0.04104. At distance 5 straight ahead the footprint is 5 times that,
    // nearly (the ray (0, 0, 1) + δ meets the plane a little farther).
    const float t = std::tan(22.5f * kPi / 180), s = 2 * t / 16;
    const float dir = length(normalize(Vec3(t, -t, 1)) - normalize(Vec3(t + s, -t, 1)));
    Vec3 dpdx, dpdy;
    camera().approximate_dp_dxy({0, 0, 5}, {0, 0, -1}, 1, dpdx, dpdy);
    EXPECT_NEAR(length(dpdx), 5 * dir, 0.005 * 5 * dir);
    EXPECT_NEAR(length(dpdy), 5 * dir, 0.005 * 5 * dir);
    EXPECT_NEAR(dpdx.z, 0, 1e-6); // in the plane
    EXPECT_NEAR(dpdy.z, 0, 1e-6);
    EXPECT_GT(length(cross(dpdx, dpdy)), 0.9f * length(dpdx) * length(dpdy)); // nearly across
    // Twice as far, twice as wide; a quarter of the scale, a quarter of the size.
    Vec3 far_x, far_y, small_x, small_y;
    camera().approximate_dp_dxy({0, 0, 10}, {0, 0, -1}, 1, far_x, far_y);
    camera().approximate_dp_dxy({0, 0, 5}, {0, 0, -1}, 0.25f, small_x, small_y);
    EXPECT_NEAR(length(far_x), 2 * length(dpdx), 1e-4);
    EXPECT_NEAR(length(small_x), 0.25f * length(dpdx), 1e-6);
}

TEST(Footprint, AnObliquePlaneStretchesIt) {
    // The plane tilted 60° about the y axis: the footprint along the tilt grows by 1/cos 60°,
    // across it stays; the total area grows by 2 (to first order in the footprint: a fine
    // camera, 1024², keeps the second-order part below 0.5 %).
    const float c = 0.5f, sn = std::sqrt(0.75f);
    Vec3 fx, fy, gx, gy;
    camera(1024).approximate_dp_dxy({0, 0, 5}, {0, 0, -1}, 1, fx, fy);
    camera(1024).approximate_dp_dxy({0, 0, 5}, {-sn, 0, -c}, 1, gx, gy);
    const float area_f = length(cross(fx, fy)), area_g = length(cross(gx, gy));
    EXPECT_NEAR(area_g / area_f, 1 / c, 0.01);
    EXPECT_NEAR(std::abs(dot(gx, Vec3(-sn, 0, -c))), 0, 1e-4); // still in the tangent plane
}

TEST(Footprint, ACameraRaysFootprintIsOneRasterStepAtItsHit) {
    // Straight ahead at distance 5 the neighbouring rays through raster + (1, 0) and + (0, 1)
    // land 5 s away on a fronto-parallel plane (s = 2 tan 22.5° / 16), a quarter of that at
    // scale ¼; the pinhole's estimate for deeper hits is smaller (the film corner's step).
    const float s = 2 * std::tan(22.5f * kPi / 180) / 16;
    Vec3 dx, dy;
    camera().ray_dp_dxy({0, 0, 0}, {0, 0, 5}, {0, 0, -1}, 1, dx, dy);
    EXPECT_NEAR(dx.x, 5 * s, 1e-5);
    EXPECT_NEAR(dx.y, 0, 1e-6);
    EXPECT_NEAR(dy.y, -5 * s, 1e-5); // raster y runs down
    camera().ray_dp_dxy({0, 0, 0}, {0, 0, 5}, {0, 0, -1}, 0.25f, dx, dy);
    EXPECT_NEAR(dx.x, 1.25f * s, 1e-6);
    // A thin lens focused on the plane: from any lens point the neighbours meet the plane where
    // the pinhole's do, so the footprint is the same.
    CameraOptions lens;
    lens.lens_radius = 0.5f;
    lens.focal_distance = 5;
    const PerspectiveCamera thin(Transform{}, 45, 16, 16, lens);
    thin.ray_dp_dxy({0.3f, -0.2f, 0}, {1, 0.5f, 5}, {0, 0, -1}, 1, dx, dy);
    EXPECT_NEAR(dx.x, 5 * s, 1e-5);
    EXPECT_NEAR(dx.y, 0, 1e-5);
    EXPECT_NEAR(dy.y, -5 * s, 1e-5);
    // Out of focus (at 10) on a tilted plane the neighbours leave the lens point at another
    // angle than the pinhole's and meet the plane elsewhere.
    const Vec3 tilted = normalize(Vec3(-1, 0, -1));
    Vec3 px, py;
    camera().ray_dp_dxy({0, 0, 0}, {2, 1, 10}, tilted, 1, px, py);
    thin.ray_dp_dxy({0.3f, -0.2f, 0}, {2, 1, 10}, tilted, 1, dx, dy);
    EXPECT_GT(length(dx - px), 0.01f * length(px));
}

TEST(Footprint, UvDerivativesSolveTheTangentPlane) {
    SurfaceInteraction si;
    si.dpdu = {8, 0, 0};
    si.dpdv = {0, 4, 0};
    si.set_footprint({0.2f, 0.1f, 0}, {0, 0.3f, 0});
    EXPECT_NEAR(si.dudx, 0.025f, 1e-7);
    EXPECT_NEAR(si.dvdx, 0.025f, 1e-7);
    EXPECT_NEAR(si.dudy, 0, 1e-7);
    EXPECT_NEAR(si.dvdy, 0.075f, 1e-7);
    // Degenerate tangents: no footprint in uv rather than infinities.
    SurfaceInteraction flat;
    flat.dpdu = flat.dpdv = {1, 0, 0};
    flat.set_footprint({1, 0, 0}, {0, 1, 0});
    EXPECT_EQ(flat.dudx, 0);
    EXPECT_EQ(flat.dvdy, 0);
}

class FootprintScene : public testing_support::TempDirTest {};

TEST_F(FootprintScene, AWideFootprintAveragesAFineImageANarrowOneDoesNot) {
    // 256² texels alternating 0 and 255 (linear) on the 8 × 8 plane 5 away: a texel is 0.031
    // wide, the footprint at one sample per pixel 0.21 (6.6 texels: trilinear between levels 3
    // and 4, the mean ½), at the default 64 spp and more 0.026 (0.83 texels: 27 % of the finest
    // level, whose texels are 0 or 1, and 73 % of the next, ½).
    write_png8(file("fine.png"), testing_support::texel_checks(256));
    std::ofstream(file("s.pbrt")) << R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
Texture "fine" "spectrum" "imagemap" "string filename" "fine.png" "string encoding" "linear"
  "string filter" "trilinear"
Material "diffuse" "texture reflectance" "fine"
Shape "trianglemesh" "point3 P" [ -4 -4 0  4 -4 0  4 4 0  -4 4 0 ]
  "point2 uv" [ 0 0  1 0  1 1  0 1 ] "integer indices" [ 0 1 2  0 2 3 ]
)";
    SceneFileSettings settings;
    auto scene = pbrt::load_pbrt_scene(file("s.pbrt"), {}, settings);
    const auto reflectance = [&](float x, float y) {
        const Vec3 o(0, 0, -5);
        const auto hit = scene->intersect(scene->to_render(Ray{o, normalize(Vec3(x, y, 0) - o)}));
        ScratchBuffer scratch;
        const ShadingPoint sp = scene->shade(*hit, SampledWavelengths::rgb(), scratch);
        return sp.bsdf->eval({0, 0, 1}, {0, 0, 1}).g * kPi;
    };
    scene->set_footprint_spp(1);
    double spread_wide = 0, spread_narrow = 0;
    for (int i = 0; i < 20; ++i) {
        const float x = -1 + 0.1037f * i, y = 0.5f - 0.0731f * i;
        EXPECT_NEAR(reflectance(x, y), 0.5f, 0.06f) << x << " " << y;
        spread_wide += std::abs(reflectance(x, y) - 0.5f) / 20;
    }
    scene->set_footprint_spp(64);
    for (int i = 0; i < 20; ++i) {
        const float x = -1 + 0.1037f * i, y = 0.5f - 0.0731f * i;
        spread_narrow += std::abs(reflectance(x, y) - 0.5f) / 20;
    }
    EXPECT_GT(spread_narrow, 3 * spread_wide + 0.02);
}

} // namespace
} // namespace lumis
