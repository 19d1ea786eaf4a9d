// Scene: the camera, the geometry in Embree, a material per shape, and the lights. It answers
// the integrator's questions — what does this ray hit, and is this segment blocked — in terms of
// rendering (a surface interaction with its material and, for an emitter, its light), not of
// Embree ids.
//
// Render space. Shapes and the camera are given in world space (meshes in object space with a
// world-from-object transform); the scene holds them in render space, the world translated so
// that the camera sits at the origin ("camera-world" space, pbrt-v4's default). Transforms are
// composed in double before anything is rounded to float, so a scene far from the world's
// origin renders as precisely as one at it. Rays given to intersect() are in render space;
// to_render() converts world-space points and rays.
//
// Emitters. Any shape can emit (AreaEmission): a sphere or a disk becomes one DiffuseAreaLight, a
// mesh one per triangle, except a mesh that is a rectangle (two triangles: geometry/rectangle.h),
// which is one light sampled as a rectangle; a bilinear patch mesh one per patch. A hit finds its
// light by (geometry id, primitive id). Infinite lights (the environment) are added with add_light
// and are seen by rays that escape.
//
// Objects (pbrt-v4's ObjectBegin/ObjectInstance): shapes stored once, in the object's own space,
// and drawn wherever add_instance places the object (Embree instancing, geometry/instance.h). A
// hit on an instance is computed in the object's space and moved to render space. Objects do
// not emit: pbrt-v4 has no area lights in instances.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lumis/geometry/bilinear_patch.h"
#include "lumis/geometry/disk.h"
#include "lumis/geometry/embree_scene.h"
#include "lumis/geometry/instance.h"
#include "lumis/geometry/interaction.h"
#include "lumis/geometry/sphere.h"
#include "lumis/geometry/triangle_mesh.h"
#include "lumis/lights/light.h"
#include "lumis/lights/light_sampler.h"
#include "lumis/materials/material.h"
#include "lumis/math/bounds.h"
#include "lumis/math/rgb.h"
#include "lumis/math/scene_spectrum.h"
#include "lumis/math/transform.h"
#include "lumis/scene/alpha_test.h"
#include "lumis/scene/camera.h"
#include "lumis/scene/pixel_sensor.h"
#include "lumis/textures/texture.h"

namespace lumis {

inline constexpr uint32_t kNoLight = ~0u;

// The material of a surface that reflects nothing (a pure emitter, a black body).
inline const std::shared_ptr<const Material> kBlack;

struct SurfaceHit {
    SurfaceInteraction si;
    const Material* material = nullptr; // null: the surface reflects nothing
    const Light* light = nullptr;       // the area light of this primitive, if it emits
    uint32_t light_index = kNoLight;    // its index in lights()
};

// What makes a shape emit: a DiffuseAreaLight per sphere, disk, rectangle or triangle.
struct AreaEmission {
    Rgb radiance;
    AreaSampling sampling = AreaSampling::solid_angle;
    bool two_sided = false;
    float scale = 1.0f;
    // A mesh that is a rectangle (geometry/rectangle.h, as_rectangle) emits as ONE rectangle
    // light, sampled by the spherical-rectangle warps; false keeps its two triangles as lights,
    // sampled each by the spherical-triangle warp, as pbrt-v4 samples a triangle mesh.
    bool rectangle = true;
    // The emission as a spectrum, when the scene file gives one (blackbody, named, inline):
    // the spectral mode samples it; `radiance` is its RGB.
    std::optional<SceneSpectrum> spectrum = std::nullopt;
};

class Scene {
  public:
    // `camera` is in world space; the scene moves it (and everything after it) to render space.
    explicit Scene(const Camera& camera);

