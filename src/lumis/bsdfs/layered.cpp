#include "lumis/bsdfs/layered.h"

#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/fresnel.h"
#include "lumis/bsdfs/henyey_greenstein.h"
#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/error.h"
#include "lumis/math/wavelengths.h"
#include "lumis/sampling/mis.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

uint64_t hash_direction(Vec3 w) {
    return hash_values(std::bit_cast<uint32_t>(w.x), std::bit_cast<uint32_t>(w.y),
                       std::bit_cast<uint32_t>(w.z));
}

Vec2 next_vec2(Pcg32& rng) {
    const float x = rng.next_float();
    return {x, rng.next_float()};
}

// Transmittance of the slab's medium (σt = 1) over a height difference dz along w.
float transmittance(float dz, Vec3 w) {
    if (std::abs(dz) <= std::numeric_limits<float>::min()) return 1.0f;
    return std::exp(-std::abs(dz / w.z));
}

float power_heuristic(float p_self, float p_other) {
    return mis::weight(mis::Heuristic::power, p_self, p_other);
}

// The walk needs the coat's reflection alone (inside the slab, bouncing back down) and its
// transmission alone (entering or leaving), as pbrt-v4 samples them with BxDFReflTransFlags.
// DielectricBsdf::sample chooses reflection when u_lobe < F (dielectric.h), so u_lobe = 0
// always reflects and u_lobe just below 1 always refracts (except at total internal reflection,
// F = 1, where there is nothing to refract). Restricted to one lobe, the density is the full one
// divided by the probability F or 1 − F of choosing that lobe; f does not change.
enum class Lobe { reflection, transmission };

// F(wo·m) for reflection, 1 − F(wo·m) for transmission, m the half vector of (wo, wi):
// the probability with which the coat's sample() chose wi's lobe.
float lobe_probability(const DielectricBsdf& coat, Vec3 wo, Vec3 wi) {
    const bool reflection = wo.z * wi.z > 0;
    float cos_om = wo.z;
    if (!coat.distribution().effectively_smooth()) {
        const Vec3 h = reflection ? wo + wi : wi * coat.relative_eta(wo) + wo;
        cos_om = dot(wo, normalize(h));
        if (h.z < 0) cos_om = -cos_om; // the half vector taken in the upper hemisphere
    }
    const float fr = fresnel_dielectric(cos_om, coat.eta());
    return reflection ? fr : 1.0f - fr;
}

std::optional<BsdfSample> sample_lobe(const DielectricBsdf& coat, Vec3 wo, Lobe lobe, Vec2 u) {
    const float u_lobe = lobe == Lobe::reflection ? 0.0f : kOneMinusEpsilon;
    auto s = coat.sample(wo, u_lobe, u);
    if (!s || (lobe == Lobe::reflection) != (s->wi.z * wo.z > 0) || s->wi.z == 0) return {};
    const float p = lobe_probability(coat, wo, s->wi);
    if (!(p > 0) || s->f.is_black()) return {};
    s->pdf /= p;
    return s;
}

float pdf_lobe(const DielectricBsdf& coat, Vec3 wo, Vec3 wi) {
    const float pdf = coat.pdf(wo, wi);
    if (pdf == 0) return 0;
    const float p = lobe_probability(coat, wo, wi);
    return p > 0 ? pdf / p : 0.0f;
}

// Transmission through the coat sampled from the OUTSIDE direction w into the slab, with the f
// of light going the other way (from inside out to w): the adjoint f, η'² times the radiance f
// (dielectric.h's η² rule). pbrt-v4 samples it with TransportMode::Importance.
std::optional<BsdfSample> sample_adjoint_transmission(const DielectricBsdf& coat, Vec3 w, Vec2 u) {
    auto s = sample_lobe(coat, w, Lobe::transmission, u);
    if (s) s->f *= s->eta * s->eta;
    return s;
}

std::optional<BsdfSample> valid(std::optional<BsdfSample> s) {
    if (!s || s->f.is_black() || !(s->pdf > 0) || s->wi.z == 0) return {};
    return s;
}

} // namespace

LayeredExitWeight layered_exit_weight_from_name(const std::string& name) {
    if (name == "consistent") return LayeredExitWeight::consistent;
    if (name == "pbrt-v4") return LayeredExitWeight::pbrt_v4;
    throw Error("unknown layered exit weight '" + name + "' (expected consistent or pbrt-v4)");
}

template <typename Bottom>
float LayeredBsdf<Bottom>::exit_connection_pdf(Vec3 wi, Vec3 w) const {
    return params_.exit_weight == LayeredExitWeight::consistent ? pdf_lobe(top_, wi, -w)
                                                                : pdf_lobe(top_, -w, wi);
}

