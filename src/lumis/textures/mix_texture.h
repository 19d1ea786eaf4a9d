// pbrt-v4's two mixing textures (PBRT 4th ed., sec. 10.3.2):
//   mix           (1 − amount)·tex1 + amount·tex2, amount a float texture;
//   directionmix  amount = |n · dir| (the geometric normal against a fixed unit direction, given
//                 in the texture's space and turned to render space): amount·tex1 +
//                 (1 − amount)·tex2, so tex1 faces dir and tex2 lies edge-on to it.
// Each side is evaluated only where its weight is not zero.
#pragma once

#include <cmath>
#include <memory>

#include "lumis/textures/texture.h"

namespace lumis {

template <typename T>
class MixTexture final : public Texture<T> {
  public:
    MixTexture(std::shared_ptr<const Texture<T>> tex1, std::shared_ptr<const Texture<T>> tex2,
               std::shared_ptr<const FloatTexture> amount)
        : tex1_(std::move(tex1)), tex2_(std::move(tex2)), amount_(std::move(amount)) {}
    T evaluate(const TextureEvalContext& ctx) const override {
        const float a = amount_->evaluate(ctx);
        const T t1 = a != 1 ? tex1_->evaluate(ctx) : T(0);
        const T t2 = a != 0 ? tex2_->evaluate(ctx) : T(0);
        return t1 * (1 - a) + t2 * a;
    }
    sampled_t<T> at_wavelengths(const TextureEvalContext& ctx, const SampledWavelengths& lambda,
                                ColorRole role) const override {
        using S = sampled_t<T>;
        const float a = amount_->evaluate(ctx);
        const S t1 = a != 1 ? tex1_->at_wavelengths(ctx, lambda, role) : S(0);
        const S t2 = a != 0 ? tex2_->at_wavelengths(ctx, lambda, role) : S(0);
        return t1 * (1 - a) + t2 * a;
    }
    bool is_constant() const override {
        return tex1_->is_constant() && tex2_->is_constant() && amount_->is_constant();
    }
    bool has_spectrum() const override { return tex1_->has_spectrum() || tex2_->has_spectrum(); }

  private:
    std::shared_ptr<const Texture<T>> tex1_, tex2_;
    std::shared_ptr<const FloatTexture> amount_;
};

template <typename T>
class DirectionMixTexture final : public Texture<T> {
  public:
    // `dir` in render space, unit.
    DirectionMixTexture(std::shared_ptr<const Texture<T>> tex1,
                        std::shared_ptr<const Texture<T>> tex2, Vec3 dir)
        : tex1_(std::move(tex1)), tex2_(std::move(tex2)), dir_(dir) {}
    T evaluate(const TextureEvalContext& ctx) const override {
        const float a = std::abs(dot(ctx.n, dir_));
        const T t1 = a != 0 ? tex1_->evaluate(ctx) : T(0);
        const T t2 = a != 1 ? tex2_->evaluate(ctx) : T(0);
        return t1 * a + t2 * (1 - a);
    }
    sampled_t<T> at_wavelengths(const TextureEvalContext& ctx, const SampledWavelengths& lambda,
                                ColorRole role) const override {
        using S = sampled_t<T>;
        const float a = std::abs(dot(ctx.n, dir_));
        const S t1 = a != 0 ? tex1_->at_wavelengths(ctx, lambda, role) : S(0);
        const S t2 = a != 1 ? tex2_->at_wavelengths(ctx, lambda, role) : S(0);
        return t1 * a + t2 * (1 - a);
    }
    bool has_spectrum() const override { return tex1_->has_spectrum() || tex2_->has_spectrum(); }

  private:
    std::shared_ptr<const Texture<T>> tex1_, tex2_;
    Vec3 dir_;
};

} // namespace lumis
