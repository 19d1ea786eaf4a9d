#include "lumis/lights/diffuse_area_light.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/lights/sampling_fallback.h"
#include "lumis/math/error.h"

namespace lumis {

namespace {

// Every normal of the shape one direction: its bounds' cone of normals is a single ray.
bool is_flat_shape(const Shape* shape) {
    if (!shape) return false;
    const auto b = shape->bounds();
    return b && b->cos_theta == 1;
}

} // namespace

DiffuseAreaLight::DiffuseAreaLight(std::shared_ptr<const Shape> shape, Rgb radiance,
                                   AreaSampling sampling, bool two_sided, float scale,
                                   std::optional<SceneSpectrum> spectrum)
    : shape_(std::move(shape)), radiance_(radiance), spectrum_(std::move(spectrum)),
      sampling_(sampling), two_sided_(two_sided), scale_(scale),
      flat_(is_flat_shape(shape_.get())) {
    if (!shape_) throw Error("an area light needs a shape");
    check_radiance(radiance, "area light radiance");
    if (!(scale >= 0) || !std::isfinite(scale))
        throw Error(fmt::format("area light scale must be finite and >= 0, got {}", scale));
    // The shape's sample_projected is then its solid-angle pair (geometry/shape.h).
    if (sampling == AreaSampling::projected && !shape_->samples_projected())
        warn_sampling_fallback(shape_->kind(), sampling, AreaSampling::solid_angle);
}

Spectrum DiffuseAreaLight::le(Vec3, Vec3 n, Vec2, Vec3 w, const SampledWavelengths& lambda) const {
    if (!two_sided_ && dot(n, w) <= 0) return {};
    // Spectral mode out of line, so that RGB mode's le stays small enough to inline.
    if (lambda.spectral()) [[unlikely]]
        return spectral_le(lambda);
    return to_spectrum(radiance_, lambda, ColorRole::illuminant) * scale_;
}

Spectrum DiffuseAreaLight::spectral_le(const SampledWavelengths& lambda) const {
    return emitted(radiance_, spectrum_, lambda) * scale_;
}

std::optional<LightSample> DiffuseAreaLight::sample_li(const Receiver& ref, Vec2 u,
                                                       const SampledWavelengths& lambda) const {
    const auto s = sampling_ == AreaSampling::area          ? shape_->sample_by_area(ref, u)
                   : sampling_ == AreaSampling::solid_angle ? shape_->sample_solid_angle(ref, u)
                                                            : shape_->sample_projected(ref, u);
    if (!s || !(s->pdf > 0)) return std::nullopt;
    if (mask_ && mask_->masked(*s)) return std::nullopt;
    const Vec3 to = s->p - ref.p;
    const float d2 = length_squared(to);
    if (!(d2 > 0)) return std::nullopt;
    const Vec3 wi = to / std::sqrt(d2);
    const Spectrum li = le(s->p, s->n, {}, -wi, lambda);
    if (li.is_black()) return std::nullopt; // the back of a one-sided emitter
    LightSample ls;
    ls.wi = wi;
    ls.li = li;
    ls.pdf = s->pdf;
    ls.p = s->p;
    ls.p_error = s->p_error;
    ls.n = s->n;
    return ls;
}

float DiffuseAreaLight::pdf_li(const Receiver& ref, Vec3 wi) const {
    switch (sampling_) {
    case AreaSampling::area:
        return shape_->pdf_by_area(ref, wi);
    case AreaSampling::solid_angle:
        return shape_->pdf_solid_angle(ref, wi);
    case AreaSampling::projected:
        return shape_->pdf_projected(ref, wi);
    }
    return 0;
}

float DiffuseAreaLight::power() const {
    // Each point emits L over a hemisphere per emitting side: π L per unit area and side.
    return kPi * (two_sided_ ? 2.0f : 1.0f) * shape_->area() * scale_ * radiance_.average();
}

std::optional<LightBounds> DiffuseAreaLight::bounds() const {
    const auto s = shape_->bounds();
    if (!s) return std::nullopt;
    LightBounds b;
    b.box = s->box;
    b.phi = power();
    b.w = s->axis;
    b.cos_theta_o = s->cos_theta;
    b.cos_theta_e = 0; // cos(π/2): a diffuse emitter's hemisphere
    b.two_sided = two_sided_;
    return b;
}

std::string DiffuseAreaLight::describe() const {
    return fmt::format("diffuse area light ({}, L {} {} {}{}, by {})", shape_->describe(),
                       radiance_.r * scale_, radiance_.g * scale_, radiance_.b * scale_,
                       two_sided_ ? ", two-sided" : "", area_sampling_name(sampling_));
}

} // namespace lumis
