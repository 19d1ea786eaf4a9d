// Textures: values that vary over a surface, evaluated at a shading point (PBRT 4th ed., ch. 10).
// A float texture gives a number (roughness, a bump map's displacement, alpha), a spectrum
// texture an RGB colour (evaluate) and, in spectral mode, a Spectrum at the sample's wavelengths
// (at_wavelengths) for a parameter of a given role: an RGB is lifted by the role (a reflectance
// bounded, η and k unbounded: math/wavelengths.h), as pbrt-v4 lifts its RGB textures and image
// texels, a scene spectrum (scene_spectrum_texture.h) is sampled, and the combinators (scale,
// mix, …) combine their inputs' spectra, as pbrt-v4's SpectrumTextures do. RGB mode reads
// evaluate() alone, as it did before spectra. Both kinds are the same interface, Texture<float>
// and Texture<Rgb>; the combinators are written once for both.
//
// TextureEvalContext is what a texture may read of the point: its position in render space, the
// geometric normal, the surface's (u, v), and the footprint of a pixel there (∂p/∂x, ∂p/∂y,
// ∂u/∂x, …), which image textures filter over (their MIP level) and the checkerboard integrates.
// The scene sets it at every textured hit as pbrt-v4 does (Scene::set_footprint: the camera ray's
// differentials at its hit, Camera::Approximate_dp_dxy deeper); a zero footprint reads the
// finest level.
#pragma once

#include <algorithm>
#include <limits>
#include <memory>

#include "lumis/geometry/interaction.h"
#include "lumis/math/rgb.h"
#include "lumis/math/vec.h"
#include "lumis/math/wavelengths.h"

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

// What a texture's value becomes at a spectral sample: a number stays a number, a colour is a
// Spectrum at the sample's wavelengths.
template <typename T>
struct SampledValue {
    using type = T;
};
template <>
struct SampledValue<Rgb> {
    using type = Spectrum;
};
template <typename T>
using sampled_t = typename SampledValue<T>::type;

// An RGB value at the wavelengths as a parameter of that role reads it, as pbrt-v4 lifts an RGB
// texture's value: a reflectance clamped to [0, 1] (RGBAlbedoSpectrum), an unbounded value or an
// emission clamped at 0 (RGBUnboundedSpectrum, RGBIlluminantSpectrum). A number is itself.
inline Spectrum lift_by_role(Rgb c, const SampledWavelengths& lambda, ColorRole role) {
    const float hi = role == ColorRole::reflectance ? 1.0f : std::numeric_limits<float>::max();
    return to_spectrum(
        Rgb(std::clamp(c.r, 0.f, hi), std::clamp(c.g, 0.f, hi), std::clamp(c.b, 0.f, hi)), lambda,
        role);
}
inline float lift_by_role(float v, const SampledWavelengths&, ColorRole) { return v; }

template <typename T>
class Texture {
  public:
    virtual ~Texture() = default;
    virtual T evaluate(const TextureEvalContext& ctx) const = 0;
    // The value at a spectral sample's wavelengths for a parameter of role `role` (spectral mode
    // only): by default evaluate()'s, lifted by the role (lift_by_role).
    virtual sampled_t<T> at_wavelengths(const TextureEvalContext& ctx,
                                        const SampledWavelengths& lambda, ColorRole role) const {
        return lift_by_role(evaluate(ctx), lambda, role);
    }
    // True for a texture that is the same everywhere (its value at any point).
    virtual bool is_constant() const { return false; }
    // True if at_wavelengths() is not the lift of evaluate(): the texture, or one it reads,
    // holds a scene spectrum (the pbrt reader then keeps it per point, not reduced to an RGB).
    virtual bool has_spectrum() const { return false; }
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
