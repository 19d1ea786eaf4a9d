// Material: what a surface is made of. At a shading point it evaluates its parameters (constants,
// or textures read at the hit: textures/texture.h) at the sample's wavelengths and returns the
// BSDF of that point, built in the thread's ScratchBuffer, so shading allocates nothing.
// Materials sit above bsdfs/ (what they build) and textures/ (what they read).
#pragma once

#include <string>

#include "lumis/bsdfs/bsdf.h"
#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/geometry/interaction.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

// What a path vertex shades with: the BSDF and the unit shading normal its local frame is built
// around (the interaction's, or a bump-mapped one).
struct ShadingPoint {
    const Bsdf* bsdf = nullptr;
    Vec3 ns;
};

class Material {
  public:
    virtual ~Material() = default;
    // The BSDF at `si`; null for a surface that reflects nothing (a pure emitter, a black body),
    // where a path ends. The pointer lives until `scratch` is reset.
    virtual const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                             ScratchBuffer& scratch) const = 0;
    // The BSDF and its normal: si.ns by default; a bump or normal map (bump_map.h) tilts it and
    // hands the material underneath the bumped interaction.
    virtual ShadingPoint shade(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const {
        return {bsdf(si, lambda, scratch), si.ns};
    }
    // True for a material that reads the hit's uv or derivatives (textures, bump maps): the
    // integrator then has the scene fill them in before calling bsdf() (interaction.h).
    virtual bool needs_parametrisation() const { return false; }
    virtual std::string describe() const = 0;
};

} // namespace lumis
