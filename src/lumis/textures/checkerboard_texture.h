// pbrt-v4's 2D "checkerboard" texture (PBRT 4th ed., sec. 10.5): tex1 on the squares where
// ⌊s⌋ + ⌊t⌋ is even, tex2 on the others, (s, t) from a 2D mapping. Filtered as pbrt-v4 filters
// it by default: the checkerboard integrated in closed form against a triangle filter of
// half-width 1.5·max(|∂s/∂x|, |∂s/∂y|) in s (and likewise in t); with a zero footprint, the
// point value.
#pragma once

#include <memory>

#include "lumis/textures/texture.h"
#include "lumis/textures/texture_mapping.h"

namespace lumis {

// The weight of tex2 at a point: 0 on tex1's squares, 1 on tex2's, in between where the
// footprint straddles an edge.
float checkerboard_weight(const TexCoord2D& c);

template <typename T>
class CheckerboardTexture final : public Texture<T> {
  public:
    CheckerboardTexture(const TextureMapping2D& mapping, std::shared_ptr<const Texture<T>> tex1,
                        std::shared_ptr<const Texture<T>> tex2)
        : mapping_(mapping), tex1_(std::move(tex1)), tex2_(std::move(tex2)) {}
    T evaluate(const TextureEvalContext& ctx) const override {
        const float w = checkerboard_weight(mapping_.map(ctx));
        const T t1 = w != 1 ? tex1_->evaluate(ctx) : T(0);
        const T t2 = w != 0 ? tex2_->evaluate(ctx) : T(0);
        return t1 * (1 - w) + t2 * w;
    }

  private:
    TextureMapping2D mapping_;
    std::shared_ptr<const Texture<T>> tex1_, tex2_;
};

} // namespace lumis
