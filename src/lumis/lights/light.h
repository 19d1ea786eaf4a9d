// Light interface. Lights see only a minimal receiver context {p, n} and know nothing of
// BSDFs or the renderer.
//
//   sample_li(ref, u)   draws a direction wi from ref.p toward the light with density pdf per
//                       unit solid angle at ref.p; returns {wi, Li (unoccluded radiance arriving
//                       along −wi), pdf, distance to the light point, delta}. nullopt when the
//                       draw gives no light (a back-facing point, a receiver inside a sphere).
//                       The caller traces the shadow ray.
//   pdf_li(ref, wi)     the density sample_li draws wi with, per unit solid angle (0 when the
//                       ray ref.p + t·wi does not reach the light's emitting side).
//   le(p, n, w)         radiance emitted from the light point p (surface normal n) along w,
//                       w pointing away from the light: what a ray that hits the light sees.
//
// Area lights take a sampling technique, by area or by solid angle; both give the same
// expected value and differ only in variance (tests/lights/ prove both).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "lumis/math/spectrum.h"
#include "lumis/math/vec.h"

namespace lumis {

struct Receiver {
    Vec3 p;
    Vec3 n; // unit normal at p; zero for a point in a medium
};

struct LightSample {
    Vec3 wi;
    Spectrum li;
    float pdf = 0;
    float distance = 0;
    bool delta = false;
};

enum class AreaSampling { area, solid_angle };

class Light {
  public:
    virtual ~Light() = default;
    virtual std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u) const = 0;
    virtual float pdf_li(const Receiver& ref, Vec3 wi) const = 0;
    virtual Spectrum le(Vec3 p, Vec3 n, Vec3 w) const = 0;
    // Total emitted power (W, per RGB channel averaged), for power-based light selection.
    virtual float power() const = 0;
    virtual std::string describe() const = 0;
};

// Names as on the command line: area, solid-angle. Throws lumis::Error on a typo.
AreaSampling area_sampling_from_name(std::string_view name);
std::string_view area_sampling_name(AreaSampling s);

} // namespace lumis
