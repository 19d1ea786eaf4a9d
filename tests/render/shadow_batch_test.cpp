// Deferred shadow rays: a batch adds exactly the unblocked contributions, each to its own sample
// and channel, in the order they were filed; and the integrator's light technique goes dark
// behind a blocker, whether its shadow rays are traced one sample at a time or a batch at a time.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "lumis/bsdfs/lambert.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/math/error.h"
#include "lumis/render/direct_integrator.h"
#include "lumis/render/shadow_batch.h"
#include "lumis/samplers/independent.h"

namespace lumis {
namespace {

// A floor at z = 0, a sphere light of radius 0.5 at height 4 and, when asked, an opaque square
// at z = 2 over x, y in [−1, 1], which hides the light from the floor's centre.
std::unique_ptr<Scene> floor_light_blocker(bool blocker) {
    // The camera at the origin makes render space the world space the rays below are written in.
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}), 10.0f, 8, 8));
    const Sphere s{{0, 0, 4}, 0.5f};
    scene->add_sphere(s, kBlack, AreaEmission{Rgb(5.0f), AreaSampling::solid_angle});
    auto grey = std::make_shared<Lambert>(Spectrum(0.5f));
    scene->add_mesh(TriangleMesh::quad({-9, -9, 0}, {9, -9, 0}, {9, 9, 0}, {-9, 9, 0}), grey);
    if (blocker)
        scene->add_mesh(TriangleMesh::quad({-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}), grey);
    scene->commit();
    return scene;
}

// A shadow ray from a floor point straight up to z = 3: blocked by the square when it starts
// under it.
Ray up_to(float x, float y) { return Ray{{x, y, 0.01f}, {0, 0, 2.99f}, 0.0f, 1.0f}; }

TEST(ShadowBatch, AddsTheUnblockedContributionsToTheirSamples) {
    const auto scene = floor_light_blocker(true);
    ShadowBatch batch;
    // Groups out of order, two samples with several tests each, two channels.
    batch.add({up_to(0, 0), Spectrum(1, 0, 0), 0, kLightTechnique, 3});    // blocked
    batch.add({up_to(5, 0), Spectrum(0.25f), 1, kLightTechnique, 1});      // visible
    batch.add({up_to(0.5f, 0.5f), Spectrum(7.0f), 1, kLightTechnique, 0}); // blocked
    batch.add({up_to(-3, 4), Spectrum(0, 2, 0), 0, kBsdfTechnique, 3});    // visible
    batch.add({up_to(6, 6), Spectrum(0.5f), 1, kLightTechnique, 17});      // visible
    EXPECT_EQ(batch.size(), 5u);

    std::vector<SampleValue> samples(3);
    samples[2].add(kEmitted, Spectrum(9.0f));
    TraceContext ctx;
    batch.resolve(*scene, samples, ctx);

    EXPECT_EQ(ctx.rays, 5u);
    EXPECT_EQ(batch.size(), 0u) << "resolve empties the batch";
    EXPECT_EQ(samples[0].techniques[kLightTechnique], Spectrum(0.0f));
    EXPECT_EQ(samples[0].techniques[kBsdfTechnique], Spectrum(0, 2, 0));
    EXPECT_EQ(samples[0].value, Spectrum(0, 2, 0));
    EXPECT_EQ(samples[1].techniques[kLightTechnique], Spectrum(0.75f));
    EXPECT_EQ(samples[1].value, Spectrum(0.75f));
    EXPECT_EQ(samples[2].value, Spectrum(9.0f)) << "a sample without tests is untouched";

    // Resolving the empty batch changes nothing.
    batch.resolve(*scene, samples, ctx);
    EXPECT_EQ(samples[1].value, Spectrum(0.75f));
    EXPECT_EQ(ctx.rays, 5u);
}

TEST(ShadowBatch, SumsInFilingOrderWhateverTheGrouping) {
    // Float addition is not associative: terms of very different size, filed under alternating
    // groups, must still be summed in filing order for the result to match one-by-one tracing.
    const auto scene = floor_light_blocker(false);
    const std::vector<float> terms = {1e8f, 1.0f, -1e8f, 3.0f, 0.5f, 1e-3f};
    ShadowBatch batch;
    float expected = 0;
    for (size_t i = 0; i < terms.size(); ++i) {
        batch.add({up_to(float(i), 0), Spectrum(terms[i]), 0, kLightTechnique,
                   uint32_t(terms.size() - i)});
        expected += terms[i];
    }
    std::vector<SampleValue> samples(1);
    TraceContext ctx;
    batch.resolve(*scene, samples, ctx);
    EXPECT_EQ(samples[0].techniques[kLightTechnique].r, expected);
}

TEST(ShadowBatch, LogsItsRaysAndRejectsASampleOutsideTheBatch) {
    const auto scene = floor_light_blocker(false);
    std::vector<TracedRay> log;
    TraceContext ctx;
    ctx.log = &log;
    ShadowBatch batch;
    batch.add({up_to(1, 2), Spectrum(1.0f), 0, kLightTechnique, 0});
    std::vector<SampleValue> samples(1);
    batch.resolve(*scene, samples, ctx);
    ASSERT_EQ(log.size(), 1u);
    EXPECT_EQ(log[0].kind, RayKind::shadow);
    EXPECT_EQ(log[0].ray.o, up_to(1, 2).o);

    batch.add({up_to(1, 2), Spectrum(1.0f), 4, kLightTechnique, 0});
    EXPECT_THROW(batch.resolve(*scene, samples, ctx), Error);
}

// The integrator's light technique at the floor's centre: dark behind the blocker, lit without
// it, for every strategy that samples lights; the BSDF technique is dark too (its rays hit the
// blocker before the light).
TEST(ShadowBatch, IntegratorLightTechniqueIsDarkBehindABlocker) {
    for (const Strategy s : {Strategy::light, Strategy::mis}) {
        const DirectIntegrator integrator(DirectOptions{s, mis::Heuristic::power, 2, 2});
        for (const bool blocker : {false, true}) {
            const auto scene = floor_light_blocker(blocker);
            IndependentSampler sampler(3);
            TraceContext ctx;
            double light = 0, bsdf = 0;
            for (uint32_t i = 0; i < 64; ++i) {
                sampler.start_pixel_sample({0, 0}, i);
                const SampleValue v = integrator.li(
                    *scene, scene->to_render(Ray{{0, 0, 1}, {0, 0, -1}}), sampler, ctx);
                light += v.techniques[kLightTechnique].g;
                bsdf += v.techniques[kBsdfTechnique].g;
            }
            if (blocker) {
                EXPECT_EQ(light, 0.0) << strategy_name(s);
                EXPECT_EQ(bsdf, 0.0) << strategy_name(s);
            } else {
                EXPECT_GT(light, 0.0) << strategy_name(s);
            }
        }
    }
}

} // namespace
} // namespace lumis
