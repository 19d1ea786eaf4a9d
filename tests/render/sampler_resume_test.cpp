// The path integrator resumes each path's sample where its previous vertex stopped
// (Sampler::save / resume) when the sampler can save, and at the vertex's dimension
// (start_pixel_sample) otherwise. Both must give the same image bit for bit: the saved state is
// exactly where the next vertex's dimensions start (render/path_integrator.h).
#include <gtest/gtest.h>

#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {
namespace {

// The independent sampler without save(): every vertex is resumed by start_pixel_sample.
class UnsavedSampler final : public Sampler {
  public:
    explicit UnsavedSampler(uint64_t seed) : s_(seed) {}
    void start_pixel_sample(PixelCoord pixel, uint32_t index, uint32_t dimension) override {
        s_.start_pixel_sample(pixel, index, dimension);
    }
    float get1d() override { return s_.get1d(); }
    Vec2 get2d() override { return s_.get2d(); }
    Vec2 get_pixel2d() override { return s_.get_pixel2d(); }
    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<UnsavedSampler>(*this);
    }
    std::string describe() const override { return "independent, unsaved"; }

  private:
    IndependentSampler s_;
};

Image render_cornell(const PathOptions& o, const Sampler& sampler) {
    auto scene = make_cornell_box_scene({});
    scene->set_resolution(24, 24);
    const PathIntegrator integrator(o);
    Film film(24, 24, integrator.technique_names());
    RenderOptions ro;
    ro.spp = 3;
    ro.threads = 2;
    render(*scene, integrator, sampler, film, ro);
    return film.mean();
}

TEST(SamplerResume, SavedAndRestartedSamplesGiveTheSameImage) {
    const PathOptions configs[] = {
        {Strategy::mis, mis::Heuristic::power, 1, 1, 65, 1},
        {Strategy::mis, mis::Heuristic::balance, 3, 2, 8, 2}, // several samples at the first vertex
        {Strategy::light, mis::Heuristic::power, 2, 1, 6, 0},
        {Strategy::bsdf, mis::Heuristic::power, 1, 3, 6, 1},
    };
    for (const PathOptions& o : configs) {
        const Image saved = render_cornell(o, IndependentSampler(11));
        const Image restarted = render_cornell(o, UnsavedSampler(11));
        EXPECT_TRUE(saved.pixels() == restarted.pixels())
            << strategy_name(o.strategy) << " " << o.light_samples << "+" << o.bsdf_samples;
    }
}

} // namespace
} // namespace lumis
