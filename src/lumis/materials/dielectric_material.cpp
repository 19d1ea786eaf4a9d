#include "lumis/materials/dielectric_material.h"

#include "lumis/bsdfs/dielectric.h"

namespace lumis {

const Bsdf* DielectricMaterial::bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                                     ScratchBuffer& scratch) const {
    const MicrofacetDistribution d = roughness_.at(TextureEvalContext(si));
    if (eta_spectrum_ && lambda.spectral()) [[unlikely]]
        return DielectricBsdf::at_wavelength_0(*eta_spectrum_, eta_, d, lambda, scratch);
    return scratch.make<DielectricBsdf>(eta_, d);
}

} // namespace lumis
