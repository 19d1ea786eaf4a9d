// Unbiasedness of every direct-lighting strategy against a closed form, and the variance
// ranking theory predicts.
//
// Scene: a Lambertian plane (albedo ρ) under a sphere light of radius r and radiance L whose
// centre is at height d straight above the shaded point. The reflected radiance is
//   L_r = ρ/π · E,  E = π L sin²θmax = π L (r/d)²   ⇒   L_r = ρ L (r/d)².
// Each strategy's sample mean must match within 4 standard errors (two-sided p ≈ 6e-5 per
// check, fixed seeds). With N chosen so the standard error is below 1% of L_r, a pdf that is 5%
// off, or a dropped cosine, fails the check by far.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/bsdfs/lambert.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/math/error.h"
#include "lumis/render/direct_integrator.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/builtin_scenes.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

constexpr SphereOverPlane kSetup{0.5f, 1.0f, 2.0f, 4.0f};
constexpr double kExpected = 0.5 * 4.0 * (1.0 / 2.0) * (1.0 / 2.0); // ρ L (r/d)²

struct Estimate {
    double mean = 0, stderr_ = 0, variance = 0;
};

// The mean of N independent estimates at the point straight below the light, with Welford's
// update in double.
Estimate estimate(const DirectOptions& opt, AreaSampling sampling, int n, uint64_t seed) {
    SceneOptions so;
    so.light_sampling = sampling;
    const auto scene = make_sphere_over_plane_scene(so, kSetup);
    const DirectIntegrator integrator(opt);
    IndependentSampler sampler(seed);
    const Ray ray{{0, 0, 0.5f}, {0, 0, -1}};
    TraceContext ctx;
    double mean = 0, m2 = 0;
    for (int i = 0; i < n; ++i) {
        sampler.start_pixel_sample({0, 0}, uint32_t(i));
        const double x = integrator.li(*scene, scene->to_render(ray), sampler, ctx).value.g;
        const double delta = x - mean;
        mean += delta / (i + 1);
        m2 += delta * (x - mean);
    }
    const double var = m2 / (n - 1);
    return {mean, std::sqrt(var / n), var};
}

void expect_unbiased(const Estimate& e, const std::string& what) {
    EXPECT_LT(std::abs(e.mean - kExpected), 4.0 * e.stderr_)
        << what << ": mean " << e.mean << " expected " << kExpected << " stderr " << e.stderr_;
    // The check must be sharp enough to see a 5% bias.
    EXPECT_LT(4.0 * e.stderr_, 0.05 * kExpected) << what << ": too few samples to catch 5%";
}

TEST(DirectIntegrator, EveryBaseStrategyIsUnbiased) {
    expect_unbiased(estimate(DirectOptions{Strategy::uniform}, AreaSampling::area, 400000, 1),
                    "uniform");
    expect_unbiased(estimate(DirectOptions{Strategy::cosine}, AreaSampling::area, 200000, 2),
                    "cosine");
    expect_unbiased(estimate(DirectOptions{Strategy::bsdf}, AreaSampling::area, 200000, 3), "bsdf");
    expect_unbiased(estimate(DirectOptions{Strategy::light}, AreaSampling::area, 100000, 4),
                    "light by area");
    expect_unbiased(estimate(DirectOptions{Strategy::light}, AreaSampling::solid_angle, 100000, 5),
                    "light by solid angle");
}

TEST(DirectIntegrator, MisIsUnbiasedForEveryHeuristicAndSampleCount) {
    const mis::Heuristic heuristics[] = {mis::Heuristic::balance, mis::Heuristic::power,
                                         mis::Heuristic::maximum, mis::Heuristic::cutoff};
    const int counts[][2] = {{1, 1}, {2, 3}, {4, 1}, {0, 2}, {3, 0}};
    uint64_t seed = 100;
    for (auto h : heuristics)
        for (auto c : counts)
            for (auto sampling : {AreaSampling::area, AreaSampling::solid_angle}) {
                const auto e =
                    estimate(DirectOptions{Strategy::mis, h, c[0], c[1]}, sampling, 60000, ++seed);
                expect_unbiased(e, std::string("mis ") + std::string(mis::heuristic_name(h)) +
                                       " nl=" + std::to_string(c[0]) +
                                       " nb=" + std::to_string(c[1]) + " " +
                                       std::string(area_sampling_name(sampling)));
            }
}

