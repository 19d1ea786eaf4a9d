// Scene: the camera, the geometry in Embree, a material per shape and the lights. It answers
// the integrator's questions — what does this ray hit, and is this segment blocked — in terms of
// rendering (a surface point with its BSDF and, for an emitter, its light), not of Embree ids.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lumis/bsdfs/bsdf.h"
#include "lumis/geometry/embree_scene.h"
#include "lumis/lights/light.h"
#include "lumis/scene/camera.h"

namespace lumis {

struct SurfaceHit {
    float t = 0;
    Vec3 p;
    Vec3 ng;                      // unit geometric normal
    const Bsdf* bsdf = nullptr;   // null for a surface that only emits (or a black one)
    const Light* light = nullptr; // non-null when the surface is an area light
};

class Scene {
  public:
    explicit Scene(PerspectiveCamera camera) : camera_(std::move(camera)) {}

    // Shapes. `bsdf` may be null (a pure emitter); `light` makes the shape an area light.
    void add_mesh(const TriangleMesh& mesh, std::shared_ptr<const Bsdf> bsdf);
    void add_sphere(const Sphere& sphere, std::shared_ptr<const Bsdf> bsdf,
                    std::shared_ptr<const Light> light = nullptr);
    void commit() { embree_.commit(); }

    std::optional<SurfaceHit> intersect(const Ray& ray) const;
    // The same for a batch of rays, traced together (see EmbreeScene).
    void intersect_batch(std::span<const Ray> rays, std::span<std::optional<SurfaceHit>> hits,
                         RayCoherence coherence) const;
    void occluded_batch(std::span<const Ray> rays, std::span<uint8_t> blocked,
                        RayCoherence coherence) const {
        embree_.occluded_batch(rays, blocked, coherence);
    }

    const PerspectiveCamera& camera() const { return camera_; }
    void set_camera(PerspectiveCamera c) { camera_ = std::move(c); }
    const std::vector<std::shared_ptr<const Light>>& lights() const { return lights_; }
    const EmbreeScene& embree() const { return embree_; }
    std::string describe() const;

  private:
    struct Primitive {
        std::shared_ptr<const Bsdf> bsdf;
        const Light* light = nullptr;
    };
    void attach(unsigned geometry_id, std::shared_ptr<const Bsdf> bsdf, const Light* light);
    std::optional<SurfaceHit> surface_hit(const Ray& ray,
                                          const std::optional<GeometryHit>& g) const;

    PerspectiveCamera camera_;
    EmbreeScene embree_;
    std::vector<Primitive> primitives_; // indexed by Embree geometry id
    std::vector<std::shared_ptr<const Light>> lights_;
};

} // namespace lumis
