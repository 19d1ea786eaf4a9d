// What the renderer's options do to an image: every pixel filter keeps a constant scene constant
// (the film divides by the sum of the filter weights, negative Mitchell lobes included), a crop
// window renders only its pixels, clamping bounds every sample, and the first-hit AOVs are what
// the first hit is.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/bsdfs/lambert.h"
#include "lumis/math/error.h"
#include "lumis/render/integrators.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {
namespace {

// The camera inside a black sphere emitting Le inward: every camera sample sees exactly Le.
std::unique_ptr<Scene> emitting_sphere(float le) {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}), 60.0f, 12, 8));
    scene->add_sphere(Sphere({0, 0, 0}, 2.0f), kBlack,
                      AreaEmission{Rgb(le), AreaSampling::area, /*two_sided=*/true});
    scene->commit();
    return scene;
}

TEST(RenderOptions, EveryFilterKeepsAConstantSceneConstant) {
    const auto scene = emitting_sphere(2.5f);
    const auto integrator = make_integrator("path", PathOptions{});
    for (const char* name : {"box", "triangle", "gaussian", "mitchell"}) {
        for (float radius : {0.0f, 0.75f, 3.0f}) {
            Film film(12, 8);
            RenderOptions ro;
            ro.spp = 8;
            ro.threads = 2;
            ro.filter = make_filter(name, radius);
            render(*scene, *integrator, IndependentSampler(3), film, ro);
            const Image img = film.mean();
            for (const Rgb& p : img.pixels())
                ASSERT_NEAR(p.g, 2.5f, 1e-5f) << name << " radius " << radius;
        }
    }
}

// The filter decides where a pixel's samples land: an emitter filling the left half of the view
// gives 0 or L exactly two pixels from its edge with the box filter, while a tent of radius 4
// mixes both sides there: a pixel centre 2.5 from the edge gets the tent's mass beyond 2.5,
// (1.5²/2)/16 ≈ 0.07, from across it. (pbrt's look-at camera: image right is world −x here.)
TEST(RenderOptions, AWideFilterReachesAcrossTheEdge) {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}), 20.0f, 16, 8));
    TriangleMesh half = TriangleMesh::quad({0, -50, -5}, {50, -50, -5}, {50, 50, -5}, {0, 50, -5});
    scene->add_mesh(half, kBlack, Transform(), AreaEmission{Rgb(1.0f), AreaSampling::area, true});
    scene->commit();
    const auto integrator = make_integrator("direct", PathOptions{});
    Film box(16, 8), wide(16, 8);
    RenderOptions ro;
    ro.spp = 256;
    render(*scene, *integrator, IndependentSampler(1), box, ro);
    ro.filter = make_filter("triangle", 4.0f);
    render(*scene, *integrator, IndependentSampler(1), wide, ro);
    for (int y = 0; y < 8; ++y) {
        EXPECT_EQ(box.mean().at(5, y).g, 1.0f) << y;  // two pixels left of the edge at x = 8
        EXPECT_EQ(box.mean().at(10, y).g, 0.0f) << y; // two pixels right of it
        EXPECT_NEAR(wide.mean().at(5, y).g, 1 - 0.0703f, 0.05f) << y;
        EXPECT_NEAR(wide.mean().at(10, y).g, 0.0703f, 0.05f) << y;
    }
}

TEST(RenderOptions, CropRendersOnlyItsWindowAndTheSameValues) {
    auto scene = make_veach_mis_scene({});
    scene->set_resolution(40, 24);
    const auto integrator = make_integrator("direct", PathOptions{});
    Film full(40, 24), crop(40, 24);
    RenderOptions ro;
    ro.spp = 2;
    render(*scene, *integrator, IndependentSampler(5), full, ro);
    ro.crop = {10, 27, 3, 20};
    render(*scene, *integrator, IndependentSampler(5), crop, ro);
    const Image full_mean = full.mean(), crop_mean = crop.mean();
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 40; ++x) {
            const bool inside = ro.crop.contains({x, y});
            ASSERT_EQ(crop.samples({x, y}), inside ? 2u : 0u) << x << "," << y;
            if (inside) {
                ASSERT_EQ(crop_mean.at(x, y), full_mean.at(x, y)) << x << "," << y;
            }
        }
    ro.crop = {0, 41, 0, 24};
    EXPECT_THROW(render(*scene, *integrator, IndependentSampler(5), crop, ro), Error);
}

TEST(RenderOptions, ClampBoundsEverySampleAndTheTechniquesStillSum) {
    auto scene = make_veach_mis_scene({});
    scene->set_resolution(32, 20);
    const auto integrator = make_integrator("direct", PathOptions{});
    Film film(32, 20, technique_channel_names());
    RenderOptions ro;
    ro.spp = 4;
    ro.clamp = 0.05f;
    render(*scene, *integrator, IndependentSampler(2), film, ro);
    const auto layers = film.technique_layers();
    const Image mean = film.mean();
    bool clamped_somewhere = false;
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 32; ++x) {
            const Rgb m = mean.at(x, y);
            ASSERT_LE(m.max_component(), 0.05f * (1 + 1e-5f));
            clamped_somewhere |= m.max_component() > 0.0499f;
            const Rgb sum =
                layers[0].image.at(x, y) + layers[1].image.at(x, y) + layers[2].image.at(x, y);
            ASSERT_NEAR(sum.g, m.g, 1e-5f);
        }
    EXPECT_TRUE(clamped_somewhere) << "the test must clamp something";
}

