// Coated conductor: a dielectric coat over a metal (lacquered or oxidised copper, car paint's
// clear coat over flakes), pbrt-v4's `coatedconductor` material (PBRT 4th ed., sec. 14.3.3).
// Parameters as pbrt-v4's: the coat's η and roughness (interface.*), the conductor's η, k (or
// reflectance) and roughness (conductor.*), and the slab's LayerParams (layered.h). The
// conductor's η and k are relative to the coat: pbrt-v4 divides them by the coat's η before
// building the base, and so must the caller here.
#pragma once

#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/layered.h"

namespace lumis {

using CoatedConductorBsdf = LayeredBsdf<ConductorBsdf>;
extern template class LayeredBsdf<ConductorBsdf>;

inline CoatedConductorBsdf make_coated_conductor(const DielectricBsdf& coat,
                                                 const ConductorBsdf& base,
                                                 const LayerParams& params = {}) {
    return CoatedConductorBsdf(coat, base, params);
}

} // namespace lumis
