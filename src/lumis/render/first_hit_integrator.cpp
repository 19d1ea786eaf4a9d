#include "lumis/render/first_hit_integrator.h"

#include "lumis/math/frame.h"

namespace lumis {

struct FirstHitIntegrator::FirstHitWorkspace : Integrator::Workspace {
    ScratchBuffer scratch;
    std::vector<Ray> rays;
    std::vector<std::optional<SurfaceHit>> hits;
};

std::unique_ptr<Integrator::Workspace> FirstHitIntegrator::make_workspace() const {
    return std::make_unique<FirstHitWorkspace>();
}

Spectrum FirstHitIntegrator::view(const Scene& scene, const std::optional<SurfaceHit>& hit,
                                  Sampler& sampler, ScratchBuffer& scratch) const {
    const float u_lobe = sampler.get1d();
    const Vec2 u = sampler.get2d();
    if (!hit) return {};
    switch (view_) {
    case FirstHitView::normals: {
        const Vec3 n = hit->si.ns;
        return Spectrum(0.5f * (n.x + 1), 0.5f * (n.y + 1), 0.5f * (n.z + 1));
    }
    case FirstHitView::depth:
        return Spectrum(hit->si.t); // camera rays have unit directions
    case FirstHitView::albedo: {
        scratch.reset();
        const ShadingPoint sp = scene.shade(*hit, SampledWavelengths::rgb(), scratch, true);
        if (!sp.bsdf) return {};
        const Frame frame(sp.ns);
        const auto s = sp.bsdf->sample(frame.to_local(hit->si.wo), u_lobe, u);
        if (!s || !(s->pdf > 0)) return {};
        return s->f * (abs_cos_theta(s->wi) / s->pdf);
    }
    }
    return {};
}

void FirstHitIntegrator::li_batch(const Scene& scene, std::span<const CameraSample> samples,
                                  uint32_t first_dimension, Sampler& sampler, Workspace& workspace,
                                  std::span<SampleValue> values, TraceContext& ctx) const {
    auto& ws = static_cast<FirstHitWorkspace&>(workspace);
    ws.rays.resize(samples.size());
    for (size_t k = 0; k < samples.size(); ++k) {
        ws.rays[k] = samples[k].ray;
        ctx.record(ws.rays[k], RayKind::camera);
    }
    ws.hits.resize(samples.size());
    scene.intersect_batch(ws.rays, ws.hits, RayCoherence::coherent);
    for (size_t k = 0; k < samples.size(); ++k) {
        sampler.start_pixel_sample(samples[k].pixel, samples[k].index, first_dimension);
        values[k] = {};
        values[k].value = view(scene, ws.hits[k], sampler, ws.scratch);
    }
}

SampleValue FirstHitIntegrator::li(const Scene& scene, const Ray& ray, Sampler& sampler,
                                   TraceContext& ctx) const {
    ctx.record(ray, RayKind::camera);
    ScratchBuffer scratch;
    SampleValue v;
    v.value = view(scene, scene.intersect(ray), sampler, scratch);
    return v;
}

std::string FirstHitIntegrator::describe() const {
    switch (view_) {
    case FirstHitView::normals:
        return "first-hit shading normals, (n + 1)/2";
    case FirstHitView::albedo:
        return "first-hit albedo";
    case FirstHitView::depth:
        return "first-hit distance from the camera";
    }
    return "";
}

} // namespace lumis
