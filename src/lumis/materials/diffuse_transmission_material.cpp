#include "lumis/materials/diffuse_transmission_material.h"

#include "lumis/bsdfs/diffuse_transmission.h"
#include "lumis/materials/material_inputs.h"

namespace lumis {

const Bsdf* DiffuseTransmissionMaterial::bsdf(const SurfaceInteraction& si,
                                              const SampledWavelengths& lambda,
                                              ScratchBuffer& scratch) const {
    const TextureEvalContext ctx(si);
    const Spectrum rs = reflectance_at(*r_, ctx, lambda, scale_);
    const Spectrum ts = reflectance_at(*t_, ctx, lambda, scale_);
    if (rs.is_black() && ts.is_black()) return nullptr;
    return scratch.make<DiffuseTransmissionBsdf>(rs, ts);
}

} // namespace lumis
