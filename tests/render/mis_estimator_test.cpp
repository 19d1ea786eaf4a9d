// The multi-sample MIS estimator, checked sample by sample: with a sampler that returns fixed
// numbers, the directions each technique draws are known, so each technique's weighted
// contribution can be computed by hand from the lecture's formula
//   light: w_l f L |cos| / (n_l p_l),   w_l = weight(h, n_l p_l, n_b p_b)
//   bsdf:  w_b f L |cos| / (n_b p_b),   w_b = weight(h, n_b p_b, n_l p_l)
// and compared with the integrator's technique channels. This catches what an unbiasedness test
// cannot: weights that still sum to one but ignore the sample counts.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/bsdfs/lambert.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/math/frame.h"
#include "lumis/render/direct_integrator.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {
namespace {

// Returns the same numbers for every sample: light choice, light point, lobe, direction.
class FixedSampler final : public Sampler {
  public:
    FixedSampler(Vec2 light_u, Vec2 dir_u) : light_u_(light_u), dir_u_(dir_u) {}
    void start_pixel_sample(PixelCoord, uint32_t, uint32_t = 0) override { count2d_ = 0; }
    float get1d() override { return 0.5f; }
    Vec2 get2d() override { return (count2d_++ < light_samples) ? light_u_ : dir_u_; }
    Vec2 get_pixel2d() override { return {0.5f, 0.5f}; }
    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<FixedSampler>(*this);
    }
    std::string describe() const override { return "fixed"; }
    int light_samples = 0;

  private:
    Vec2 light_u_, dir_u_;
    int count2d_ = 0;
};

// One MIS camera sample straight down at the origin, with n_light = counts.first and
// n_bsdf = counts.second, drawing the fixed numbers light_u and dir_u.
SampleValue mis_sample(const Scene& scene, mis::Heuristic h, std::pair<int, int> counts,
                       Vec2 light_u, Vec2 dir_u) {
    const DirectIntegrator integrator(DirectOptions{Strategy::mis, h, counts.first, counts.second});
    FixedSampler sampler(light_u, dir_u);
    sampler.light_samples = counts.first;
    sampler.start_pixel_sample({0, 0}, 0);
    TraceContext ctx;
    return integrator.li(scene, scene.to_render(Ray{{0, 0, 0.5f}, {0, 0, -1}}), sampler, ctx);
}

TEST(MisEstimator, TechniqueContributionsMatchTheFormula) {
    const SphereOverPlane setup{0.5f, 1.0f, 2.0f, 4.0f};
    const auto scene = make_sphere_over_plane_scene({}, setup);
    const Light& light = *scene->lights()[0];
    const Receiver ref{scene->to_render(Vec3(0, 0, 0)), {0, 0, 1}};
    const float albedo_over_pi = setup.albedo * kInvPi;

    // A light direction, and a cosine-sampled direction that hits the light (u near the pole).
    const Vec2 light_u(0.3f, 0.7f), dir_u(0.52f, 0.47f);
    const auto ls = light.sample_li(ref, light_u, SampledWavelengths::rgb());
    ASSERT_TRUE(ls.has_value());
    const Frame frame(Vec3(0, 0, 1));
    const Vec3 wo(0, 0, 1);

    for (const auto h : {mis::Heuristic::balance, mis::Heuristic::power}) {
        for (const auto& counts : {std::pair{1, 1}, std::pair{2, 3}, std::pair{3, 1}}) {
            const SampleValue v = mis_sample(*scene, h, counts, light_u, dir_u);

            const float nl = float(counts.first), nb = float(counts.second);
            // Light technique: every light sample is the same direction.
            const float cos_l = ls->wi.z;
            const float pb_at_l = cos_l * kInvPi; // the Lambert BSDF's cosine pdf
            const float wl = mis::weight(h, nl * ls->pdf, nb * pb_at_l);
            const float expected_light = wl * albedo_over_pi * setup.radiance * cos_l / ls->pdf;
            EXPECT_NEAR(v.techniques[kLightTechnique].g, expected_light, 1e-4f * expected_light)
                << mis::heuristic_name(h) << " " << nl << "+" << nb;

            // BSDF technique: the cosine-sampled direction, which hits the light.
            const auto bs = Lambert(Spectrum(setup.albedo)).sample(wo, 0.5f, dir_u);
            ASSERT_TRUE(bs.has_value());
            const float pl_at_b = light.pdf_li(ref, bs->wi);
            ASSERT_GT(pl_at_b, 0) << "the test direction must hit the light";
            const float wb = mis::weight(h, nb * bs->pdf, nl * pl_at_b);
            const float expected_bsdf = wb * albedo_over_pi * setup.radiance * bs->wi.z / bs->pdf;
            EXPECT_NEAR(v.techniques[kBsdfTechnique].g, expected_bsdf, 1e-4f * expected_bsdf)
                << mis::heuristic_name(h) << " " << nl << "+" << nb;
            EXPECT_EQ(v.techniques[kEmitted].g, 0.0f);
        }
    }
}

