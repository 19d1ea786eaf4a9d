// Coated diffuse: a dielectric coat (varnish, plastic's clear binder) over a Lambertian base,
// pbrt-v4's `coateddiffuse` material (PBRT 4th ed., sec. 14.3.3). Its parameters as pbrt-v4's:
// the coat's η (default 1.5) and roughness, the base's reflectance, and the slab's thickness,
// albedo, g, maxdepth and nsamples (LayerParams, layered.h).
#pragma once

#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/layered.h"

namespace lumis {

using CoatedDiffuseBsdf = LayeredBsdf<Lambert>;
extern template class LayeredBsdf<Lambert>;

inline CoatedDiffuseBsdf make_coated_diffuse(const DielectricBsdf& coat, Spectrum reflectance,
                                             const LayerParams& params = {}) {
    return CoatedDiffuseBsdf(coat, Lambert(reflectance), params);
}

} // namespace lumis
