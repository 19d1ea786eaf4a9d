// Textures: values that vary over a surface, evaluated at a shading point (PBRT 4th ed., ch. 10).
// A float texture gives a number (roughness, a bump map's displacement, alpha), a spectrum
// texture an RGB colour, which the material lifts to the sample's wavelengths with the role of
// the parameter (math/wavelengths.h). Both are the same interface, Texture<float> and
// Texture<Rgb>; the combinators (scale, mix, …) are written once for both.
//
// TextureEvalContext is what a texture may read of the point: its position in render space, the
// geometric normal, the surface's (u, v), and the footprint of a pixel there (∂p/∂x, ∂p/∂y,
// ∂u/∂x, …), which image textures filter over (their MIP level) and the checkerboard integrates.
// The scene sets it at every textured hit as pbrt-v4 does (Scene::set_footprint: the camera ray's
// differentials at its hit, Camera::Approximate_dp_dxy deeper); a zero footprint reads the
// finest level.
#pragma once

#include <memory>

#include "lumis/geometry/interaction.h"
#include "lumis/math/rgb.h"
#include "lumis/math/vec.h"

namespace lumis {

struct TextureEvalContext {
    Vec3 p;              // render space
    Vec3 dpdx{}, dpdy{}; // change of p across a pixel (zero: no footprint)
    Vec3 n;              // unit geometric normal
    Vec2 uv;
    float dudx = 0, dudy = 0, dvdx = 0, dvdy = 0;

    TextureEvalContext() = default;
    // The point of a parametrised interaction (interaction.h).
    explicit TextureEvalContext(const SurfaceInteraction& si)
        : p(si.p), dpdx(si.dpdx), dpdy(si.dpdy), n(si.ng), uv(si.uv), dudx(si.dudx), dudy(si.dudy),
          dvdx(si.dvdx), dvdy(si.dvdy) {}
};

template <typename T>
class Texture {
  public:
    virtual ~Texture() = default;
    virtual T evaluate(const TextureEvalContext& ctx) const = 0;
    // True for a texture that is the same everywhere (its value at any point).
    virtual bool is_constant() const { return false; }
};

using FloatTexture = Texture<float>;
using SpectrumTexture = Texture<Rgb>;

// The same value everywhere: pbrt-v4's "constant", and every parameter given as a number.
template <typename T>
class ConstantTexture final : public Texture<T> {
  public:
    explicit ConstantTexture(T value) : value_(value) {}
    T evaluate(const TextureEvalContext&) const override { return value_; }
    bool is_constant() const override { return true; }
    T value() const { return value_; }

  private:
    T value_;
};

template <typename T>
std::shared_ptr<const Texture<T>> constant_texture(T value) {
    return std::make_shared<ConstantTexture<T>>(value);
}

} // namespace lumis