template <typename Bottom>
LayeredBsdf<Bottom>::LayeredBsdf(const DielectricBsdf& top, const Bottom& bottom,
                                 const LayerParams& params)
    : top_(top), bottom_(bottom), params_(params) {
    const LayerParams& p = params;
    const Spectrum a = p.albedo;
    if (!std::isfinite(p.thickness) || p.thickness < 0 || p.n_samples < 1 || p.max_depth < 0 ||
        !(std::abs(p.g) < 1) || !a.is_finite() || std::min({a.r, a.g, a.b}) < 0 ||
        a.max_component() > 1)
        throw Error(fmt::format("layered BSDF: needs thickness ≥ 0, albedo in [0, 1], |g| < 1, "
                                "nsamples ≥ 1, maxdepth ≥ 0; got thickness {}, albedo ({}, {}, "
                                "{}), g {}, nsamples {}, maxdepth {}",
                                p.thickness, a.r, a.g, a.b, p.g, p.n_samples, p.max_depth));
    // pbrt-v4 keeps the slab from being exactly 0 thick: z = 0 and z = thickness must differ.
    params_.thickness = std::max(p.thickness, std::numeric_limits<float>::min());
}

template <typename Bottom>
uint8_t LayeredBsdf<Bottom>::flags() const {
    const uint8_t b = bottom_.flags();
    uint8_t f = kBsdfReflection | (top_specular() ? kBsdfSpecular : kBsdfGlossy);
    if ((b & kBsdfDiffuse) || !params_.albedo.is_black()) f |= kBsdfDiffuse;
    if (b & kBsdfGlossy) f |= kBsdfGlossy;
    return f | (top_.flags() & kBsdfDispersive); // a coat of η(λ_0) (at_wavelengths)
}

template <typename Bottom>
Spectrum LayeredBsdf<Bottom>::eval(Vec3 wo, Vec3 wi) const {
    // Two-sided: mirror the configuration so that wo is above.
    if (wo.z < 0) {
        wo = -wo;
        wi = -wi;
    }
    if (!(wo.z > 0) || !(wi.z > 0)) return {}; // the base is opaque: no transmission
    Pcg32 rng(hash_direction(wo), hash_direction(wi));
    Spectrum f = top_.eval(wo, wi) * float(params_.n_samples); // the coat's own reflection
    for (int s = 0; s < params_.n_samples; ++s) f += eval_walk(wo, wi, rng);
    return f / float(params_.n_samples);
}

// One walk of PBRT 4th ed., sec. 14.3.2. The exit is the coat (z = thickness), from where the
// walk is connected to wi; the bottom is the other interface, where next-event estimation
// happens. β is the walk's throughput, Π f·|cos|/pdf and Tr.
template <typename Bottom>
Spectrum LayeredBsdf<Bottom>::eval_walk(Vec3 wo, Vec3 wi, Pcg32& rng) const {
    const float thickness = params_.thickness;
    const auto wos = valid(sample_lobe(top_, wo, Lobe::transmission, next_vec2(rng)));
    if (!wos) return {};
    // The connection to wi, sampled once per walk from wi's side: wis->wi points down.
    const auto wis = valid(sample_adjoint_transmission(top_, wi, next_vec2(rng)));
    if (!wis) return {};
    const Spectrum connect = wis->f / wis->pdf;
    Spectrum f;
    Spectrum beta = wos->f * std::abs(wos->wi.z) / wos->pdf;
    float z = thickness;
    Vec3 w = wos->wi;
    const bool medium = !params_.albedo.is_black();
    for (int depth = 0; depth < params_.max_depth; ++depth) {
        // Russian roulette once the walk carries little (the same rule as pbrt-v4).
        if (depth > 3 && beta.max_component() < 0.25f) {
            const float q = std::max(0.0f, 1.0f - beta.max_component());
            if (rng.next_float() < q) break;
            beta = beta / (1.0f - q);
        }
        if (!medium) {
            z = (z == thickness) ? 0.0f : thickness;
            beta *= transmittance(thickness, w);
        } else {
            // A free flight drawn from Tr (σt = 1): either a scattering inside, or the far
            // interface reached with probability Tr (which cancels Tr in β).
            const float dz = -std::log(1.0f - rng.next_float()) * std::abs(w.z);
            const float zp = w.z > 0 ? z + dz : z - dz;
            if (0 < zp && zp < thickness) {
                // Next-event estimation through the coat along wis, MIS against the phase
                // function sampling the same direction.
                const Vec3 up = -wis->wi;
                const float phase_up = henyey_greenstein(dot(w, up), params_.g);
                const float wt = top_specular() ? 1.0f : power_heuristic(wis->pdf, phase_up);
                f += beta * params_.albedo * connect *
                     (phase_up * wt * transmittance(zp - thickness, wis->wi));
                // Scatter: HG is sampled exactly, so β only takes the albedo.
                const Vec3 w_new = sample_henyey_greenstein(w, params_.g, next_vec2(rng));
                if (w_new.z == 0) break;
                const float p_phase = henyey_greenstein(dot(w, w_new), params_.g);
                beta *= params_.albedo;
                w = w_new;
                z = zp;
                if (w.z > 0 && !top_specular()) {
                    // The new direction may leave through the coat toward wi: MIS against wis.
                    const Spectrum f_exit = top_.eval(-w, wi);
                    if (!f_exit.is_black()) {
                        const float wt = power_heuristic(p_phase, exit_connection_pdf(wi, w));
                        f += beta * f_exit * (transmittance(zp - thickness, w) * wt);
                    }
                }
                continue;
            }
            z = std::clamp(zp, 0.0f, thickness);
        }
        if (z == thickness) {
            // At the coat from inside: reflect back down (leaving is what wis accounts for).
            const auto r = valid(sample_lobe(top_, -w, Lobe::reflection, next_vec2(rng)));
            if (!r) break;
            beta *= r->f * std::abs(r->wi.z) / r->pdf;
            w = r->wi;
            continue;
        }
        // At the base: next-event estimation along wis, then the base's own sample, each
        // MIS-weighted against the other technique for the same direction.
        if (!bottom_specular()) {
            const float wt =
                top_specular() ? 1.0f : power_heuristic(wis->pdf, bottom_.pdf(-w, -wis->wi));
            f += beta * bottom_.eval(-w, -wis->wi) * connect *
                 (std::abs(wis->wi.z) * wt * transmittance(thickness, wis->wi));
        }
        const auto b = valid(bottom_.sample(-w, rng.next_float(), next_vec2(rng)));
        if (!b) break;
        beta *= b->f * std::abs(b->wi.z) / b->pdf;
        w = b->wi;
        if (!top_specular()) {
            const Spectrum f_exit = top_.eval(-w, wi);
            if (!f_exit.is_black()) {
                const float wt =
                    bottom_specular() ? 1.0f : power_heuristic(b->pdf, exit_connection_pdf(wi, w));
                f += beta * f_exit * (transmittance(thickness, w) * wt);
            }
        }
    }
    return f;
}