TEST(DirectIntegrator, VarianceRanksAsTheorySays) {
    const auto uniform = estimate(DirectOptions{Strategy::uniform}, AreaSampling::area, 200000, 7);
    const auto cosine = estimate(DirectOptions{Strategy::cosine}, AreaSampling::area, 200000, 8);
    const auto area = estimate(DirectOptions{Strategy::light}, AreaSampling::area, 100000, 9);
    const auto cone =
        estimate(DirectOptions{Strategy::light}, AreaSampling::solid_angle, 100000, 10);
    // A Lambertian receiver: cosine-weighted sampling cancels the cosine, uniform does not.
    EXPECT_GT(uniform.variance, 1.2 * cosine.variance);
    // Solid-angle sampling wastes no draws on the sphere's hidden half and has no 1/d² spread.
    EXPECT_GT(area.variance, 2.0 * cone.variance);
    // For a small light, light sampling beats BSDF sampling on a diffuse surface by far.
    EXPECT_GT(cosine.variance, 5.0 * cone.variance);
}

TEST(DirectIntegrator, MisWithCountsIsAtLeastAsGoodAsTheWorseTechnique) {
    const auto bsdf = estimate(DirectOptions{Strategy::bsdf}, AreaSampling::area, 100000, 11);
    const auto light = estimate(DirectOptions{Strategy::light}, AreaSampling::area, 100000, 12);
    const auto mis = estimate(DirectOptions{Strategy::mis, mis::Heuristic::balance},
                              AreaSampling::area, 100000, 13);
    EXPECT_LT(mis.variance, std::max(bsdf.variance, light.variance));
}

TEST(DirectIntegrator, TechniquesSumToTheValue) {
    const auto scene = make_veach_mis_scene({});
    const DirectIntegrator integrator(DirectOptions{Strategy::mis});
    IndependentSampler sampler(3);
    TraceContext ctx;
    const auto& cam = scene->camera();
    int nonzero = 0;
    for (int i = 0; i < 2000; ++i) {
        sampler.start_pixel_sample({i % cam.width(), i / cam.width()}, 0);
        const float x = float((i * 37) % cam.width()) + 0.5f;
        const float y = float((i * 11) % cam.height()) + 0.5f;
        const SampleValue s = integrator.li(*scene, cam.generate_ray({x, y}), sampler, ctx);
        const Spectrum sum = s.techniques[0] + s.techniques[1] + s.techniques[2];
        for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(sum[c], s.value[c]);
        nonzero += s.value.g > 0;
    }
    EXPECT_GT(nonzero, 1000);
}

// A camera ray that hits an emitter directly sees its radiance L exactly once, in the emitted
// channel, whatever the strategy: the sphere light of kSetup (L = 4, a pure emitter without a
// BSDF), seen from below. From inside the sphere the ray meets its back, which emits nothing.
TEST(DirectIntegrator, CameraRaySeesTheLightsRadianceOnce) {
    const auto scene = make_sphere_over_plane_scene({}, kSetup);
    for (Strategy s :
         {Strategy::uniform, Strategy::cosine, Strategy::bsdf, Strategy::light, Strategy::mis}) {
        const DirectIntegrator integrator(DirectOptions{s, mis::Heuristic::power, 2, 2});
        IndependentSampler sampler(17);
        sampler.start_pixel_sample({0, 0}, 0);
        TraceContext ctx;
        const SampleValue outside =
            integrator.li(*scene, scene->to_render(Ray{{0, 0, 0.5f}, {0, 0, 1}}), sampler, ctx);
        EXPECT_EQ(outside.value, Spectrum(kSetup.radiance)) << strategy_name(s);
        EXPECT_EQ(outside.techniques[kEmitted], Spectrum(kSetup.radiance)) << strategy_name(s);
        EXPECT_TRUE(outside.techniques[kLightTechnique].is_black()) << strategy_name(s);
        EXPECT_TRUE(outside.techniques[kBsdfTechnique].is_black()) << strategy_name(s);
        const SampleValue inside =
            integrator.li(*scene, scene->to_render(Ray{{0, 0, 2.0f}, {0, 0, 1}}), sampler, ctx);
        EXPECT_TRUE(inside.value.is_black()) << strategy_name(s);
    }
}

