// Debug views of the first surface a camera ray meets (--integrator normals|albedo|depth):
//   normals  the shading normal n mapped to (n + 1)/2, so that a PNG shows it (render space)
//   albedo   the BSDF's directional albedo ρ(wo) = ∫ f |cos| dωi, one BSDF sample f|cos|/p per
//            camera sample (its mean converges to ρ); 0 where nothing reflects
//   depth    the distance from the camera to the hit; 0 where the ray escapes
// Emitters show their radiance in none of them.
#pragma once

#include <string_view>

#include "lumis/render/integrator.h"

namespace lumis {

enum class FirstHitView { normals, albedo, depth };

class FirstHitIntegrator final : public Integrator {
  public:
    explicit FirstHitIntegrator(FirstHitView view) : view_(view) {}
    std::unique_ptr<Workspace> make_workspace() const override;
    void li_batch(const Scene& scene, std::span<const CameraSample> samples,
                  uint32_t first_dimension, Sampler& sampler, Workspace& ws,
                  std::span<SampleValue> values, TraceContext& ctx) const override;
    SampleValue li(const Scene& scene, const Ray& ray, Sampler& sampler,
                   TraceContext& ctx) const override;
    std::string describe() const override;

  private:
    struct FirstHitWorkspace;
    // Draws get1d() and get2d() (albedo's BSDF sample) whatever it finds.
    Spectrum view(const Scene& scene, const std::optional<SurfaceHit>& hit, Sampler& sampler,
                  ScratchBuffer& scratch) const;
    FirstHitView view_;
};

} // namespace lumis