template <typename Bottom>
std::optional<BsdfSample> LayeredBsdf<Bottom>::sample(Vec3 wo, float u_lobe, Vec2 u) const {
    const bool flip = wo.z < 0;
    if (flip) wo = -wo;
    if (!(wo.z > 0)) return {};
    auto bs = valid(top_.sample(wo, u_lobe, u));
    if (!bs) return {};
    bs->pdf_is_proportional = true;
    if (bs->wi.z > 0) { // reflected by the coat: the walk is this one event
        if (flip) bs->wi = -bs->wi;
        return bs;
    }
    Pcg32 rng(hash_direction(wo),
              hash_values(std::bit_cast<uint32_t>(u_lobe), std::bit_cast<uint32_t>(u.x),
                          std::bit_cast<uint32_t>(u.y)));
    const float thickness = params_.thickness;
    const bool medium = !params_.albedo.is_black();
    // f and pdf are the walk's products; f excludes the last event's cosine (bsdf.h: eval has
    // none), so f·|cos θi|/pdf is the walk's weight.
    Spectrum f = bs->f * std::abs(bs->wi.z);
    float pdf = bs->pdf;
    bool specular_path = bs->specular();
    Vec3 w = bs->wi;
    float z = thickness;
    for (int depth = 0; depth < params_.max_depth; ++depth) {
        // A long walk's product of densities underflows (HG's are < 1 in forward scattering
        // tails); only f/pdf means anything, so rescale both before it does.
        if (pdf < 1e-20f) {
            f = f / pdf;
            pdf = 1;
        }
        const float rr_beta = f.max_component() / pdf;
        if (depth > 3 && rr_beta < 0.25f) {
            const float q = std::max(0.0f, 1.0f - rr_beta);
            if (rng.next_float() < q) return {};
            pdf *= 1.0f - q;
        }
        if (medium) {
            const float dz = -std::log(1.0f - rng.next_float()) * std::abs(w.z);
            const float zp = w.z > 0 ? z + dz : z - dz;
            if (zp == z) return {};
            if (0 < zp && zp < thickness) {
                const Vec3 w_new = sample_henyey_greenstein(w, params_.g, next_vec2(rng));
                const float p = henyey_greenstein(dot(w, w_new), params_.g);
                if (w_new.z == 0 || !(p > 0)) return {};
                f *= params_.albedo * p;
                pdf *= p;
                specular_path = false;
                w = w_new;
                z = zp;
                continue;
            }
            z = std::clamp(zp, 0.0f, thickness);
        } else {
            z = (z == thickness) ? 0.0f : thickness;
            f *= transmittance(thickness, w);
        }
        const auto s = valid(z == 0 ? bottom_.sample(-w, rng.next_float(), next_vec2(rng))
                                    : top_.sample(-w, rng.next_float(), next_vec2(rng)));
        if (!s) return {};
        f *= s->f;
        pdf *= s->pdf;
        specular_path = specular_path && s->specular();
        w = s->wi;
        if (is_transmission(s->flags)) { // out through the coat
            const uint8_t kind = specular_path ? kBsdfSpecular : kBsdfGlossy;
            return BsdfSample{flip ? -w : w, f, pdf, uint8_t(kBsdfReflection | kind), 1.0f, true};
        }
        f *= std::abs(w.z);
    }
    return {};
}

