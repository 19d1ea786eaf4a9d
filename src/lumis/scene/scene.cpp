#include "lumis/scene/scene.h"

#include <fmt/format.h>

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

std::optional<SurfaceHit> Scene::intersect(const Ray& ray) const {
    const auto g = embree_.intersect(ray);
    if (!g) return std::nullopt;
    const Primitive& prim = primitives_[g->geometry_id];
    return SurfaceHit{g->t, ray.at(g->t), g->ng, prim.bsdf.get(), prim.light};
}

std::string Scene::describe() const {
    return fmt::format("{} shapes, {} lights, camera {}x{} fov {}", primitives_.size(),
                       lights_.size(), camera_.width(), camera_.height(), camera_.fov_degrees());
}

} // namespace lumis
