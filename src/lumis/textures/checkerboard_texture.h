// pbrt-v4's "checkerboard" texture (PBRT 4th ed., sec. 10.5): in 2D, tex1 on the squares where
// ⌊s⌋ + ⌊t⌋ is even, tex2 on the others, (s, t) from a 2D mapping; in 3D ("dimension" 3), tex1 on
// the cubes where ⌊x⌋ + ⌊y⌋ + ⌊z⌋ is even, p in texture space. Filtered as pbrt-v4 filters it by
// default: the checkerboard integrated in closed form against a triangle filter of half-width
// 1.5·max(|∂s/∂x|, |∂s/∂y|) in s (likewise in t, or in x, y, z); with a zero footprint, the
// point value.
#pragma once

#include <memory>
#include <optional>

#include "lumis/textures/texture.h"
#include "lumis/textures/texture_mapping.h"

namespace lumis {

// The weight of tex2 at a point: 0 on tex1's squares, 1 on tex2's, in between where the
// footprint straddles an edge.
float checkerboard_weight(const TexCoord2D& c);
// The same in 3D, at p with the footprint dpdx, dpdy (texture space).
float checkerboard_weight_3d(Vec3 p, Vec3 dpdx, Vec3 dpdy);

template <typename T>
class CheckerboardTexture final : public Texture<T> {
  public:
    CheckerboardTexture(const TextureMapping2D& mapping, std::shared_ptr<const Texture<T>> tex1,
                        std::shared_ptr<const Texture<T>> tex2)
        : mapping_(mapping), tex1_(std::move(tex1)), tex2_(std::move(tex2)) {}
    // The 3D checkerboard, in the space texture_from_render takes points to.
    CheckerboardTexture(const Transform& texture_from_render,
                        std::shared_ptr<const Texture<T>> tex1,
                        std::shared_ptr<const Texture<T>> tex2)
        : texture_from_render_(texture_from_render), tex1_(std::move(tex1)),
          tex2_(std::move(tex2)) {}
    T evaluate(const TextureEvalContext& ctx) const override {
        const float w = weight(ctx);
        const T t1 = w != 1 ? tex1_->evaluate(ctx) : T(0);
        const T t2 = w != 0 ? tex2_->evaluate(ctx) : T(0);
        return t1 * (1 - w) + t2 * w;
    }
    sampled_t<T> at_wavelengths(const TextureEvalContext& ctx, const SampledWavelengths& lambda,
                                ColorRole role) const override {
        using S = sampled_t<T>;
        const float w = weight(ctx);
        const S t1 = w != 1 ? tex1_->at_wavelengths(ctx, lambda, role) : S(0);
        const S t2 = w != 0 ? tex2_->at_wavelengths(ctx, lambda, role) : S(0);
        return t1 * (1 - w) + t2 * w;
    }
    bool has_spectrum() const override { return tex1_->has_spectrum() || tex2_->has_spectrum(); }

  private:
    float weight(const TextureEvalContext& ctx) const {
        return texture_from_render_ ? checkerboard_weight_3d(texture_from_render_->point(ctx.p),
                                                             texture_from_render_->vector(ctx.dpdx),
                                                             texture_from_render_->vector(ctx.dpdy))
                                    : checkerboard_weight(mapping_.map(ctx));
    }

    TextureMapping2D mapping_;
    std::optional<Transform> texture_from_render_; // set for the 3D checkerboard
    std::shared_ptr<const Texture<T>> tex1_, tex2_;
};

} // namespace lumis