// With K = 2 lights the light technique picks one with probability 1/K, so its pdf is
// p_l = pdf_li / K, both in its own estimator and in the BSDF technique's weight:
//   light: w_l f L |cos| / (n_l p_l),   w_l = weight(h, n_l p_l, n_b p_b),   p_l = pdf_k / 2
//   bsdf:  w_b f L |cos| / (n_b p_b),   w_b = weight(h, n_b p_b, n_l p_l),   p_l = pdf_hit / 2
// The fixed sampler's light choice 0.5 selects the second light (index ⌊0.5·2⌋ = 1); the
// cosine-sampled direction goes up into the first one.
TEST(MisEstimator, TwoLightContributionsIncludeTheSelectionProbability) {
    const float albedo = 0.5f;
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0.2f}, {0, 0, 0}, {0, 1, 0}), 1.0f, 4, 4));
    const Sphere above{{0, 0, 2}, 1.0f}, aside{{3, 0, 2}, 1.0f};
    scene->add_sphere(above, kBlack, AreaEmission{Rgb(4.0f), AreaSampling::solid_angle});
    scene->add_sphere(aside, kBlack, AreaEmission{Rgb(6.0f), AreaSampling::solid_angle});
    scene->add_mesh(
        TriangleMesh::quad({-100, -100, 0}, {100, -100, 0}, {100, 100, 0}, {-100, 100, 0}),
        std::make_shared<Lambert>(Spectrum(albedo)));
    scene->commit();
    ASSERT_EQ(scene->lights().size(), 2u);
    const Light* light_above = scene->lights()[0].get();
    const Light* light_aside = scene->lights()[1].get();

    const Receiver ref{scene->to_render(Vec3(0, 0, 0)), {0, 0, 1}};
    const Vec2 light_u(0.3f, 0.7f), dir_u(0.52f, 0.47f);
    const auto ls = light_aside->sample_li(ref, light_u, SampledWavelengths::rgb());
    ASSERT_TRUE(ls.has_value());
    const auto bs = Lambert(Spectrum(albedo)).sample({0, 0, 1}, 0.5f, dir_u);
    ASSERT_TRUE(bs.has_value());
    const float pl_at_b = light_above->pdf_li(ref, bs->wi);
    ASSERT_GT(pl_at_b, 0) << "the BSDF direction must hit the light above";
    ASSERT_EQ(light_aside->pdf_li(ref, bs->wi), 0.0f);

    for (const auto h : {mis::Heuristic::balance, mis::Heuristic::power}) {
        for (const auto& counts : {std::pair{1, 1}, std::pair{2, 3}}) {
            const SampleValue v = mis_sample(*scene, h, counts, light_u, dir_u);
            const float nl = float(counts.first), nb = float(counts.second);

            const float cos_l = ls->wi.z;
            const float p_light = ls->pdf / 2;
            const float wl = mis::weight(h, nl * p_light, nb * cos_l * kInvPi);
            const float expected_light = wl * albedo * kInvPi * 6.0f * cos_l / p_light;
            EXPECT_NEAR(v.techniques[kLightTechnique].g, expected_light, 1e-4f * expected_light)
                << mis::heuristic_name(h) << " " << nl << "+" << nb;

            const float wb = mis::weight(h, nb * bs->pdf, nl * pl_at_b / 2);
            const float expected_bsdf = wb * albedo * kInvPi * 4.0f * bs->wi.z / bs->pdf;
            EXPECT_NEAR(v.techniques[kBsdfTechnique].g, expected_bsdf, 1e-4f * expected_bsdf)
                << mis::heuristic_name(h) << " " << nl << "+" << nb;
        }
    }
}

} // namespace
} // namespace lumis
