// The path tracer: the lecture's estimators at every vertex of a path (Kajiya 1986; Veach's
// thesis ch. 9 for MIS; PBRT 4th ed., sec. 13.4, whose PathIntegrator this follows).
//
//   L(x₀ → camera) = L_e + Σ over the path's vertices x_k of  β_k · (direct light at x_k),
// with β_k the throughput f·|cos|/p of the bounces before x_k. At each vertex:
//   1. emission found by the ray that reached it, counted by the strategy's rule (below);
//   2. light sampling: a light chosen by the scene's LightSampler (pmf), a point on it; its term
//      waits in the ShadowBatch for its shadow ray;
//   3. a direction drawn by the strategy's technique, which carries the path on;
//   4. Russian roulette (pbrt-v4's rule: on β·η² when its largest channel is below 1, past
//      rr_depth bounces; the survivors are divided by the survival probability, so it is
//      unbiased).
// The strategies are options of this one estimator:
//   uniform, cosine, bsdf  directions by that technique; emission they find counts in full; no
//                          light sampling ("BSDF sampling").
//   light                  light sampling for direct light; directions only carry the path on,
//                          and emission they find counts only after a specular bounce (which
//                          light sampling cannot reproduce) or seen by the camera.
//   mis                    both, emission found by a direction weighted against light sampling
//                          with the heuristic, count-weighted (Veach sec. 9.2.2):
//                            w_light = weight(h, n_l·p_light, n_b·p_bsdf), w_bsdf likewise.
// Specular bounces skip MIS (their density is a delta; bsdf.h) and light sampling is skipped at
// purely specular vertices, where uniform and cosine also draw by the BSDF (no density over the
// hemisphere can find a delta).
//
// Counts. At the first vertex --light-samples n_l and --bsdf-samples n_b keep the meaning they
// have for direct lighting: n_l light samples and n_b directions; the path continues from the
// first direction and the others only look for emission. Deeper vertices take one of each.
// max_depth as in pbrt-v4: 0 sees emission only, 1 is direct lighting (the same estimator as
// --integrator direct, bit for bit), −1 unlimited (paths then end by roulette, or after
// kUnlimitedDepth bounces, whichever comes first).
//
// Sampler dimensions, in the order each vertex consumes them (the one place this is written):
//   n_l × { get1d() light choice, get2d() point on the light }   if the strategy samples lights
//   n_d × { get1d() lobe choice,  get2d() direction }             n_d: max(n_b, 1) at the first
//                                                                 vertex (1 for `light`), else 1
//   get1d() Russian roulette
// A vertex draws all of them whatever it finds (a specular vertex draws the light dimensions
// and discards them), so vertex k starts at a dimension known in advance. A get1d() takes one
// dimension and a get2d() two, as one request (samplers/sampler.h): a vertex takes
// 3 n_l + 3 n_d + 1 dimensions, and each 2D request above is served whole by the sampler
// (a padded sampler gives it its own (0, 2) pair).
//
// The batched shape: a tile's paths advance together, one bounce at a time, each bounce's rays
// traced as one Embree stream; shadow rays and the first vertex's extra directions are traced
// at the end, and their terms added in the order they were filed, so a sample's value does not
// depend on the batch it was in (li() is the same loop over a batch of one).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "lumis/render/integrator.h"
#include "lumis/render/shadow_batch.h"
#include "lumis/sampling/mis.h"

namespace lumis {

enum class Strategy { uniform, cosine, bsdf, light, mis };
Strategy strategy_from_name(std::string_view name);
std::string_view strategy_name(Strategy s);

// Technique channels of the film, in this order: emission the camera sees, light sampling's
// terms, the terms of emission found by directions. They sum to the value.
enum TechniqueChannel { kEmitted = 0, kLightTechnique = 1, kBsdfTechnique = 2 };
std::vector<std::string> technique_channel_names();

// Bounces a path with max_depth −1 makes at most.
inline constexpr int kUnlimitedDepth = 100000;

struct PathOptions {
    Strategy strategy = Strategy::mis;
    mis::Heuristic heuristic = mis::Heuristic::power;
    int light_samples = 1; // n_l at the first vertex
    int bsdf_samples = 1;  // n_b at the first vertex
    int max_depth = 5;     // −1: unlimited
    int rr_depth = 1;      // roulette from vertices with more bounces than this behind them
    bool aovs = false;     // fill SampleValue::aov at the first hit (film.h)
};

class PathIntegrator : public Integrator {
  public:
    // Throws lumis::Error for counts or depths out of range.
    explicit PathIntegrator(PathOptions options);

    std::unique_ptr<Workspace> make_workspace() const override;
    void li_batch(const Scene& scene, std::span<const CameraSample> samples,
                  uint32_t first_dimension, Sampler& sampler, Workspace& ws,
                  std::span<SampleValue> values, TraceContext& ctx) const override;
    SampleValue li(const Scene& scene, const Ray& ray, Sampler& sampler,
                   TraceContext& ctx) const override;
    std::vector<std::string> technique_names() const override { return technique_channel_names(); }
    std::string describe() const override;
    const PathOptions& options() const { return opt_; }

    // The state of one path between two vertices (see the .cpp).
    struct Path;

  private:
    // How the emission that a path's ray finds counts.
    enum class EmissionRule : uint8_t { full, mis, none };
    struct Shading; // the BSDF and frame at a vertex
    struct PathWorkspace;

    // Light samples and directions at a vertex of depth `depth`.
    int light_count(int depth) const;
    int direction_count(int depth) const;
    uint32_t vertex_dimensions(int depth) const;
    // How the emission found by the directions drawn at a vertex of depth `depth` counts.
    EmissionRule direction_rule(int depth) const;

    // The vertex step, shared by the batched loop and li(): emission found, light samples filed,
    // the next direction drawn. Returns false when the path ends here.
    bool vertex(const Scene& scene, Path& path, const std::optional<SurfaceHit>& hit,
                Sampler& sampler, PathWorkspace& ws, SampleValue& value) const;
    // The first hit's AOVs (film.h) but the albedo, which the first direction gives.
    void record_first_hit(const Scene& scene, const SurfaceHit& hit, SampleValue& value) const;
    // The emission the path's ray finds at `hit` (or, escaping, from the infinite lights),
    // weighted by the path's rule, added to `value`.
    void add_emission(const Scene& scene, const Path& path, const std::optional<SurfaceHit>& hit,
                      const SampledWavelengths& lambda, SampleValue& value) const;
    void sample_lights(const Scene& scene, const Path& path, const SurfaceHit& hit,
                       const Shading& sh, Sampler& sampler, PathWorkspace& ws) const;
    bool sample_directions(const Path& path, const SurfaceHit& hit, const Shading& sh,
                           Sampler& sampler, PathWorkspace& ws, Path& next) const;
    // Traces the rays filed along the way (shadow rays, extra first-vertex directions) and adds
    // their terms in filing order.
    void resolve(const Scene& scene, PathWorkspace& ws, std::span<SampleValue> values,
                 TraceContext& ctx) const;

    PathOptions opt_;
};

} // namespace lumis
