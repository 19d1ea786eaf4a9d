#include "lumis/render/direct_integrator.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/math/names.h"
#include "lumis/sampling/warp.h"

namespace lumis {

namespace {
const NameTable<Strategy> kStrategies("strategy", {{"uniform", Strategy::uniform},
                                                   {"cosine", Strategy::cosine},
                                                   {"bsdf", Strategy::bsdf},
                                                   {"light", Strategy::light},
                                                   {"mis", Strategy::mis}});
} // namespace

Strategy strategy_from_name(std::string_view name) { return kStrategies.parse(name); }

std::string_view strategy_name(Strategy s) { return kStrategies.name(s); }

std::vector<std::string> technique_channel_names() { return {"emitted", "light", "bsdf"}; }

// The shading point: position, the frame whose +z is the normal turned toward the viewer
// (surfaces are two-sided), the local wo, and the BSDF.
struct DirectIntegrator::Shading {
    Vec3 p;
    Vec3 n;
    Frame frame;
    Vec3 wo;
    const Bsdf* bsdf;
};

namespace {

// A ray leaving the surface at p, nudged off it along the normal on the side it leaves to.
Ray spawn_ray(Vec3 p, Vec3 n, Vec3 d) {
    const Vec3 offset = n * (dot(n, d) > 0 ? ray_epsilon(p) : -ray_epsilon(p));
    return Ray{p + offset, d};
}

// A shadow ray from the surface at p to the light point `target`. It is aimed from the nudged
// origin at the target itself (not along the original wi) and stops 0.01% short, so it can
// neither re-hit the surface it leaves nor the light it is testing.
Ray spawn_shadow_ray(Vec3 p, Vec3 n, Vec3 wi, float distance) {
    if (!std::isfinite(distance)) return spawn_ray(p, n, wi);
    const Vec3 target = p + wi * distance;
    const Ray start = spawn_ray(p, n, wi);
    return Ray{start.o, target - start.o, 0.0f, 1.0f - 1e-4f};
}

} // namespace

DirectIntegrator::DirectIntegrator(DirectOptions options) : opt_(options) {
    if (opt_.light_samples < 0 || opt_.bsdf_samples < 0)
        throw Error("sample counts per technique must be >= 0");
    const bool uses_light = opt_.strategy == Strategy::light || opt_.strategy == Strategy::mis;
    const bool uses_dirs = opt_.strategy != Strategy::light;
    if (uses_light && opt_.light_samples == 0 && opt_.strategy == Strategy::light)
        throw Error("--strategy light needs --light-samples >= 1");
    if (uses_dirs && opt_.bsdf_samples == 0 && opt_.strategy != Strategy::mis)
        throw Error(
            fmt::format("--strategy {} needs --bsdf-samples >= 1", strategy_name(opt_.strategy)));
    if (opt_.strategy == Strategy::mis && opt_.light_samples + opt_.bsdf_samples == 0)
        throw Error("--strategy mis needs at least one light or BSDF sample");
}

std::string DirectIntegrator::describe() const {
    return fmt::format("direct lighting, strategy {}, heuristic {}, {} light + {} bsdf samples",
                       strategy_name(opt_.strategy), mis::heuristic_name(opt_.heuristic),
                       opt_.light_samples, opt_.bsdf_samples);
}

SampleValue DirectIntegrator::li(const Scene& scene, const Ray& camera_ray, Sampler& sampler,
                                 TraceContext& ctx) const {
    ctx.record(camera_ray, RayKind::camera);
    Pending pending;
    SampleValue v = shade(scene, camera_ray, scene.intersect(camera_ray), sampler, pending, 0);
    resolve(scene, pending, std::span(&v, 1), ctx);
    return v;
}

void DirectIntegrator::resolve(const Scene& scene, Pending& pending, std::span<SampleValue> samples,
                               TraceContext& ctx) const {
    pending.shadows.resolve(scene, samples, ctx);
    resolve_bsdf_rays(scene, pending, samples, ctx);
}

SampleValue DirectIntegrator::shade(const Scene& scene, const Ray& camera_ray,
                                    const std::optional<SurfaceHit>& hit, Sampler& sampler,
                                    Pending& pending, uint32_t sample) const {
    SampleValue out;
    if (!hit) return out;

    const Vec3 wo_world = -camera_ray.d;
    if (hit->light) out.add(kEmitted, hit->light->le(hit->p, hit->ng, wo_world));

    if (hit->bsdf) {
        const Vec3 n = dot(hit->ng, wo_world) >= 0 ? hit->ng : -hit->ng;
        const Frame frame(n);
        const Shading sh{hit->p, n, frame, frame.to_local(wo_world), hit->bsdf};
        if (opt_.strategy == Strategy::light || opt_.strategy == Strategy::mis)
            sample_lights(scene, sh, sampler, pending.shadows, sample);
        if (opt_.strategy != Strategy::light)
            sample_directions(sh, sampler, pending.bsdf_rays, sample);
    }
    return out;
}

float DirectIntegrator::light_pdf(const Scene& scene, const Receiver& r, const Light& light,
                                  Vec3 wi) const {
    // Uniform light selection: each of the K lights is chosen with probability 1/K.
    return light.pdf_li(r, wi) / float(scene.lights().size());
}

void DirectIntegrator::sample_lights(const Scene& scene, const Shading& sh, Sampler& sampler,
                                     ShadowBatch& shadows, uint32_t sample) const {
    const auto& lights = scene.lights();
    const int n = opt_.light_samples;
    for (int i = 0; i < n; ++i) {
        const float u_select = sampler.get1d();
        const Vec2 u = sampler.get2d();
        if (lights.empty()) continue;
        const size_t k = std::min(size_t(u_select * lights.size()), lights.size() - 1);
        const Light& light = *lights[k];
        const auto ls = light.sample_li({sh.p, sh.n}, u);
        if (!ls || ls->pdf <= 0 || ls->li.is_black()) continue;
        const Vec3 wi = sh.frame.to_local(ls->wi);
        // MIS weighs the sample by the BSDF technique's pdf too (a delta light has no rival).
        const bool weighted = opt_.strategy == Strategy::mis && !ls->delta && opt_.bsdf_samples > 0;
        const BsdfEval fp =
            weighted ? sh.bsdf->eval_pdf(sh.wo, wi) : BsdfEval{sh.bsdf->eval(sh.wo, wi), 0.0f};
        if (fp.f.is_black()) continue;

        const float p_light = ls->pdf / float(lights.size());
        const float w =
            weighted ? mis::weight(opt_.heuristic, n * p_light, opt_.bsdf_samples * fp.pdf) : 1.0f;
        // The term counts if the shadow ray reaches the light: the batch decides.
        shadows.add({spawn_shadow_ray(sh.p, sh.n, ls->wi, ls->distance),
                     fp.f * ls->li * (w * abs_cos_theta(wi) / (float(n) * p_light)), sample,
                     kLightTechnique, uint32_t(k)});
    }
}

void DirectIntegrator::sample_directions(const Shading& sh, Sampler& sampler,
                                         std::vector<BsdfRay>& rays, uint32_t sample) const {
    const int m = opt_.bsdf_samples;
    for (int j = 0; j < m; ++j) {
        const float u_lobe = sampler.get1d();
        const Vec2 u = sampler.get2d();
        // Draw wi and its pdf by the strategy's technique; f is the BSDF's value there.
        Vec3 wi;
        float pdf = 0;
        Spectrum f;
        if (opt_.strategy == Strategy::uniform || opt_.strategy == Strategy::cosine) {
            const bool uniform = opt_.strategy == Strategy::uniform;
            wi = uniform ? sample_uniform_hemisphere(u) : sample_cosine_hemisphere(u);
            pdf = uniform ? uniform_hemisphere_pdf() : cosine_hemisphere_pdf(cos_theta(wi));
            f = sh.bsdf->eval(sh.wo, wi);
        } else {
            const auto bs = sh.bsdf->sample(sh.wo, u_lobe, u);
            if (!bs) continue;
            wi = bs->wi;
            pdf = bs->pdf;
            f = bs->f;
        }
        if (pdf <= 0 || f.is_black()) continue;
        // What the ray finds decides the rest of the term: resolve_bsdf_rays.
        rays.push_back({spawn_ray(sh.p, sh.n, sh.frame.to_world(wi)),
                        f * (abs_cos_theta(wi) / (float(m) * pdf)),
                        float(m) * pdf,
                        {sh.p, sh.n},
                        sample});
    }
}

void DirectIntegrator::resolve_bsdf_rays(const Scene& scene, Pending& pending,
                                         std::span<SampleValue> samples, TraceContext& ctx) const {
    const std::vector<BsdfRay>& pend = pending.bsdf_rays;
    pending.rays.resize(pend.size());
    for (size_t k = 0; k < pend.size(); ++k) {
        pending.rays[k] = pend[k].ray;
        ctx.record(pend[k].ray, RayKind::bsdf);
    }
    pending.hits.resize(pend.size());
    scene.intersect_batch(pending.rays, pending.hits, RayCoherence::incoherent);

    for (size_t k = 0; k < pend.size(); ++k) {
        const BsdfRay& b = pend[k];
        const auto& hit = pending.hits[k];
        if (b.sample >= samples.size()) throw Error("BSDF ray for a sample outside the batch");
        if (!hit || !hit->light) continue;
        // The BSDF sample counts emission where it hits a light, weighed against the light
        // technique's density toward that light: w_b = weight(h, n_b p_b, n_l p_l).
        const Spectrum le = hit->light->le(hit->p, hit->ng, -b.ray.d);
        if (le.is_black()) continue;
        float w = 1.0f;
        if (opt_.strategy == Strategy::mis && opt_.light_samples > 0)
            w = mis::weight(opt_.heuristic, b.q_bsdf,
                            opt_.light_samples *
                                light_pdf(scene, b.receiver, *hit->light, b.ray.d));
        samples[b.sample].add(kBsdfTechnique, le * b.throughput * w);
    }
    pending.bsdf_rays.clear();
}

} // namespace lumis
