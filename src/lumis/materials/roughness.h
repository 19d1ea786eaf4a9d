// A microfacet roughness given by textures, as pbrt-v4's materials take it: "uroughness" and
// "vroughness" (both "roughness" unless given apart), mapped to α = √roughness when
// `remaproughness` is true (its default), and the GGX distribution of that α at a point.
#pragma once

#include <memory>

#include "lumis/bsdfs/microfacet.h"
#include "lumis/textures/texture.h"

namespace lumis {

struct RoughnessTextures {
    std::shared_ptr<const FloatTexture> u, v;
    bool remap = true;
    VndfMethod method = VndfMethod::heitz;

    // The distribution at a point; a negative roughness counts as 0.
    MicrofacetDistribution at(const TextureEvalContext& ctx) const;
    bool is_constant() const { return u->is_constant() && v->is_constant(); }
};

} // namespace lumis
