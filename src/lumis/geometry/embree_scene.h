// The Embree scene: owns the Embree device and scene and answers the two ray queries every
// integrator needs, closest hit and any hit (occlusion). Triangle meshes are Embree triangle
// geometry; spheres are Embree user geometry that calls Sphere::intersect, so hit points and
// normals are exact rather than those of a tessellation.
#pragma once

#include <embree3/rtcore.h>

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "lumis/geometry/sphere.h"
#include "lumis/geometry/triangle_mesh.h"
#include "lumis/math/ray.h"

namespace lumis {

struct GeometryHit {
    float t = 0;
    unsigned geometry_id = 0;
    unsigned primitive_id = 0;
    Vec3 ng; // unit geometric normal (the side it faces is the shape's own orientation)
};

class EmbreeScene {
  public:
    EmbreeScene();
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // Each returns the geometry id that hits report.
    unsigned add_mesh(const TriangleMesh& mesh);
    unsigned add_sphere(const Sphere& sphere);
    void commit();

    std::optional<GeometryHit> intersect(const Ray& ray) const;
    bool occluded(const Ray& ray) const;
    // Closest hits of a batch of coherent rays (similar origins and directions, such as the
    // camera rays of one tile). Embree traces them as one stream with the coherent flag, which
    // traverses the BVH in SIMD packets: several times faster per ray than one by one.
    void intersect_coherent(std::span<const Ray> rays,
                            std::span<std::optional<GeometryHit>> hits) const;
    // Occlusion of a batch of coherent rays (shadow rays toward one light from one tile):
    // blocked[i] = 1 when something lies on ray i within (t_min, t_max).
    void occluded_coherent(std::span<const Ray> rays, std::span<uint8_t> blocked) const;

    RTCScene handle() const { return scene_; }

  private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    // Stable storage for the spheres the user-geometry callbacks read (one per geometry).
    std::vector<std::unique_ptr<Sphere>> spheres_;
};

// Converts between our Ray and Embree's ray structs (shared with the raw-Embree benchmark).
RTCRayHit to_embree_rayhit(const Ray& ray);
RTCRay to_embree_ray(const Ray& ray);

} // namespace lumis
