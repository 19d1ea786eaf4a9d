#include "lumis/materials/dielectric_material.h"

#include "lumis/bsdfs/dielectric.h"

namespace lumis {

const Bsdf* DielectricMaterial::bsdf(const SurfaceInteraction& si, const SampledWavelengths&,
                                     ScratchBuffer& scratch) const {
    return scratch.make<DielectricBsdf>(eta_, roughness_.at(TextureEvalContext(si)));
}

} // namespace lumis