    // `alpha`, if given, cuts the shape out where it is below 1 (alpha_test.h).
    void add_mesh(const TriangleMesh& mesh, std::shared_ptr<const Material> material,
                  const Transform& world_from_object = {},
                  const std::optional<AreaEmission>& emission = std::nullopt,
                  std::shared_ptr<const FloatTexture> alpha = nullptr);
    void add_sphere(const Sphere& sphere, std::shared_ptr<const Material> material,
                    const std::optional<AreaEmission>& emission = std::nullopt,
                    std::shared_ptr<const FloatTexture> alpha = nullptr);
    // A disk in world space (geometry/disk.h), exact; it emits as one light.
    void add_disk(const Disk& disk, std::shared_ptr<const Material> material,
                  const std::optional<AreaEmission>& emission = std::nullopt);
    // Bilinear patches (geometry/bilinear_patch.h), exact, with the mesh's transform; each patch
    // of an emitting mesh is one light, sampled by area with pbrt-v4's bilinear warp.
    void add_patches(const BilinearPatchMesh& mesh, std::shared_ptr<const Material> material,
                     const Transform& world_from_object = {},
                     const std::optional<AreaEmission>& emission = std::nullopt,
                     std::shared_ptr<const FloatTexture> alpha = nullptr);
    // A material that is one fixed BSDF (materials/bsdf_material.h); null reflects nothing.
    void add_mesh(const TriangleMesh& mesh, std::shared_ptr<const Bsdf> bsdf,
                  const Transform& world_from_object = {},
                  const std::optional<AreaEmission>& emission = std::nullopt);
    void add_sphere(const Sphere& sphere, std::shared_ptr<const Bsdf> bsdf,
                    const std::optional<AreaEmission>& emission = std::nullopt);
    // A new, empty object; its shapes are given in its own space (a mesh through
    // object_from_mesh), and placed by add_instance. Spheres and disks work as in the world
    // (Embree user geometry inside the object).
    uint32_t add_object();
    void add_object_mesh(uint32_t object, const TriangleMesh& mesh,
                         std::shared_ptr<const Material> material,
                         const Transform& object_from_mesh = {},
                         std::shared_ptr<const FloatTexture> alpha = nullptr);
    void add_object_sphere(uint32_t object, const Sphere& sphere,
                           std::shared_ptr<const Material> material,
                           std::shared_ptr<const FloatTexture> alpha = nullptr);
    void add_object_disk(uint32_t object, const Disk& disk,
                         std::shared_ptr<const Material> material);
    void add_object_patches(uint32_t object, const BilinearPatchMesh& mesh,
                            std::shared_ptr<const Material> material,
                            const Transform& object_from_mesh = {},
                            std::shared_ptr<const FloatTexture> alpha = nullptr);
    // Places the object in the world; an object without shapes places nothing.
    void add_instance(uint32_t object, const Transform& world_from_object);
    // A light without a shape: an infinite one (the environment) or a delta light (point, spot,
    // distant), given in render space (to_render). Shapes emit through AreaEmission instead.
    void add_light(std::shared_ptr<Light> light);
    // Builds the acceleration structure and the light sampler; call once, after the shapes.
    void commit(LightSelection selection = LightSelection::uniform);

    std::optional<SurfaceHit> intersect(const Ray& ray) const;
    // Fills an interaction's uv and derivatives (interaction.h), once.
    void parametrise(SurfaceInteraction& si) const;
    // Sets a parametrised interaction's pixel footprint, for texture filtering, at pbrt-v4's
    // scale max(1/8, 1/√spp): the camera ray's own differentials at the hit of a camera ray
    // (Camera::ray_dp_dxy), the camera's estimate elsewhere (approximate_dp_dxy).
    void set_footprint(SurfaceInteraction& si, bool camera_hit) const;
    // The samples per pixel that scale sets the footprint for (default 64: a scale of 1/8).
    void set_footprint_spp(int spp);
    // The BSDF at a hit, by its material (null where nothing reflects), and the shading normal
    // of its frame (the hit's, or its material's bump-mapped one); the hit is parametrised first
    // when the material asks for it, with its footprint (set_footprint; `camera_hit` for the hit
    // of a camera ray). The BSDF lives until `scratch` is reset.
    ShadingPoint shade(const SurfaceHit& hit, const SampledWavelengths& lambda,
                       ScratchBuffer& scratch, bool camera_hit = false) const;
    // The same for a batch of rays, traced together (see EmbreeScene). Rays that only look for
    // emission (a path's last bounce) ask for HitDetail::emitters: a hit on a surface that emits
    // nothing then comes back bare, with no interaction or material, which saves building them.
    enum class HitDetail : uint8_t { full, emitters };
    void intersect_batch(std::span<const Ray> rays, std::span<std::optional<SurfaceHit>> hits,
                         RayCoherence coherence, HitDetail detail = HitDetail::full) const;
    void occluded_batch(std::span<const Ray> rays, std::span<uint8_t> blocked,
                        RayCoherence coherence) const {
        embree_.occluded_batch(rays, blocked, coherence);
    }

