#include "lumis/lights/image_environment.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/math/names.h"
#include "lumis/sampling/equal_area.h"
#include "lumis/sampling/warp.h"

namespace lumis {

namespace {

const NameTable<EnvLayout> kLayouts("environment layout", {{"latlong", EnvLayout::latlong},
                                                           {"equal-area", EnvLayout::equal_area},
                                                           {"equalarea", EnvLayout::equal_area}});

// The solid angle of texel row y of a lat-long map of height h, per texel of width 2π/w:
// ∫ sin θ dθ over the row, times Δφ.
float latlong_texel_solid_angle(int y, int w, int h) {
    const double t0 = kPi * double(y) / h, t1 = kPi * double(y + 1) / h;
    return float((std::cos(t0) - std::cos(t1)) * 2.0 * kPi / w);
}

float texel_solid_angle(EnvLayout layout, int y, int w, int h) {
    return layout == EnvLayout::latlong ? latlong_texel_solid_angle(y, w, h)
                                        : float(4.0 * kPi / (double(w) * h));
}

// The sampling weights of the texels: radiance (channel average) times solid angle, or for MIS
// compensation max(0, L − mean L) times solid angle, the mean taken over the sphere.
std::vector<float> sampling_weights(const Image& image, EnvLayout layout, EnvSampling sampling) {
    const int w = image.width(), h = image.height();
    std::vector<float> weight(size_t(w) * h);
    double mean = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            mean += double(image.at(x, y).average()) * texel_solid_angle(layout, y, w, h);
    mean /= 4.0 * kPi;
    bool any = false;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float l = image.at(x, y).average();
            if (sampling == EnvSampling::compensated) l = std::max(0.0f, float(l - mean));
            weight[size_t(y) * w + x] = l * texel_solid_angle(layout, y, w, h);
            any |= weight[size_t(y) * w + x] > 0;
        }
    // A map with nothing above its mean (a constant one) has nothing to compensate.
    if (sampling == EnvSampling::compensated && !any)
        return sampling_weights(image, layout, EnvSampling::image);
    return weight;
}

void check_map(const Image& image, EnvLayout layout, float scale) {
    if (image.empty()) throw Error("environment map: the image is empty");
    if (layout == EnvLayout::equal_area && image.width() != image.height())
        throw Error(fmt::format("environment map: an equal-area map must be square, got {}x{}",
                                image.width(), image.height()));
    if (!(scale >= 0) || !std::isfinite(scale))
        throw Error(fmt::format("environment map: scale must be finite and >= 0, got {}", scale));
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const Rgb c = image.at(x, y);
            for (int k = 0; k < 3; ++k)
                if (!(c[k] >= 0) || !std::isfinite(c[k]))
                    throw Error(fmt::format("environment map: texel ({}, {}) is {} {} {}; "
                                            "radiance must be finite and >= 0",
                                            x, y, c.r, c.g, c.b));
        }
}

// The map's transform must keep angles: a rotation, possibly with a mirror (pbrt scenes often
// write `Scale -1 1 1` before an environment) or a uniform scale, both of which leave solid
// angles as they are once directions are normalized. Anything else would make the pdf of a
// direction depend on where it points.
void check_rotation(const Transform& t) {
    const Vec3 x = t.vector({1, 0, 0}), y = t.vector({0, 1, 0}), z = t.vector({0, 0, 1});
    const float s = length(x);
    const Vec3 u = x / s, v = y / s, w = z / s;
    const float err = std::abs(length(v) - 1) + std::abs(length(w) - 1) + std::abs(dot(u, v)) +
                      std::abs(dot(v, w)) + std::abs(dot(u, w)) +
                      std::abs(std::abs(dot(cross(u, v), w)) - 1);
    if (!(s > 0) || !(err < 1e-4f))
        throw Error("environment map: its transform must be a rotation (a mirror or a uniform "
                    "scale are allowed)");
}

Rgb integrate(const Image& image, EnvLayout layout, float scale) {
    double r = 0, g = 0, b = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const double dw = texel_solid_angle(layout, y, image.width(), image.height());
            r += image.at(x, y).r * dw;
            g += image.at(x, y).g * dw;
            b += image.at(x, y).b * dw;
        }
    return Rgb(float(r), float(g), float(b)) * scale;
}

const Image& checked(const Image& image, EnvLayout layout, float scale) {
    check_map(image, layout, scale);
    return image;
}

} // namespace

EnvLayout env_layout_from_name(std::string_view name) { return kLayouts.parse(name); }

