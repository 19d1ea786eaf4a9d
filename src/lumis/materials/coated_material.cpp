#include "lumis/materials/coated_material.h"

#include <algorithm>
#include <cmath>

#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/coated_diffuse.h"
#include "lumis/materials/material_inputs.h"

namespace lumis {

LayerParams CoatInputs::layer_at(const TextureEvalContext& ctx,
                                 const SampledWavelengths& lambda) const {
    LayerParams p;
    p.thickness = std::max(thickness->evaluate(ctx), 1e-6f);
    p.g = std::clamp(g->evaluate(ctx), -0.99f, 0.99f);
    p.albedo = reflectance_at(*albedo, ctx, lambda);
    p.max_depth = max_depth;
    p.n_samples = n_samples;
    p.exit_weight = exit_weight;
    return p;
}

const Bsdf* CoatedDiffuseMaterial::bsdf(const SurfaceInteraction& si,
                                        const SampledWavelengths& lambda,
                                        ScratchBuffer& scratch) const {
    const TextureEvalContext ctx(si);
    return scratch.make<CoatedDiffuseBsdf>(make_coated_diffuse(
        DielectricBsdf(coat_.eta, coat_.roughness.at(ctx)),
        reflectance_at(*reflectance_, ctx, lambda), coat_.layer_at(ctx, lambda)));
}

const Bsdf* CoatedConductorMaterial::bsdf(const SurfaceInteraction& si,
                                          const SampledWavelengths& lambda,
                                          ScratchBuffer& scratch) const {
    const TextureEvalContext ctx(si);
    Spectrum eta(1.0f), k;
    if (conductor_.reflectance) {
        const Spectrum r = reflectance_at(*conductor_.reflectance, ctx, lambda);
        const auto k_of = [](float x) {
            x = std::min(x, 0.9999f);
            return 2 * std::sqrt(x) / std::sqrt(1 - x);
        };
        k = map_lanes(r, k_of);
    } else {
        const Spectrum e = unbounded_at(*conductor_.eta, ctx, lambda);
        eta = map_lanes(e, [](float x) { return std::max(x, 1e-4f); });
        k = unbounded_at(*conductor_.k, ctx, lambda);
    }
    // Divided, not multiplied by 1/η, as pbrt-v4 does and as the pbrt reader's constant coated
    // conductor does, so that one of constant (or spectral) inputs renders the same bits.
    const ConductorBsdf base(conductor_.roughness.at(ctx), eta / coat_.eta, k / coat_.eta);
    return scratch.make<CoatedConductorBsdf>(make_coated_conductor(
        DielectricBsdf(coat_.eta, coat_.roughness.at(ctx)), base, coat_.layer_at(ctx, lambda)));
}

} // namespace lumis