    // The camera in render space.
    const Camera& camera() const { return camera_; }
    // Another resolution for the same camera (the field of view keeps its axis).
    void set_resolution(int width, int height) { camera_ = camera_.with_resolution(width, height); }
    // What the camera's film records of the radiance (pixel_sensor.h; the identity unless a
    // scene file sets ISO, exposure time or white balance).
    const PixelSensor& sensor() const { return sensor_; }
    void set_sensor(const PixelSensor& sensor) { sensor_ = sensor; }
    Vec3 to_render(Vec3 p_world) const { return render_from_world_.point(p_world); }
    Ray to_render(Ray r) const { return {to_render(r.o), r.d, r.t_min, r.t_max}; }
    Vec3 to_world(Vec3 p_render) const { return world_from_render_.point(p_render); }
    const Transform& render_from_world() const { return render_from_world_; }

    const std::vector<std::shared_ptr<Light>>& lights() const { return lights_; }
    const Light& light(uint32_t index) const { return *lights_[index]; }
    // Indices in lights() of the infinite lights, which escaped rays see.
    const std::vector<uint32_t>& infinite_lights() const { return infinite_; }
    const LightSampler& light_sampler() const { return light_sampler_; }
    const Bounds3& bounds() const { return bounds_; }
    const EmbreeScene& embree() const { return embree_; }
    std::string describe() const;

  private:
    // One Embree geometry: its shape, material and lights.
    struct Geometry {
        std::shared_ptr<const TriangleMesh> mesh; // or
        std::shared_ptr<const Sphere> sphere;     // or
        std::shared_ptr<const Disk> disk;         // or
        std::shared_ptr<const BilinearPatchMesh> patches;
        std::shared_ptr<const Material> material;
        uint32_t first_light = kNoLight; // primitive i emits through light first_light + i,
        bool one_light = false;          // or every primitive through first_light (a rectangle)
    };
    struct Object {
        unsigned embree_id;
        std::vector<Geometry> geometries; // by Embree geometry id within the object
        Bounds3 bounds;                   // in the object's space
    };
    struct Instance {
        uint32_t object;
        InstanceTransform transform;
    };
    void attach(std::vector<Geometry>& into, unsigned geometry_id, Geometry g);
    Object& object(uint32_t object);
    // The geometry a hit or an interaction is on, and its instance (null outside instances).
    const Geometry& geometry(unsigned instance_id, unsigned geometry_id,
                             const Instance*& instance) const;
    // The interaction of a geometry hit, in the geometry's own space.
    static void interaction(const Geometry& geo, const Ray& ray, const GeometryHit& g,
                            SurfaceInteraction& si);
    static void parametrise(const Geometry& geo, SurfaceInteraction& si);
    // `share`: the light's part of its emitter's uniform selection probability (a triangle's
    // area over its mesh's; 1 for a light that is a whole emitter).
    // `mask`: the emitter's alpha (alpha_test.h), or null.
    uint32_t add_emitter(std::shared_ptr<const Shape> shape, const AreaEmission& e, float share = 1,
                         std::shared_ptr<const EmissionMask> mask = nullptr);
    // The surface hit of a geometry hit, written in place (a hit is a few hundred bytes).
    void surface_hit(const Ray& ray, const std::optional<GeometryHit>& g,
                     std::optional<SurfaceHit>& out, HitDetail detail = HitDetail::full) const;

    Transform render_from_world_, world_from_render_;
    Camera camera_;
    PixelSensor sensor_;
    EmbreeScene embree_;
    std::vector<Geometry> geometries_; // indexed by Embree geometry id
    std::vector<Object> objects_;
    // By the Embree geometry id of each instance (kNoInstance elsewhere): its index in instances_.
    std::vector<uint32_t> instance_of_geometry_;
    std::vector<Instance> instances_;
    std::vector<std::shared_ptr<Light>> lights_;
    std::vector<float> uniform_share_;                    // per light: see add_emitter
    std::vector<std::unique_ptr<AlphaTest>> alpha_tests_; // Embree holds pointers to them
    std::vector<uint32_t> infinite_;
    LightSampler light_sampler_;
    Bounds3 bounds_;
    float footprint_scale_ = 0.125f;
    bool committed_ = false;
};

} // namespace lumis
