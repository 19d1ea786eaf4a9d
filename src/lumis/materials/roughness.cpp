#include "lumis/materials/roughness.h"

#include <algorithm>

namespace lumis {

MicrofacetDistribution RoughnessTextures::at(const TextureEvalContext& ctx) const {
    const float ru = std::max(0.0f, u->evaluate(ctx)), rv = std::max(0.0f, v->evaluate(ctx));
    const float ax = remap ? roughness_to_alpha(ru) : ru;
    const float ay = remap ? roughness_to_alpha(rv) : rv;
    return MicrofacetDistribution(MicrofacetType::ggx, ax, ay,
                                  method == VndfMethod::bounded ? VndfMethod::heitz : method);
}

} // namespace lumis