// A Lambertian plane of albedo 0.6 at z = −3 seen straight down from the origin (world space
// 10 units away from it, so that position is checked in world space).
TEST(RenderOptions, AovsAreTheFirstHit) {
    const Vec3 eye(10, 0, 0);
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at(eye, eye + Vec3(0, 0, -1), {0, 1, 0}), 10.0f, 6, 6));
    scene->add_mesh(TriangleMesh::quad({-50, -50, -3}, {50, -50, -3}, {50, 50, -3}, {-50, 50, -3}),
                    std::make_shared<Lambert>(Spectrum(0.6f)));
    scene->commit();
    PathOptions po;
    po.strategy = Strategy::cosine;
    po.aovs = true;
    const auto integrator = make_integrator("path", po);
    Film film(6, 6, {}, {Aov::albedo, Aov::normal, Aov::depth, Aov::position});
    RenderOptions ro;
    ro.spp = 4;
    render(*scene, *integrator, IndependentSampler(9), film, ro);
    const auto layers = film.aov_layers();
    ASSERT_EQ(layers.size(), 4u);
    EXPECT_EQ(layers[0].name, "albedo");
    EXPECT_EQ(layers[3].name, "position");
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x) {
            EXPECT_NEAR(layers[0].image.at(x, y).g, 0.6f, 1e-5f); // cosine sampling: exactly ρ
            const Rgb n = layers[1].image.at(x, y);
            EXPECT_NEAR(std::abs(n.b), 1.0f, 1e-5f);
            const Rgb p = layers[3].image.at(x, y);
            EXPECT_NEAR(p.b, -3.0f, 1e-4f);
            EXPECT_NEAR(p.r, 10.0f, 0.3f);
            const float d = layers[2].image.at(x, y).g;
            EXPECT_GE(d, 3.0f - 1e-4f);
            EXPECT_LT(d, 3.05f);
        }
}

} // namespace
} // namespace lumis

namespace lumis {
namespace {

// Filter importance sampling keeps every sample in its own pixel, so a render with any filter is
// the same for any number of threads.
TEST(RenderOptions, FilteredImageIsTheSameForAnyThreadCount) {
    auto scene = make_cornell_box_scene({});
    scene->set_resolution(40, 24);
    const auto integrator = make_integrator("path", PathOptions{});
    for (const char* name : {"triangle", "mitchell"}) {
        Film one(40, 24), two(40, 24);
        RenderOptions ro;
        ro.spp = 3;
        ro.filter = make_filter(name, 0);
        ro.threads = 1;
        render(*scene, *integrator, IndependentSampler(4), one, ro);
        ro.threads = 2;
        render(*scene, *integrator, IndependentSampler(4), two, ro);
        const Image a = one.mean(), b = two.mean();
        const Image va = one.variance_of_mean(), vb = two.variance_of_mean();
        for (size_t i = 0; i < a.pixels().size(); ++i) {
            ASSERT_EQ(a.pixels()[i], b.pixels()[i]) << name << " pixel " << i;
            ASSERT_EQ(va.pixels()[i], vb.pixels()[i]) << name << " pixel " << i;
        }
    }
}

} // namespace
} // namespace lumis

namespace lumis {
namespace {

// Mitchell's negative lobes must keep their sign in the film: beside the edge of an emitter that
// fills half the view, a pixel is the filter's share of the emitting half, ∫_{t < d} k / ∫ k
// along the axis across the edge (k the filter's 1D profile, d the pixel centre's distance from
// the edge), which overshoots 1 on the bright side and undershoots 0 on the dark one.
TEST(RenderOptions, MitchellWeightsKeepTheirSign) {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}), 20.0f, 16, 8));
    scene->add_mesh(TriangleMesh::quad({0, -50, -5}, {50, -50, -5}, {50, 50, -5}, {0, 50, -5}),
                    kBlack, Transform(), AreaEmission{Rgb(1.0f), AreaSampling::area, true});
    scene->commit();
    const auto integrator = make_integrator("direct", PathOptions{});
    const std::shared_ptr<const Filter> filter = make_filter("mitchell", 0);
    // The expected share by quadrature of the filter along x (its y factor cancels).
    const auto share = [&](float d) {
        double lit = 0, all = 0;
        for (int i = 0; i < 20000; ++i) {
            const float x = -2 + 4 * (i + 0.5f) / 20000;
            const double f = filter->eval({x, 0});
            all += f;
            if (x < d) lit += f;
        }
        return lit / all;
    };
    Film film(16, 8);
    RenderOptions ro;
    ro.spp = 4096;
    ro.filter = filter;
    render(*scene, *integrator, IndependentSampler(7), film, ro);
    const Image img = film.mean();
    // Pixel 6's centre is 1.5 pixels left of the edge at x = 8 (lit side), pixel 9's 1.5 right.
    const double bright = share(1.5f), dark = share(-1.5f);
    ASSERT_GT(bright, 1.0);
    ASSERT_LT(dark, 0.0);
    for (int y = 0; y < 8; ++y) {
        EXPECT_NEAR(img.at(6, y).g, bright, 0.004) << y;
        EXPECT_NEAR(img.at(9, y).g, dark, 0.004) << y;
    }
}

} // namespace
} // namespace lumis
