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

// How alike the rays of a batch are: Embree's hint for how to traverse them.
enum class RayCoherence { coherent, incoherent };

// Batches are handed to Embree this many rays at a time (one tile's worth), converted in a
// buffer on the stack.
inline constexpr size_t kRayStreamChunk = 256;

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
    // The same two queries for a batch of rays, traced as one Embree stream (rtcIntersect1M /
    // rtcOccluded1M). Coherent rays (similar origins and directions: a tile's camera rays, its
    // shadow rays toward one light) are traversed as SIMD packets, several times faster per ray
    // than one by one; incoherent ones (BSDF rays) still gain from the stream's packets.
    // blocked[i] = 1 when something lies on ray i within (t_min, t_max).
    void intersect_batch(std::span<const Ray> rays, std::span<std::optional<GeometryHit>> hits,
                         RayCoherence coherence) const;
    void occluded_batch(std::span<const Ray> rays, std::span<uint8_t> blocked,
                        RayCoherence coherence) const;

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
