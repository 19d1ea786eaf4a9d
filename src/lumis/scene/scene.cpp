#include "lumis/scene/scene.h"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "lumis/math/error.h"

namespace lumis {

void Scene::attach(unsigned geometry_id, std::shared_ptr<const Bsdf> bsdf, const Light* light) {
    if (primitives_.size() <= geometry_id) primitives_.resize(geometry_id + 1);
    primitives_[geometry_id] = Primitive{std::move(bsdf), light};
}

void Scene::add_mesh(const TriangleMesh& mesh, std::shared_ptr<const Bsdf> bsdf) {
    attach(embree_.add_mesh(mesh), std::move(bsdf), nullptr);
}

void Scene::add_sphere(const Sphere& sphere, std::shared_ptr<const Bsdf> bsdf,
                       std::shared_ptr<const Light> light) {
    attach(embree_.add_sphere(sphere), std::move(bsdf), light.get());
    if (light) lights_.push_back(std::move(light));
}

std::optional<SurfaceHit> Scene::surface_hit(const Ray& ray,
                                             const std::optional<GeometryHit>& g) const {
    if (!g) return std::nullopt;
    const Primitive& prim = primitives_[g->geometry_id];
    return SurfaceHit{g->t, ray.at(g->t), g->ng, prim.bsdf.get(), prim.light};
}

std::optional<SurfaceHit> Scene::intersect(const Ray& ray) const {
    return surface_hit(ray, embree_.intersect(ray));
}

void Scene::intersect_batch(std::span<const Ray> rays, std::span<std::optional<SurfaceHit>> hits,
                            RayCoherence coherence) const {
    if (hits.size() != rays.size()) throw Error("intersect_batch: one hit slot per ray");
    // Geometry hits become surface hits a tile's worth at a time, through a stack buffer.
    std::array<std::optional<GeometryHit>, kRayStreamChunk> g;
    for (size_t start = 0; start < rays.size(); start += kRayStreamChunk) {
        const size_t n = std::min(kRayStreamChunk, rays.size() - start);
        embree_.intersect_batch(rays.subspan(start, n), std::span(g).first(n), coherence);
        for (size_t i = 0; i < n; ++i) hits[start + i] = surface_hit(rays[start + i], g[i]);
    }
}

std::string Scene::describe() const {
    return fmt::format("{} shapes, {} lights, camera {}x{} fov {}", primitives_.size(),
                       lights_.size(), camera_.width(), camera_.height(), camera_.fov_degrees());
}

} // namespace lumis
