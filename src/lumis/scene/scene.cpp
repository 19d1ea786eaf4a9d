#include "lumis/scene/scene.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "lumis/geometry/rectangle.h"
#include "lumis/geometry/triangle.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/materials/bsdf_material.h"
#include "lumis/math/error.h"

namespace lumis {

namespace {
std::shared_ptr<const Material> material_of(std::shared_ptr<const Bsdf> bsdf) {
    return bsdf ? std::make_shared<BsdfMaterial>(std::move(bsdf)) : nullptr;
}
} // namespace

Scene::Scene(const Camera& camera)
    : render_from_world_(Transform::translate(-camera.position())),
      world_from_render_(render_from_world_.inverse()),
      camera_(camera.transformed(render_from_world_)) {}

void Scene::attach(std::vector<Geometry>& into, unsigned geometry_id, Geometry g) {
    if (into.size() <= geometry_id) into.resize(geometry_id + 1);
    into[geometry_id] = std::move(g);
}

uint32_t Scene::add_emitter(std::shared_ptr<const Shape> shape, const AreaEmission& e, float share,
                            std::shared_ptr<const EmissionMask> mask) {
    uniform_share_.push_back(share);
    auto light = std::make_shared<DiffuseAreaLight>(std::move(shape), e.radiance, e.sampling,
                                                    e.two_sided, e.scale, e.spectrum);
    light->set_emission_mask(std::move(mask));
    lights_.push_back(std::move(light));
    return uint32_t(lights_.size() - 1);
}

void Scene::add_mesh(const TriangleMesh& mesh, std::shared_ptr<const Material> material,
                     const Transform& world_from_object,
                     const std::optional<AreaEmission>& emission,
                     std::shared_ptr<const FloatTexture> alpha) {
    if (committed_) throw Error("scene: shapes must be added before commit()");
    mesh.validate();
    auto transformed =
        std::make_shared<TriangleMesh>(mesh.transformed(render_from_world_ * world_from_object));
    transformed->compute_face_normals();
    std::shared_ptr<const TriangleMesh> m = std::move(transformed);
    for (const Vec3& p : m->positions) bounds_.expand(p);
    Geometry g{m, nullptr, nullptr, nullptr, std::move(material), kNoLight, false};
    if (const auto rectangle = emission && emission->rectangle ? as_rectangle(*m) : std::nullopt) {
        // A rectangle is one light, sampled as a whole (geometry/rectangle.h): both triangles
        // emit through it.
        g.first_light =
            add_emitter(std::make_shared<Rectangle>(*rectangle), *emission, 1,
                        alpha ? std::make_shared<EmitterAlphaMask>(m, 0, 2, alpha) : nullptr);
        g.one_light = true;
    } else if (emission) {
        // One light per triangle, in primitive order: triangle i is light first_light + i;
        // uniform selection picks the mesh like any emitter, then a triangle by its area.
        double mesh_area = 0;
        for (uint32_t i = 0; i < m->triangle_count(); ++i) mesh_area += m->triangle_area(i);
        for (uint32_t i = 0; i < m->triangle_count(); ++i) {
            const float share = mesh_area > 0 ? float(m->triangle_area(i) / mesh_area)
                                              : 1.0f / float(m->triangle_count());
            const uint32_t index =
                add_emitter(std::make_shared<Triangle>(m, i), *emission, share,
                            alpha ? std::make_shared<EmitterAlphaMask>(m, i, 1, alpha) : nullptr);
            if (i == 0) g.first_light = index;
        }
    }
    const HitFilter* filter = nullptr;
    if (alpha)
        filter = alpha_tests_.emplace_back(std::make_unique<AlphaTest>(m, nullptr, alpha)).get();
    attach(geometries_, embree_.add_mesh(*m, filter), std::move(g));
}

void Scene::add_sphere(const Sphere& sphere, std::shared_ptr<const Material> material,
                       const std::optional<AreaEmission>& emission,
                       std::shared_ptr<const FloatTexture> alpha) {
    if (committed_) throw Error("scene: shapes must be added before commit()");
    auto s = std::make_shared<const Sphere>(to_render(sphere.center), sphere.radius,
                                            sphere.reverse_orientation);
    bounds_.expand(s->center - Vec3(s->radius, s->radius, s->radius));
    bounds_.expand(s->center + Vec3(s->radius, s->radius, s->radius));
    Geometry g{nullptr, s, nullptr, nullptr, std::move(material), kNoLight, false};
    if (emission)
        g.first_light = add_emitter(s, *emission, 1,
                                    alpha ? std::make_shared<EmitterAlphaMask>(s, alpha) : nullptr);
    const HitFilter* filter = nullptr;
    if (alpha)
        filter = alpha_tests_.emplace_back(std::make_unique<AlphaTest>(nullptr, s, alpha)).get();
    attach(geometries_, embree_.add_sphere(*s, filter), std::move(g));
}

void Scene::add_disk(const Disk& disk, std::shared_ptr<const Material> material,
                     const std::optional<AreaEmission>& emission) {
    if (committed_) throw Error("scene: shapes must be added before commit()");
    auto d = std::make_shared<const Disk>(to_render(disk.center()), disk.normal(), disk.x_axis(),
                                          disk.radius(), disk.inner_radius());
    const auto b = d->bounds()->box;
    bounds_.expand(b.lo);
    bounds_.expand(b.hi);
    Geometry g{nullptr, nullptr, d, nullptr, std::move(material), kNoLight, false};
    if (emission) g.first_light = add_emitter(d, *emission);
    attach(geometries_, embree_.add_disk(*d), std::move(g));
}

void Scene::add_patches(const BilinearPatchMesh& mesh, std::shared_ptr<const Material> material,
                        const Transform& world_from_object,
                        const std::optional<AreaEmission>& emission,
                        std::shared_ptr<const FloatTexture> alpha) {
    if (committed_) throw Error("scene: shapes must be added before commit()");
    mesh.validate();
    auto m = std::make_shared<const BilinearPatchMesh>(
        mesh.transformed(render_from_world_ * world_from_object));
    for (const Vec3& p : m->positions) bounds_.expand(p);
    Geometry g{nullptr, nullptr, nullptr, m, std::move(material), kNoLight, false};
    if (emission) {
        // One light per patch, in primitive order, chosen within the mesh by area (as triangles).
        std::vector<std::shared_ptr<const BilinearPatch>> patches;
        double mesh_area = 0;
        for (uint32_t i = 0; i < m->patch_count(); ++i) {
            patches.push_back(std::make_shared<const BilinearPatch>(m, i));
            mesh_area += patches.back()->area();
        }
        for (uint32_t i = 0; i < m->patch_count(); ++i) {
            const float share = mesh_area > 0 ? float(patches[i]->area() / mesh_area)
                                              : 1.0f / float(m->patch_count());
            const uint32_t index =
                add_emitter(patches[i], *emission, share,
                            alpha ? std::make_shared<EmitterAlphaMask>(m, i, alpha) : nullptr);
            if (i == 0) g.first_light = index;
        }
    }
    const HitFilter* filter = nullptr;
    if (alpha) filter = alpha_tests_.emplace_back(std::make_unique<AlphaTest>(m, alpha)).get();
    attach(geometries_, embree_.add_patches(m, filter), std::move(g));
}

uint32_t Scene::add_object() {
    if (committed_) throw Error("scene: objects must be added before commit()");
    objects_.push_back({embree_.add_object(), {}, {}});
    return uint32_t(objects_.size() - 1);
}

Scene::Object& Scene::object(uint32_t object) {
    if (committed_) throw Error("scene: shapes must be added before commit()");
    if (object >= objects_.size())
        throw Error(fmt::format("scene: object {} does not exist", object));
    return objects_[object];
}

void Scene::add_object_mesh(uint32_t object_id, const TriangleMesh& mesh,
                            std::shared_ptr<const Material> material,
                            const Transform& object_from_mesh,
                            std::shared_ptr<const FloatTexture> alpha) {
    Object& o = object(object_id);
    mesh.validate();
    auto transformed = std::make_shared<TriangleMesh>(mesh.transformed(object_from_mesh));
    transformed->compute_face_normals();
    std::shared_ptr<const TriangleMesh> m = std::move(transformed);
    for (const Vec3& p : m->positions) o.bounds.expand(p);
    const HitFilter* filter = nullptr;
    if (alpha)
        filter = alpha_tests_.emplace_back(std::make_unique<AlphaTest>(m, nullptr, alpha)).get();
    const unsigned id = embree_.add_mesh(*m, filter, o.embree_id);
    attach(o.geometries, id, {m, nullptr, nullptr, nullptr, std::move(material), kNoLight, false});
}

void Scene::add_object_sphere(uint32_t object_id, const Sphere& sphere,
                              std::shared_ptr<const Material> material,
                              std::shared_ptr<const FloatTexture> alpha) {
    Object& o = object(object_id);
    auto s = std::make_shared<const Sphere>(sphere);
    o.bounds.expand(s->center - Vec3(s->radius, s->radius, s->radius));
    o.bounds.expand(s->center + Vec3(s->radius, s->radius, s->radius));
    const HitFilter* filter = nullptr;
    if (alpha)
        filter = alpha_tests_.emplace_back(std::make_unique<AlphaTest>(nullptr, s, alpha)).get();
    const unsigned id = embree_.add_sphere(*s, filter, o.embree_id);
    attach(o.geometries, id, {nullptr, s, nullptr, nullptr, std::move(material), kNoLight, false});
}

void Scene::add_object_disk(uint32_t object_id, const Disk& disk,
                            std::shared_ptr<const Material> material) {
    Object& o = object(object_id);
    auto d = std::make_shared<const Disk>(disk);
    const auto b = d->bounds()->box;
    o.bounds.expand(b.lo);
    o.bounds.expand(b.hi);
    const unsigned id = embree_.add_disk(*d, o.embree_id);
    attach(o.geometries, id, {nullptr, nullptr, d, nullptr, std::move(material), kNoLight, false});
}

void Scene::add_object_patches(uint32_t object_id, const BilinearPatchMesh& mesh,
                               std::shared_ptr<const Material> material,
                               const Transform& object_from_mesh,
                               std::shared_ptr<const FloatTexture> alpha) {
    Object& o = object(object_id);
    mesh.validate();
    auto m = std::make_shared<const BilinearPatchMesh>(mesh.transformed(object_from_mesh));
    for (const Vec3& p : m->positions) o.bounds.expand(p);
    const HitFilter* filter = nullptr;
    if (alpha) filter = alpha_tests_.emplace_back(std::make_unique<AlphaTest>(m, alpha)).get();
    const unsigned id = embree_.add_patches(m, filter, o.embree_id);
    attach(o.geometries, id, {nullptr, nullptr, nullptr, m, std::move(material), kNoLight, false});
}

void Scene::add_instance(uint32_t object_id, const Transform& world_from_object) {
    const Object& o = object(object_id);
    if (o.geometries.empty()) return; // as pbrt-v4 skips an empty instance
    const Transform render_from_object = render_from_world_ * world_from_object;
    const unsigned id = embree_.add_instance(o.embree_id, render_from_object);
    for (int corner = 0; corner < 8; ++corner)
        bounds_.expand(render_from_object.point({corner & 1 ? o.bounds.hi.x : o.bounds.lo.x,
                                                 corner & 2 ? o.bounds.hi.y : o.bounds.lo.y,
                                                 corner & 4 ? o.bounds.hi.z : o.bounds.lo.z}));
    if (instance_of_geometry_.size() <= id) instance_of_geometry_.resize(id + 1, kNoInstance);
    instance_of_geometry_[id] = uint32_t(instances_.size());
    instances_.push_back({object_id, InstanceTransform(render_from_object)});
}

void Scene::add_mesh(const TriangleMesh& mesh, std::shared_ptr<const Bsdf> bsdf,
                     const Transform& world_from_object,
                     const std::optional<AreaEmission>& emission) {
    add_mesh(mesh, material_of(std::move(bsdf)), world_from_object, emission);
}

void Scene::add_sphere(const Sphere& sphere, std::shared_ptr<const Bsdf> bsdf,
                       const std::optional<AreaEmission>& emission) {
    add_sphere(sphere, material_of(std::move(bsdf)), emission);
}

void Scene::add_light(std::shared_ptr<Light> light) {
    if (committed_) throw Error("scene: lights must be added before commit()");
    if (!light) throw Error("scene: add_light takes a light, got none");
    if (light->is_infinite()) infinite_.push_back(uint32_t(lights_.size()));
    uniform_share_.push_back(1);
    lights_.push_back(std::move(light));
}

void Scene::commit(LightSelection selection) {
    if (committed_) throw Error("scene: commit() called twice");
    embree_.commit();
    for (const auto& l : lights_) l->preprocess(bounds_);
    std::vector<const Light*> all;
    for (const auto& l : lights_) all.push_back(l.get());
    light_sampler_ = LightSampler(all, selection, uniform_share_);
    committed_ = true;
}

const Scene::Geometry& Scene::geometry(unsigned instance_id, unsigned geometry_id,
                                       const Instance*& instance) const {
    if (instance_id == kNoInstance) {
        instance = nullptr;
        return geometries_[geometry_id];
    }
    instance = &instances_[instance_of_geometry_[instance_id]];
    return objects_[instance->object].geometries[geometry_id];
}

void Scene::interaction(const Geometry& geo, const Ray& ray, const GeometryHit& g,
                        SurfaceInteraction& si) {
    if (geo.mesh)
        geo.mesh->interaction(g.primitive_id, g.u, g.v, ray, g.t, si);
    else if (geo.sphere)
        si = geo.sphere->interaction(ray, g.t);
    else if (geo.patches)
        geo.patches->interaction(g.primitive_id, {g.u, g.v}, ray, g.t, si);
    else
        si = geo.disk->interaction(ray, g.t);
}

void Scene::surface_hit(const Ray& ray, const std::optional<GeometryHit>& g,
                        std::optional<SurfaceHit>& out, HitDetail detail) const {
    if (!g) {
        out.reset();
        return;
    }
    const Instance* instance;
    const Geometry& geo = geometry(g->instance_id, g->geometry_id, instance);
    SurfaceHit& h = out.emplace();
    if (detail == HitDetail::emitters && geo.first_light == kNoLight) return;
    if (instance) {
        // In the object's space, where the shape is, then moved to render space (instance.h).
        interaction(geo, instance->transform.to_object(ray), *g, h.si);
        instance->transform.to_render(h.si, -normalize(ray.d));
    } else {
        interaction(geo, ray, *g, h.si);
    }
    h.si.geometry_id = g->geometry_id;
    h.si.primitive_id = g->primitive_id;
    h.si.instance_id = g->instance_id;
    h.material = geo.material.get();
    if (geo.first_light != kNoLight) {
        const bool per_primitive = (geo.mesh || geo.patches) && !geo.one_light;
        h.light_index = geo.first_light + (per_primitive ? g->primitive_id : 0);
        h.light = lights_[h.light_index].get();
    }
}

void Scene::parametrise(const Geometry& geo, SurfaceInteraction& si) {
    if (geo.mesh)
        geo.mesh->parametrise(si);
    else if (geo.sphere)
        geo.sphere->parametrise(si);
    else if (geo.patches)
        geo.patches->parametrise(si);
    else
        geo.disk->parametrise(si);
}

void Scene::parametrise(SurfaceInteraction& si) const {
    if (si.parametrised) return;
    const Instance* instance;
    const Geometry& geo = geometry(si.instance_id, si.geometry_id, instance);
    if (!instance) {
        parametrise(geo, si);
        return;
    }
    SurfaceInteraction local = si;
    instance->transform.to_object(local);
    parametrise(geo, local);
    instance->transform.parametrisation_to_render(local, si);
}

void Scene::set_footprint(SurfaceInteraction& si, bool camera_hit) const {
    Vec3 dpdx, dpdy;
    if (camera_hit)
        // The ray came from p + t·wo (wo is unit, t the distance along it).
        camera_.ray_dp_dxy(si.p + si.wo * si.t, si.p, si.ng, footprint_scale_, dpdx, dpdy);
    else
        camera_.approximate_dp_dxy(si.p, si.ng, footprint_scale_, dpdx, dpdy);
    si.set_footprint(dpdx, dpdy);
}

void Scene::set_footprint_spp(int spp) {
    footprint_scale_ = std::max(0.125f, 1 / std::sqrt(float(std::max(spp, 1))));
}

ShadingPoint Scene::shade(const SurfaceHit& hit, const SampledWavelengths& lambda,
                          ScratchBuffer& scratch, bool camera_hit) const {
    if (!hit.material) return {nullptr, hit.si.ns};
    if (!hit.material->needs_parametrisation() || hit.si.parametrised)
        return hit.material->shade(hit.si, lambda, scratch);
    SurfaceInteraction si = hit.si;
    parametrise(si);
    set_footprint(si, camera_hit);
    return hit.material->shade(si, lambda, scratch);
}

std::optional<SurfaceHit> Scene::intersect(const Ray& ray) const {
    std::optional<SurfaceHit> hit;
    surface_hit(ray, embree_.intersect(ray), hit);
    return hit;
}

void Scene::intersect_batch(std::span<const Ray> rays, std::span<std::optional<SurfaceHit>> hits,
                            RayCoherence coherence, HitDetail detail) const {
    if (hits.size() != rays.size()) throw Error("intersect_batch: one hit slot per ray");
    // Geometry hits become surface hits a tile's worth at a time, through a stack buffer.
    std::array<std::optional<GeometryHit>, kRayStreamChunk> g;
    for (size_t start = 0; start < rays.size(); start += kRayStreamChunk) {
        const size_t n = std::min(kRayStreamChunk, rays.size() - start);
        embree_.intersect_batch(rays.subspan(start, n), std::span(g).first(n), coherence);
        for (size_t i = 0; i < n; ++i) surface_hit(rays[start + i], g[i], hits[start + i], detail);
    }
}

std::string Scene::describe() const {
    const auto count = [](const std::vector<Geometry>& gs) {
        return std::count_if(gs.begin(), gs.end(), [](const Geometry& g) {
            return g.mesh || g.sphere || g.disk || g.patches;
        });
    };
    const auto shapes = count(geometries_);
    ptrdiff_t object_shapes = 0;
    for (const Object& o : objects_) object_shapes += count(o.geometries);
    return fmt::format("{} shapes, {} instances of {} objects ({} shapes), {} triangles stored, "
                       "{} lights, camera {}x{} {}",
                       shapes, instances_.size(), objects_.size(), object_shapes,
                       embree_.triangle_count(), lights_.size(), camera_.width(), camera_.height(),
                       camera_.describe());
}

} // namespace lumis
