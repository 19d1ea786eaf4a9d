#include "lumis/materials/conductor_material.h"

#include <algorithm>

#include "lumis/bsdfs/conductor.h"
#include "lumis/materials/material_inputs.h"

namespace lumis {

const Bsdf* ConductorMaterial::bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                                    ScratchBuffer& scratch) const {
    const TextureEvalContext ctx(si);
    const MicrofacetDistribution d = in_.roughness.at(ctx);
    if (in_.reflectance)
        return scratch.make<ConductorBsdf>(
            ConductorBsdf::from_reflectance(d, reflectance_at(*in_.reflectance, ctx, lambda)));
    // η must stay positive for the Fresnel term; a texture reading 0 gets a tiny η.
    const Spectrum e = unbounded_at(*in_.eta, ctx, lambda);
    const Spectrum eta = map_lanes(e, [](float x) { return std::max(x, 1e-4f); });
    return scratch.make<ConductorBsdf>(d, eta, unbounded_at(*in_.k, ctx, lambda));
}

} // namespace lumis
