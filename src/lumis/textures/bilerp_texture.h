// pbrt-v4's "bilerp" texture: the bilinear interpolation of four corner values over a 2D
// mapping's (s, t), (1 − s)(1 − t) v00 + s(1 − t) v10 + (1 − s) t v01 + s t v11, not wrapped:
// outside the unit square it extrapolates, as pbrt-v4's does.
#pragma once

#include "lumis/textures/texture.h"
#include "lumis/textures/texture_mapping.h"

namespace lumis {

template <typename T>
class BilerpTexture final : public Texture<T> {
  public:
    BilerpTexture(const TextureMapping2D& mapping, T v00, T v01, T v10, T v11)
        : mapping_(mapping), v00_(v00), v01_(v01), v10_(v10), v11_(v11) {}
    T evaluate(const TextureEvalContext& ctx) const override {
        return interpolate(mapping_.map(ctx).st, v00_, v01_, v10_, v11_);
    }
    // Each corner lifted, then interpolated, as pbrt-v4's bilerp of four spectra.
    sampled_t<T> at_wavelengths(const TextureEvalContext& ctx, const SampledWavelengths& lambda,
                                ColorRole role) const override {
        const auto lift = [&](T v) { return lift_by_role(v, lambda, role); };
        return interpolate(mapping_.map(ctx).st, lift(v00_), lift(v01_), lift(v10_), lift(v11_));
    }

  private:
    template <typename V>
    static V interpolate(Vec2 st, V v00, V v01, V v10, V v11) {
        const float s = st.x, t = st.y;
        return v00 * ((1 - s) * (1 - t)) + v10 * (s * (1 - t)) + v01 * ((1 - s) * t) +
               v11 * (s * t);
    }

    TextureMapping2D mapping_;
    T v00_, v01_, v10_, v11_;
};

} // namespace lumis
