// The Embree scene: owns the Embree device and scene and answers the two ray queries every
// integrator needs, closest hit and any hit (occlusion). Triangle meshes are Embree triangle
// geometry; spheres and disks are Embree user geometry that calls Sphere::intersect_t and
// Disk::intersect_t, so hit points and normals are exact rather than those of a tessellation;
// bilinear patch meshes are one user geometry of one primitive per patch.
// Embree's own header stays inside geometry/*.cpp: nothing above this layer sees an Embree type.
//
// Instancing (pbrt-v4's ObjectBegin/ObjectInstance, PBRT 4th ed., sec. 7.1.4): an object is a
// child Embree scene of its shapes, in the object's own space, built once; each instance is an
// Embree instance geometry of the top-level scene that places the object with its transform.
// Embree moves the ray into the object's space (in float, with its own inverse of the
// transform) and reports, besides the shape's geometry id within the object, the instance's id.
// A mesh instanced N times is stored once.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "lumis/geometry/bilinear_patch.h"
#include "lumis/geometry/disk.h"
#include "lumis/geometry/sphere.h"
#include "lumis/geometry/triangle_mesh.h"
#include "lumis/math/ray.h"
#include "lumis/math/transform.h"

// Embree's handles, declared here as Embree declares them, so that this header does not include
// Embree's.
struct RTCDeviceTy;
struct RTCSceneTy;

namespace lumis {

// How alike the rays of a batch are: Embree's hint for how to traverse them.
enum class RayCoherence { coherent, incoherent };

// Batches are handed to Embree this many rays at a time (one tile's worth), converted in a
// buffer on the stack.
inline constexpr size_t kRayStreamChunk = 256;

struct GeometryHit {
    float t = 0;
    unsigned geometry_id = 0; // within the instanced object when instance_id is set
    unsigned primitive_id = 0;
    float u = 0, v = 0; // barycentrics of a triangle's vertices 1 and 2; a patch's (u, v)
    unsigned instance_id = kNoInstance; // the id add_instance returned, or kNoInstance
};

// Where add_mesh, add_sphere and add_disk put a shape: the top-level scene, or an object.
inline constexpr unsigned kTopLevel = ~0u;

// Decides whether a candidate hit counts: alpha cut-outs (scene/alpha_test.h). Called from inside
// Embree's traversal, on any thread, for closest-hit and occlusion queries alike, with the
// candidate's distance, primitive and barycentrics.
class HitFilter {
  public:
    virtual ~HitFilter() = default;
    virtual bool accept(const Ray& ray, const GeometryHit& hit) const = 0;
};

class EmbreeScene {
  public:
    EmbreeScene();
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // Each returns the geometry id that hits report (within `object`, an id add_object returned,
    // or in the top-level scene). A filter, if given, must outlive the scene; hits it refuses are
    // skipped (the ray goes on to the next surface). Inside an object, the filter and the user
    // geometry see the ray in the object's space.
    unsigned add_mesh(const TriangleMesh& mesh, const HitFilter* filter = nullptr,
                      unsigned object = kTopLevel);
    unsigned add_sphere(const Sphere& sphere, const HitFilter* filter = nullptr,
                        unsigned object = kTopLevel);
    // A disk, as user geometry that calls Disk::intersect_t (no filter: alpha on disks is
    // tessellated, scene/pbrt/pbrt_shapes.cpp).
    unsigned add_disk(const Disk& disk, unsigned object = kTopLevel);
    // A bilinear patch mesh, as user geometry that calls BilinearPatchMesh::intersect; primitive
    // i is patch i. The scene keeps the mesh alive with it.
    unsigned add_patches(std::shared_ptr<const BilinearPatchMesh> mesh,
                         const HitFilter* filter = nullptr, unsigned object = kTopLevel);
    // A new, empty object; its shapes are added with its id.
    unsigned add_object();
    // Places `object` in the top-level scene by `render_from_object` (rounded to float, as Embree
    // takes it); returns the instance id that hits on it report. Objects cannot be nested.
    unsigned add_instance(unsigned object, const Transform& render_from_object);
    // Builds every object's structure, then the top level's.
    void commit();
    // The triangles stored: each mesh once, however many times its object is instanced.
    size_t triangle_count() const { return triangles_; }

    std::optional<GeometryHit> intersect(const Ray& ray) const;
    bool occluded(const Ray& ray) const;
    // The bare closest-hit query, nothing converted: what the benchmark compares the renderer
    // against (with occluded(), already bare). Returns the hit geometry id, or ~0u.
    unsigned raw_intersect(const Ray& ray) const;
    // The same two queries for a batch of rays, traced as one Embree stream (rtcIntersect1M /
    // rtcOccluded1M). Coherent rays (similar origins and directions: a tile's camera rays, its
    // shadow rays toward one light) are traversed as SIMD packets, several times faster per ray
    // than one by one; incoherent ones (BSDF rays) still gain from the stream's packets.
    // blocked[i] = 1 when something lies on ray i within (t_min, t_max).
    void intersect_batch(std::span<const Ray> rays, std::span<std::optional<GeometryHit>> hits,
                         RayCoherence coherence) const;
    void occluded_batch(std::span<const Ray> rays, std::span<uint8_t> blocked,
                        RayCoherence coherence) const;

    // What the sphere callbacks of embree_scene.cpp read: the sphere and its filter (or null).
    struct SphereData {
        Sphere sphere;
        const HitFilter* filter;
    };

    // What the patch callbacks read: the mesh and its filter (or null).
    struct PatchData {
        std::shared_ptr<const BilinearPatchMesh> mesh;
        const HitFilter* filter;
    };

  private:
    RTCSceneTy* target(unsigned object) const;

    RTCDeviceTy* device_ = nullptr;
    RTCSceneTy* scene_ = nullptr;
    std::vector<RTCSceneTy*> objects_; // by object id
    size_t triangles_ = 0;
    // Stable storage for what the sphere and disk callbacks read, one per geometry.
    std::vector<std::unique_ptr<SphereData>> spheres_;
    std::vector<std::unique_ptr<Disk>> disks_;
    std::vector<std::unique_ptr<PatchData>> patches_;
};

} // namespace lumis
