// Light selection in the estimator: power selection (pmf ∝ Light::power()) is unbiased — it
// gives the image uniform selection gives — and where one light outshines another it has lower
// variance, since a light sample then goes where the light is.
//
// Significance: α = 0.01 per test, Šidák-corrected over its z checks (brief's 4σ for the image
// means); fixed seeds.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include <fmt/format.h>

#include "lumis/bsdfs/lambert.h"
#include "lumis/render/direct_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/scene/scene.h"
#include "render/render_stats.h"

namespace lumis {
namespace {

struct Rendered {
    Image mean, var;
};

// A floor with a wall standing on it under three sphere lights of powers 2 : 1 : 0.01 (radiance and
// size differ), above and behind the camera so that none is in view and every pixel's light comes
// through the estimator's light selection.
Rendered render_three_lights(LightSelection selection, uint64_t seed) {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, -4, 3}, {0, 0, 0}, {0, 0, 1}), 40.0f, 32, 32));
    scene->add_mesh(TriangleMesh::quad({-6, -6, 0}, {6, -6, 0}, {6, 6, 0}, {-6, 6, 0}),
                    std::shared_ptr<const Bsdf>(std::make_shared<Lambert>(Spectrum(0.5f))));
    scene->add_mesh(
        TriangleMesh::quad({-1, 0, 0}, {1, 0, 0}, {1, 0, 1.5f}, {-1, 0, 1.5f}),
        std::shared_ptr<const Bsdf>(std::make_shared<Lambert>(Spectrum(0.7f, 0.4f, 0.2f))));
    const struct {
        Vec3 c;
        float r, l;
    } lights[] = {{{-2, -5, 5}, 0.1f, 200}, {{2, -4, 6}, 1.0f, 1}, {{0, 3, 4}, 0.7f, 0.0204f}};
    for (const auto& l : lights)
        scene->add_sphere(Sphere(l.c, l.r), kBlack,
                          AreaEmission{Rgb(l.l), AreaSampling::solid_angle});
    scene->commit(selection);
    const PathIntegrator integrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 3, 3});
    Film film(32, 32);
    RenderOptions ro;
    ro.spp = 64;
    ro.threads = 2;
    render(*scene, integrator, IndependentSampler(seed), film, ro);
    return {film.mean(), film.variance_of_mean()};
}

TEST(LightSelection, PowerSelectionIsUnbiased) {
    const Rendered u = render_three_lights(LightSelection::uniform, 1);
    const Rendered p = render_three_lights(LightSelection::power, 2);
    const int w = u.mean.width(), h = u.mean.height(), b = 8;
    const int n_blocks = (w / b) * (h / b);
    const double z_block = test::sidak_z(0.01, n_blocks * 3);
    for (int c = 0; c < 3; ++c) {
        double mu = 0, mp = 0, vu = 0, vp = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                mu += u.mean.at(x, y)[c];
                mp += p.mean.at(x, y)[c];
                vu += u.var.at(x, y)[c];
                vp += p.var.at(x, y)[c];
            }
        const double se = std::sqrt(vu + vp);
        EXPECT_LT(std::abs(mu - mp), 4 * se)
            << "channel " << c << ": uniform " << mu << " power " << mp << " se " << se;
        EXPECT_LT(4 * se, 0.02 * mu) << "channel " << c << ": too noisy to see 2 %";
        int bad = 0;
        std::string log;
        for (int by = 0; by < h / b; ++by)
            for (int bx = 0; bx < w / b; ++bx) {
                double a = 0, q = 0, v = 0;
                for (int j = 0; j < b; ++j)
                    for (int i = 0; i < b; ++i) {
                        const int x = bx * b + i, y = by * b + j;
                        a += u.mean.at(x, y)[c];
                        q += p.mean.at(x, y)[c];
                        v += u.var.at(x, y)[c] + p.var.at(x, y)[c];
                    }
                if (!(std::abs(a - q) <= z_block * std::sqrt(v) + 1e-6 * a)) {
                    ++bad;
                    log += fmt::format("  block ({}, {}): uniform {} power {} ({:.1f} sigma)\n", bx,
                                       by, a, q, (q - a) / std::sqrt(v));
                }
            }
        EXPECT_EQ(bad, 0) << "channel " << c << "\n" << log;
    }
}

// Two sphere lights of the same size and distance light a Lambertian plane, one with 100× the
// radiance (and power) of the other. Uniform selection picks the dim one half the time, so a
// light sample is 2 I_bright or 2 I_dim; power selection picks in proportion to what each gives,
// and its samples are nearly constant. Both are unbiased (closed form), and power has by far the
// lower variance.
TEST(LightSelection, PowerSelectionHasLowerVarianceForUnequalLights) {
    const float albedo = 0.5f, radius = 0.5f;
    const Vec3 bright(1.5f, 0, 2), dim(-1.5f, 0, 2);
    double expected = 0;
    for (auto [c, l] : {std::pair{bright, 100.0f}, std::pair{dim, 1.0f}}) {
        const double d = length(c);
        expected += albedo * l * (radius / d) * (radius / d) * (c.z / d);
    }
    stats::RunningStats results[2];
    for (LightSelection sel : {LightSelection::uniform, LightSelection::power}) {
        auto scene = std::make_unique<Scene>(
            PerspectiveCamera(Transform::look_at({0, 0, 0.5f}, {0, 0, 0}, {0, 1, 0}), 1.0f, 4, 4));
        scene->add_sphere(Sphere(bright, radius), kBlack,
                          AreaEmission{Rgb(100.0f), AreaSampling::solid_angle});
        scene->add_sphere(Sphere(dim, radius), kBlack,
                          AreaEmission{Rgb(1.0f), AreaSampling::solid_angle});
        scene->add_mesh(TriangleMesh::quad({-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}),
                        std::shared_ptr<const Bsdf>(std::make_shared<Lambert>(Spectrum(albedo))));
        scene->commit(sel);
        ASSERT_NEAR(scene->light_sampler().pmf({}, 0),
                    sel == LightSelection::power ? 100.0 / 101 : 0.5, 1e-5);
        const DirectIntegrator integrator(DirectOptions{Strategy::light});
        const Ray ray = scene->to_render(Ray{{0, 0, 0.5f}, {0, 0, -1}});
        const auto s =
            test::estimate_li(integrator, *scene, 40000, sel == LightSelection::power ? 5 : 6,
                              [&](int) { return ray; });
        results[sel == LightSelection::power] = s.c[1];
        EXPECT_TRUE(stats::within_z(s.c[1].mean(), s.c[1].standard_error(), expected, 4.0))
            << light_selection_name(sel);
        EXPECT_LT(4 * s.c[1].standard_error(), 0.02 * expected) << light_selection_name(sel);
    }
    // Uniform: var ≈ (I_bright − I_dim)²; power: only the spread within each light's cone.
    EXPECT_LT(results[1].variance(), 0.05 * results[0].variance())
        << "uniform " << results[0].variance() << " power " << results[1].variance();
}

} // namespace
} // namespace lumis
