// Light interface. Lights see only a minimal receiver context (geometry/interaction.h: Receiver,
// the point and its normal) and know nothing of BSDFs or the renderer.
//
//   sample_li(ref, u, λ)  draws a direction wi from ref.p toward the light with density pdf per
//                         unit solid angle at ref.p; returns {wi, Li (unoccluded radiance
//                         arriving along −wi), pdf, the light point (for the shadow ray), delta}.
//                         nullopt when the draw gives no light (a back-facing point, a receiver
//                         behind a one-sided emitter). The caller traces the shadow ray.
//   pdf_li(ref, wi)       the density sample_li draws wi with, per unit solid angle (0 when the
//                         ray ref.p + t·wi does not reach the light).
//   le(p, n, uv, w, λ)    an area light's radiance leaving its point p (normal n) along w, w
//                         pointing away from the light: what a ray that hits the light sees.
//   le_escaped(d, λ)      an infinite light's radiance arriving along a ray of direction d that
//                         left the scene (0 for lights at finite distance).
//   power()               total emitted power (W, the channels' average), for light selection.
//   bounds()              where the light is, which way it emits and how much (light_bounds.h),
//                         for the light BVH; nullopt for a light with no finite bounds (infinite
//                         and distant lights), which the BVH sampler chooses beside its tree.
//
// Area lights take a sampling technique, by area, by solid angle or by projected solid angle
// (geometry/shape.h); all give the same expected value and differ only in variance (tests/lights/
// prove both). A delta light (point, spot, distant: the light-sampling issue) returns delta = true:
// no other technique can find it, so MIS gives it weight 1 (mis.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "lumis/geometry/interaction.h"
#include "lumis/lights/light_bounds.h"
#include "lumis/math/bounds.h"
#include "lumis/math/rgb.h"
#include "lumis/math/scene_spectrum.h"
#include "lumis/math/spectrum.h"
#include "lumis/math/vec.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

struct LightSample {
    Vec3 wi;
    Spectrum li;
    float pdf = 0;
    // The light point the shadow ray must reach, with its error bound and normal; for an
    // infinite light `infinite` is set and the shadow ray is unbounded.
    Vec3 p, p_error, n;
    bool infinite = false;
    bool delta = false;
};

enum class AreaSampling { area, solid_angle, projected };

class Light {
  public:
    virtual ~Light() = default;
    virtual std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u,
                                                 const SampledWavelengths& lambda) const = 0;
    virtual float pdf_li(const Receiver& ref, Vec3 wi) const = 0;
    virtual Spectrum le(Vec3 p, Vec3 n, Vec2 uv, Vec3 w, const SampledWavelengths& lambda) const {
        (void)p, (void)n, (void)uv, (void)w, (void)lambda;
        return {};
    }
    virtual Spectrum le_escaped(Vec3 d, const SampledWavelengths& lambda) const {
        (void)d, (void)lambda;
        return {};
    }
    virtual float power() const = 0;
    virtual std::optional<LightBounds> bounds() const { return std::nullopt; }
    // Infinite lights learn the scene's extent here, once it is complete (for power()).
    virtual void preprocess(const Bounds3& scene_bounds) { (void)scene_bounds; }
    virtual bool is_infinite() const { return false; }
    // An emitter whose surface lies in one plane (a triangle, a rectangle, a disk): no point of
    // it lights another, so a point on it receives nothing from it.
    virtual bool is_flat() const { return false; }
    virtual std::string describe() const = 0;
};

// Throws lumis::Error, naming `what` ("area light radiance", …), unless every channel of an
// emitted radiance is finite and >= 0.
void check_radiance(Rgb radiance, const char* what);

// A light's emission at the path's wavelengths: its RGB through the illuminant uplift, or
// in spectral mode the spectrum the scene file gave (a blackbody, a named or inline table,
// normalised and scaled as the RGB is), when it gave one.
Spectrum emitted(Rgb rgb, const std::optional<SceneSpectrum>& spectrum,
                 const SampledWavelengths& lambda);

// Names as on the command line: area, solid-angle, projected. Throws lumis::Error on a typo.
AreaSampling area_sampling_from_name(std::string_view name);
std::string_view area_sampling_name(AreaSampling s);

} // namespace lumis