template <typename Bottom>
float LayeredBsdf<Bottom>::pdf(Vec3 wo, Vec3 wi) const {
    if (wo.z < 0) {
        wo = -wo;
        wi = -wi;
    }
    float sum = 0;
    if (wo.z > 0 && wi.z > 0) {
        Pcg32 rng(hash_direction(wi), hash_direction(wo));
        sum = float(params_.n_samples) * pdf_lobe(top_, wo, wi);
        for (int s = 0; s < params_.n_samples; ++s) sum += pdf_trt(wo, wi, rng);
    }
    // pbrt-v4's mixture with the uniform density (PBRT 4th ed., sec. 14.3.3).
    return 0.1f * kInv4Pi + 0.9f * sum / float(params_.n_samples);
}

// One estimate of the density of transmission–reflection–transmission (PBRT 4th ed., eq.
// 14.38): a direction into the slab sampled from each of wo and wi; the base's density between
// them, or, with a rough coat, the MIS combination of that and of the coat's density toward wi
// after a sampled reflection at the base.
template <typename Bottom>
float LayeredBsdf<Bottom>::pdf_trt(Vec3 wo, Vec3 wi, Pcg32& rng) const {
    const auto wos = valid(sample_lobe(top_, wo, Lobe::transmission, next_vec2(rng)));
    const auto wis = valid(sample_adjoint_transmission(top_, wi, next_vec2(rng)));
    if (!wos || !wis) return 0;
    if (top_specular()) return bottom_.pdf(-wos->wi, -wis->wi);
    const auto rs = valid(bottom_.sample(-wos->wi, rng.next_float(), next_vec2(rng)));
    if (!rs) return 0;
    if (bottom_specular()) return top_.pdf(-rs->wi, wi);
    const float p_base = bottom_.pdf(-wos->wi, -wis->wi);
    const float p_coat = top_.pdf(-rs->wi, wi);
    return power_heuristic(wis->pdf, p_base) * p_base + power_heuristic(rs->pdf, p_coat) * p_coat;
}

template <typename Bottom>
std::string LayeredBsdf<Bottom>::describe() const {
    const LayerParams& p = params_;
    return fmt::format("layered(top {}, bottom {}, thickness {}, albedo {} {} {}, g {}, "
                       "maxdepth {}, nsamples {}, exit weight {})",
                       top_.describe(), bottom_.describe(), p.thickness, p.albedo.r, p.albedo.g,
                       p.albedo.b, p.g, p.max_depth, p.n_samples,
                       p.exit_weight == LayeredExitWeight::consistent ? "consistent" : "pbrt-v4");
}

template <typename Bottom>
const Bsdf* LayeredBsdf<Bottom>::at_wavelengths(const SampledWavelengths& lambda,
                                                ScratchBuffer& scratch) const {
    // The base and the slab's albedo carry colours; a coat whose η is a spectrum becomes the
    // coat of η(λ_0), flagged dispersive, so the path goes on with λ_0 alone (pbrt-v4's coated
    // materials terminate the secondary wavelengths for a non-constant η).
    LayerParams p = params_;
    p.albedo = lift_rgb_lanes(p.albedo, lambda, ColorRole::reflectance);
    const auto* bottom = static_cast<const Bottom*>(bottom_.at_wavelengths(lambda, scratch));
    const auto* top = static_cast<const DielectricBsdf*>(top_.at_wavelengths(lambda, scratch));
    if constexpr (std::is_same_v<Bottom, ConductorBsdf>) {
        // A conductor base's η and k are relative to the coat, divided by the η the coat was
        // built with: relative to the coat of η(λ_0) they are that much larger.
        if (top != &top_) {
            const float s = top_.eta() / top->eta();
            bottom = scratch.make<ConductorBsdf>(bottom->distribution(), bottom->eta() * s,
                                                 bottom->k() * s);
        }
    }
    return scratch.make<LayeredBsdf>(*top, *bottom, p);
}

template class LayeredBsdf<Lambert>;
template class LayeredBsdf<ConductorBsdf>;

} // namespace lumis
