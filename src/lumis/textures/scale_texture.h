// pbrt-v4's "scale" texture: tex · scale, both textures (PBRT 4th ed., sec. 10.3.2). The scale
// is evaluated first, and tex only where the scale is not zero.
#pragma once

#include <memory>

#include "lumis/textures/texture.h"

namespace lumis {

template <typename T>
class ScaleTexture final : public Texture<T> {
  public:
    ScaleTexture(std::shared_ptr<const Texture<T>> tex, std::shared_ptr<const FloatTexture> scale)
        : tex_(std::move(tex)), scale_(std::move(scale)) {}
    T evaluate(const TextureEvalContext& ctx) const override {
        const float s = scale_->evaluate(ctx);
        return s == 0 ? T(0) : tex_->evaluate(ctx) * s;
    }
    sampled_t<T> at_wavelengths(const TextureEvalContext& ctx, const SampledWavelengths& lambda,
                                ColorRole role) const override {
        const float s = scale_->evaluate(ctx);
        return s == 0 ? sampled_t<T>(0) : tex_->at_wavelengths(ctx, lambda, role) * s;
    }
    bool is_constant() const override { return tex_->is_constant() && scale_->is_constant(); }
    bool has_spectrum() const override { return tex_->has_spectrum(); }

  private:
    std::shared_ptr<const Texture<T>> tex_;
    std::shared_ptr<const FloatTexture> scale_;
};

} // namespace lumis