// A Lambertian plane of albedo ρ at z = 0 (quad wound either way, so its geometric normal is
// +z or −z) under sphere lights that lie wholly above its horizon. A sphere of radius r and
// radiance L whose centre is at distance d in a direction at angle α from the normal gives the
// irradiance E = π L (r/d)² cos α (the subtended cap is symmetric about its axis), so at the
// origin L_r = ρ/π · ΣE = ρ Σ L (r/d)² cos α.
struct TestLight {
    Vec3 center;
    float radius, radiance;
};

std::unique_ptr<Scene> plane_under_lights(const std::vector<TestLight>& lights, bool flip_plane,
                                          AreaSampling sampling, const Transform& place = {}) {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0.2f}, {0, 0, 0}, {0, 1, 0}), 1.0f, 4, 4));
    for (const TestLight& l : lights) {
        const Sphere s{place.point(l.center), l.radius};
        scene->add_sphere(s, kBlack, AreaEmission{Rgb(l.radiance), sampling});
    }
    const float e = 200;
    const Vec3 a = place.point({-e, -e, 0}), b = place.point({e, -e, 0}),
               c = place.point({e, e, 0}), d = place.point({-e, e, 0});
    scene->add_mesh(flip_plane ? TriangleMesh::quad(a, d, c, b) : TriangleMesh::quad(a, b, c, d),
                    std::make_shared<Lambert>(Spectrum(kSetup.albedo)));
    scene->commit();
    return scene;
}

double closed_form(const std::vector<TestLight>& lights) {
    double sum = 0;
    for (const TestLight& l : lights) {
        const double d = length(l.center);
        sum += l.radiance * (l.radius / d) * (l.radius / d) * (l.center.z / d);
    }
    return kSetup.albedo * sum;
}

// The mean of n estimates at the plane's origin, seen along its normal from 0.5 above.
stats::MeanEstimate estimate_at_origin(const Scene& scene, const DirectOptions& opt, int n,
                                       uint64_t seed, const Transform& place = {}) {
    const DirectIntegrator integrator(opt);
    IndependentSampler sampler(seed);
    TraceContext ctx;
    const Ray ray{place.point({0, 0, 0.5f}), normalize(place.vector({0, 0, -1}))};
    return stats::mean_and_stderr(n, [&](int64_t i) {
        sampler.start_pixel_sample({0, 0}, uint32_t(i));
        return double(integrator.li(scene, scene.to_render(ray), sampler, ctx).value.g);
    });
}

TEST(DirectIntegrator, SurfacesAreTwoSided) {
    const std::vector<TestLight> light = {{{0, 0, 2}, 1.0f, 4.0f}};
    const double expected = closed_form(light);
    ASSERT_NEAR(expected, kExpected, 1e-6);
    uint64_t seed = 40;
    for (bool flip : {false, true})
        for (Strategy s : {Strategy::cosine, Strategy::light, Strategy::mis}) {
            const auto scene = plane_under_lights(light, flip, AreaSampling::solid_angle);
            const auto e = estimate_at_origin(*scene, DirectOptions{s}, 40000, ++seed);
            EXPECT_TRUE(stats::within_z(e, expected))
                << strategy_name(s) << (flip ? ", plane wound clockwise" : "");
            EXPECT_LT(4 * e.standard_error, 0.05 * expected) << "too few samples to catch 5%";
        }
}

