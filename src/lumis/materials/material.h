// Material: what a surface is made of. At a shading point it evaluates its parameters (constants
// now; textures read at the hit's uv come with the scene-file issue) at the sample's wavelengths
// and returns the BSDF of that point, built in the thread's ScratchBuffer, so shading allocates
// nothing. Materials sit above both bsdfs/ (what they build) and image/ (what textures will read).
#pragma once

#include <string>

#include "lumis/bsdfs/bsdf.h"
#include "lumis/geometry/interaction.h"
#include "lumis/materials/scratch_buffer.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

class Material {
  public:
    virtual ~Material() = default;
    // The BSDF at `si`; null for a surface that reflects nothing (a pure emitter, a black body),
    // where a path ends. The pointer lives until `scratch` is reset.
    virtual const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                             ScratchBuffer& scratch) const = 0;
    // True for a material that reads the hit's uv or derivatives (textures, bump maps): the
    // integrator then has the scene fill them in before calling bsdf() (interaction.h).
    virtual bool needs_parametrisation() const { return false; }
    virtual std::string describe() const = 0;
};

} // namespace lumis