ImageEnvironment::ImageEnvironment(Image image, EnvLayout layout, const Transform& light_to_world,
                                   float scale, EnvSampling sampling)
    : image_(std::move(image)), layout_(layout), scale_(scale), sampling_(sampling),
      distribution_(sampling_weights(checked(image_, layout, scale), layout, sampling),
                    image_.width(), image_.height()),
      integral_(integrate(image_, layout, scale)) {
    check_rotation(light_to_world);
    // The rotation as the map's axes in the world, in float: a frame turns directions both ways
    // with three dot products, where the double 4×4 transform cost a third of a sample.
    frame_.s = normalize(light_to_world.vector({1, 0, 0}));
    frame_.t = normalize(light_to_world.vector({0, 1, 0}));
    frame_.n = normalize(light_to_world.vector({0, 0, 1}));
}

ImageEnvironment::Lookup ImageEnvironment::lookup(Vec3 d_world) const {
    const Vec3 d = normalize(frame_.to_local(d_world));
    if (layout_ == EnvLayout::equal_area) return {equal_area_sphere_to_square(d), 4 * kPi};
    // θ by atan2 rather than acos(z), which loses all precision near the poles.
    const float sin_theta = std::sqrt(d.x * d.x + d.y * d.y);
    const float theta = std::atan2(sin_theta, d.z);
    float phi = std::atan2(d.y, d.x);
    if (phi < 0) phi += 2 * kPi;
    return {{std::min(phi * kInv2Pi, 1.0f), std::min(theta * kInvPi, 1.0f)},
            2 * kPi * kPi * sin_theta};
}

Vec3 ImageEnvironment::direction_of(Vec2 uv) const {
    Vec3 d;
    if (layout_ == EnvLayout::equal_area) {
        d = equal_area_square_to_sphere(uv);
    } else {
        const float theta = kPi * uv.y, phi = 2 * kPi * uv.x;
        const float sin_theta = std::sin(theta);
        d = {sin_theta * std::cos(phi), sin_theta * std::sin(phi), std::cos(theta)};
    }
    return normalize(frame_.to_world(d));
}

const Rgb& ImageEnvironment::texel(Vec2 uv) const {
    const int x = std::clamp(int(uv.x * image_.width()), 0, image_.width() - 1);
    const int y = std::clamp(int(uv.y * image_.height()), 0, image_.height() - 1);
    return image_.at(x, y);
}

Rgb ImageEnvironment::radiance(Vec3 d) const { return texel(lookup(d).uv) * scale_; }

Spectrum ImageEnvironment::le_escaped(Vec3 d, const SampledWavelengths& lambda) const {
    return to_spectrum(radiance(d), lambda, ColorRole::illuminant);
}

float ImageEnvironment::image_pdf(const Lookup& l) const {
    return l.jacobian > 0 ? distribution_.pdf(l.uv) / l.jacobian : 0;
}

std::optional<LightSample> ImageEnvironment::sample_li(const Receiver& ref, Vec2 u,
                                                       const SampledWavelengths& lambda) const {
    LightSample ls;
    ls.infinite = true;
    // The pdf is taken of the direction, as pdf_li takes it, rather than of the point drawn:
    // the two differ only where rounding moves a point across a texel edge, and MIS needs the
    // sample's pdf to be exactly what pdf_li says of its direction.
    ls.wi = by_image() ? direction_of(distribution_.sample(u).p)
                       : sample_receiver_direction(sampling_, ref, u);
    // One lookup of the direction serves its radiance and, for the image modes, its pdf.
    const Lookup l = lookup(ls.wi);
    ls.pdf = by_image() ? image_pdf(l) : receiver_direction_pdf(sampling_, ref, ls.wi);
    ls.li = to_spectrum(texel(l.uv) * scale_, lambda, ColorRole::illuminant);
    if (!(ls.pdf > 0) || ls.li.is_black()) return std::nullopt;
    return ls;
}

float ImageEnvironment::pdf_li(const Receiver& ref, Vec3 wi) const {
    return by_image() ? image_pdf(lookup(wi)) : receiver_direction_pdf(sampling_, ref, wi);
}

void ImageEnvironment::preprocess(const Bounds3& b) { scene_radius_ = b.radius(); }

float ImageEnvironment::power() const {
    // What crosses a disk of the scene's radius: π r² ∫ L dω (pbrt-v4's ImageInfiniteLight::Phi).
    return kPi * sqr(scene_radius_) * integral_.average();
}

std::string ImageEnvironment::describe() const {
    return fmt::format("environment map {}x{} ({}, scale {}, sampling {})", image_.width(),
                       image_.height(), kLayouts.name(layout_), scale_,
                       env_sampling_name(sampling_));
}

} // namespace lumis