// Two lights: light selection (probability 1/2 each, in the light technique's pdf and in the
// BSDF technique's MIS weight) must be accounted for everywhere. The second light is off to the
// side (α = 56°) so that the two cones do not overlap.
TEST(DirectIntegrator, TwoLightsMatchTheClosedFormWithEveryTechnique) {
    const std::vector<TestLight> lights = {{{0, 0, 2}, 1.0f, 4.0f}, {{3, 0, 2}, 1.0f, 4.0f}};
    const double expected = closed_form(lights);
    struct Config {
        Strategy s;
        mis::Heuristic h;
        int nl, nb;
        AreaSampling sampling;
    };
    const Config configs[] = {
        {Strategy::light, mis::Heuristic::power, 1, 1, AreaSampling::solid_angle},
        {Strategy::light, mis::Heuristic::power, 3, 1, AreaSampling::area},
        {Strategy::bsdf, mis::Heuristic::power, 1, 1, AreaSampling::solid_angle},
        {Strategy::mis, mis::Heuristic::balance, 1, 1, AreaSampling::solid_angle},
        {Strategy::mis, mis::Heuristic::power, 2, 3, AreaSampling::solid_angle},
        {Strategy::mis, mis::Heuristic::power, 1, 1, AreaSampling::area},
    };
    uint64_t seed = 60;
    for (const Config& c : configs) {
        const auto scene = plane_under_lights(lights, false, c.sampling);
        const int n = c.s == Strategy::bsdf ? 200000 : 60000;
        const auto e = estimate_at_origin(*scene, DirectOptions{c.s, c.h, c.nl, c.nb}, n, ++seed);
        const std::string what = std::string(strategy_name(c.s)) + " " +
                                 std::string(mis::heuristic_name(c.h)) +
                                 " nl=" + std::to_string(c.nl) + " nb=" + std::to_string(c.nb) +
                                 " " + std::string(area_sampling_name(c.sampling));
        EXPECT_TRUE(stats::within_z(e, expected)) << what;
        EXPECT_LT(4 * e.standard_error, 0.05 * expected) << what << ": too few samples";
    }
}

// The same two-light scene moved and turned (a rigid motion that makes the plane's normal point
// down, (0.3, 0.4, −0.866)): the radiance is the same, so every direction the integrator
// handles must go through the shading frame (world ↔ local) the right way.
TEST(DirectIntegrator, MovedAndTurnedSceneGivesTheSameRadiance) {
    const std::vector<TestLight> lights = {{{0, 0, 2}, 1.0f, 4.0f}, {{3, 0, 2}, 1.0f, 4.0f}};
    const double expected = closed_form(lights);
    const Vec3 eye(1, -2, 0.5f);
    const Transform place = Transform::look_at(eye, eye + Vec3(0.3f, 0.4f, -0.866f), {0, 0, 1});
    ASSERT_LT(place.vector({0, 0, 1}).z, -0.8f);
    uint64_t seed = 80;
    for (Strategy s :
         {Strategy::cosine, Strategy::uniform, Strategy::bsdf, Strategy::light, Strategy::mis}) {
        const auto scene = plane_under_lights(lights, false, AreaSampling::solid_angle, place);
        const int n = s == Strategy::light || s == Strategy::mis ? 60000 : 300000;
        const auto e = estimate_at_origin(*scene, DirectOptions{s}, n, ++seed, place);
        EXPECT_TRUE(stats::within_z(e, expected)) << strategy_name(s);
        EXPECT_LT(4 * e.standard_error, 0.05 * expected) << strategy_name(s) << ": too few samples";
    }
}

TEST(DirectIntegrator, BadOptionsAreErrors) {
    EXPECT_THROW((DirectIntegrator{DirectOptions{Strategy::light, mis::Heuristic::power, 0, 1}}),
                 Error);
    EXPECT_THROW((DirectIntegrator{DirectOptions{Strategy::bsdf, mis::Heuristic::power, 1, 0}}),
                 Error);
    EXPECT_THROW((DirectIntegrator{DirectOptions{Strategy::mis, mis::Heuristic::power, 0, 0}}),
                 Error);
    EXPECT_THROW(strategy_from_name("mist"), Error);
}

} // namespace
} // namespace lumis
