// The direct-illumination integrator of the lecture: the radiance reflected toward the camera at
// the first surface hit, from light arriving straight from the emitters,
//
//   L_r(x, wo) = ∫ f(x, wo, wi) L_e(y(x, wi), −wi) |cos θi| dωi,
//
// estimated by one of five strategies (options of one integrator, not copies of it):
//   uniform  wi uniform on the hemisphere, pdf 1/(2π)              (baseline)
//   cosine   wi cosine-weighted, pdf cos θ/π, whatever the BSDF   (baseline)
//   bsdf     wi from the BSDF's own sample(), pdf = bsdf.pdf
//   light    a light chosen uniformly, then a point/direction on it by the light's technique
//   mis      n_light light samples and n_bsdf BSDF samples, combined by a MIS heuristic with
//            count-weighted pdfs (Veach's multi-sample model, thesis sec. 9.2.2):
//              F = Σ_i w_l(x_i) f_i/(n_l p_l(x_i))  +  Σ_j w_b(y_j) f_j/(n_b p_b(y_j)),
//              w_l(x) = weight(h, n_l p_l(x), n_b p_b(x)),  w_b likewise.
// Emission that the camera ray sees directly is added once, outside every strategy.
//
// Each technique sample is a direction, a density and a ray to trace. shade() draws the samples
// and files their rays (Pending); resolve() traces the rays of a whole batch of camera samples
// together and adds each term: a light sample's if its shadow ray is unblocked, a BSDF sample's
// from the emission its ray finds. li() does both for one ray on its own; the estimate is the
// same either way, bit for bit.
//
// Sampler dimensions, in the order they are consumed per camera sample (the one place this
// is written down):
//   1. get_pixel2d()                    position in the pixel (the renderer)
//   2. n_light × { get1d() light choice, get2d() point on the light }      (light, mis)
//   3. n_bsdf  × { get1d() lobe choice,  get2d() direction }               (uniform, cosine,
//                                                                           bsdf, mis)
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lumis/math/ray.h"
#include "lumis/render/film.h"
#include "lumis/render/shadow_batch.h"
#include "lumis/render/trace_context.h"
#include "lumis/samplers/sampler.h"
#include "lumis/sampling/mis.h"
#include "lumis/scene/scene.h"

namespace lumis {

enum class Strategy { uniform, cosine, bsdf, light, mis };
Strategy strategy_from_name(std::string_view name);
std::string_view strategy_name(Strategy s);

struct DirectOptions {
    Strategy strategy = Strategy::mis;
    mis::Heuristic heuristic = mis::Heuristic::power;
    int light_samples = 1; // n_light per camera sample
    int bsdf_samples = 1;  // n_bsdf per camera sample (also the direction count for uniform/cosine)
};

// Technique channels of the film, in this order.
enum TechniqueChannel { kEmitted = 0, kLightTechnique = 1, kBsdfTechnique = 2 };
std::vector<std::string> technique_channel_names();

// A direction drawn by BSDF sampling (or the uniform and cosine baselines), waiting for its ray.
// What it brings depends on what the ray hits: L_e · throughput · w, with w its MIS weight
// against light sampling at the light it finds.
struct BsdfRay {
    Ray ray;             // from the shading point along the drawn direction wi (unit)
    Spectrum throughput; // f · |cos θi| / (n_b p_b)
    float q_bsdf;        // n_b p_b: the technique's count-weighted density, for the MIS weight
    Receiver receiver;   // the shading point, where the light technique's density is taken
    uint32_t sample;     // the camera sample's index in the batch
};

class DirectIntegrator {
  public:
    explicit DirectIntegrator(DirectOptions options);

    // The rays a batch of camera samples waits for, with the terms they bring: light sampling's
    // shadow rays and BSDF sampling's rays. shade() files them; resolve() traces them together
    // (coherent ones as packets) and adds the terms. Per thread, reused from batch to batch.
    struct Pending {
        ShadowBatch shadows;
        std::vector<BsdfRay> bsdf_rays;
        // resolve()'s scratch: the BSDF rays and their hits.
        std::vector<Ray> rays;
        std::vector<std::optional<SurfaceHit>> hits;
    };

    // Camera sample `sample` of a batch, arriving along camera_ray with first hit `hit` (the
    // renderer traces a tile's camera rays together). Returns the emission seen directly and
    // files each technique's rays in `pending`; their terms count once resolve() has run. The
    // sampler stands at the first integrator dimension, Sampler::kPixelDimensions.
    SampleValue shade(const Scene& scene, const Ray& camera_ray,
                      const std::optional<SurfaceHit>& hit, Sampler& sampler, Pending& pending,
                      uint32_t sample) const;
    // Traces every pending ray and adds its term to samples[its sample]; empties `pending`.
    void resolve(const Scene& scene, Pending& pending, std::span<SampleValue> samples,
                 TraceContext& ctx) const;
    // The whole estimate for one ray on its own: trace it, shade, resolve.
    SampleValue li(const Scene& scene, const Ray& camera_ray, Sampler& sampler,
                   TraceContext& ctx) const;
    const DirectOptions& options() const { return opt_; }
    std::string describe() const;

  private:
    struct Shading; // the frame and BSDF at the hit, see the .cpp
    void sample_lights(const Scene& scene, const Shading& sh, Sampler& sampler,
                       ShadowBatch& shadows, uint32_t sample) const;
    void sample_directions(const Shading& sh, Sampler& sampler, std::vector<BsdfRay>& rays,
                           uint32_t sample) const;
    void resolve_bsdf_rays(const Scene& scene, Pending& pending, std::span<SampleValue> samples,
                           TraceContext& ctx) const;
    // The light technique's (selection × light) pdf of direction wi toward `light`.
    float light_pdf(const Scene& scene, const Receiver& r, const Light& light, Vec3 wi) const;

    DirectOptions opt_;
};

} // namespace lumis
