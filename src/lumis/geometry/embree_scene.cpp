#include "lumis/geometry/embree_scene.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <memory>
#include <string>

#include "lumis/math/error.h"

namespace lumis {

static_assert(kNoInstance == RTC_INVALID_GEOMETRY_ID);

namespace {

void on_embree_error(void*, RTCError code, const char* message) {
    // Errors inside Embree callbacks cannot throw through C frames; setup-time errors are
    // checked again by rtcGetDeviceError below.
    (void)code;
    (void)message;
}

void check(RTCDevice device, const char* what) {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE)
        throw Error(std::string("Embree error in ") + what + ": code " + std::to_string(int(e)));
}

using SphereData = EmbreeScene::SphereData;

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
    const Sphere* s = &static_cast<const SphereData*>(args->geometryUserPtr)->sphere;
    const float r = s->radius;
    *args->bounds_o = RTCBounds{s->center.x - r, s->center.y - r, s->center.z - r, 0,
                                s->center.x + r, s->center.y + r, s->center.z + r, 0};
}

Ray ray_from_n(RTCRayN* rays, unsigned n, unsigned i) {
    Ray r;
    r.o = {RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i), RTCRayN_org_z(rays, n, i)};
    r.d = {RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i), RTCRayN_dir_z(rays, n, i)};
    r.t_min = RTCRayN_tnear(rays, n, i);
    r.t_max = RTCRayN_tfar(rays, n, i);
    return r;
}

// The sphere's first hit along r that its filter accepts: the near root, else the far one.
std::optional<float> sphere_hit(const SphereData& data, Ray r, unsigned geom, unsigned prim) {
    for (int k = 0; k < 2; ++k) {
        const auto t = data.sphere.intersect_t(r);
        if (!t || !data.filter || data.filter->accept(r, GeometryHit{*t, geom, prim, 0, 0}))
            return t;
        r.t_min = *t;
    }
    return std::nullopt;
}

void sphere_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto* data = static_cast<const SphereData*>(args->geometryUserPtr);
    const Sphere* s = &data->sphere;
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const Ray r = ray_from_n(rays, args->N, i);
        const auto t = sphere_hit(*data, r, args->geomID, args->primID);
        if (!t) continue;
        const Vec3 n = r.at(*t) - s->center;
        RTCRayN_tfar(rays, args->N, i) = *t;
        RTCHitN_Ng_x(hits, args->N, i) = n.x;
        RTCHitN_Ng_y(hits, args->N, i) = n.y;
        RTCHitN_Ng_z(hits, args->N, i) = n.z;
        RTCHitN_u(hits, args->N, i) = 0;
        RTCHitN_v(hits, args->N, i) = 0;
        RTCHitN_primID(hits, args->N, i) = args->primID;
        RTCHitN_geomID(hits, args->N, i) = args->geomID;
        RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
    }
}

void sphere_occluded(const RTCOccludedFunctionNArguments* args) {
    const auto* data = static_cast<const SphereData*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const Ray r = ray_from_n(args->ray, args->N, i);
        // Embree's convention: an occluded ray has tfar set to −∞.
        if (sphere_hit(*data, r, args->geomID, args->primID))
            RTCRayN_tfar(args->ray, args->N, i) = -INFINITY;
    }
}

void disk_bounds(const RTCBoundsFunctionArguments* args) {
    const Bounds3 b = static_cast<const Disk*>(args->geometryUserPtr)->bounds()->box;
    *args->bounds_o = RTCBounds{b.lo.x, b.lo.y, b.lo.z, 0, b.hi.x, b.hi.y, b.hi.z, 0};
}

void disk_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto* d = static_cast<const Disk*>(args->geometryUserPtr);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const auto t = d->intersect_t(ray_from_n(rays, args->N, i));
        if (!t) continue;
        RTCRayN_tfar(rays, args->N, i) = *t;
        RTCHitN_Ng_x(hits, args->N, i) = d->normal().x;
        RTCHitN_Ng_y(hits, args->N, i) = d->normal().y;
        RTCHitN_Ng_z(hits, args->N, i) = d->normal().z;
        RTCHitN_u(hits, args->N, i) = 0;
        RTCHitN_v(hits, args->N, i) = 0;
        RTCHitN_primID(hits, args->N, i) = args->primID;
        RTCHitN_geomID(hits, args->N, i) = args->geomID;
        RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
    }
}

void disk_occluded(const RTCOccludedFunctionNArguments* args) {
    const auto* d = static_cast<const Disk*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i)
        if (args->valid[i] == -1 && d->intersect_t(ray_from_n(args->ray, args->N, i)))
            RTCRayN_tfar(args->ray, args->N, i) = -INFINITY;
}

using PatchData = EmbreeScene::PatchData;

void patch_bounds(const RTCBoundsFunctionArguments* args) {
    const auto* data = static_cast<const PatchData*>(args->geometryUserPtr);
    const Bounds3 b = data->mesh->patch_bounds(args->primID);
    *args->bounds_o = RTCBounds{b.lo.x, b.lo.y, b.lo.z, 0, b.hi.x, b.hi.y, b.hi.z, 0};
}

// The patch's nearest crossing along r that its filter accepts.
std::optional<BilinearPatchMesh::PatchHit> patch_hit(const PatchData& data, const Ray& r,
                                                     unsigned geom, unsigned prim) {
    BilinearPatchMesh::PatchHit h[2];
    const int n = data.mesh->intersect(prim, r, h);
    for (int k = 0; k < n; ++k)
        if (!data.filter ||
            data.filter->accept(r, GeometryHit{h[k].t, geom, prim, h[k].uv.x, h[k].uv.y}))
            return h[k];
    return std::nullopt;
}

void patch_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto* data = static_cast<const PatchData*>(args->geometryUserPtr);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const auto h = patch_hit(*data, ray_from_n(rays, args->N, i), args->geomID, args->primID);
        if (!h) continue;
        // Embree does not read the normal of a user geometry's hit; lumis computes its own.
        RTCRayN_tfar(rays, args->N, i) = h->t;
        RTCHitN_Ng_x(hits, args->N, i) = 0;
        RTCHitN_Ng_y(hits, args->N, i) = 0;
        RTCHitN_Ng_z(hits, args->N, i) = 1;
        RTCHitN_u(hits, args->N, i) = h->uv.x;
        RTCHitN_v(hits, args->N, i) = h->uv.y;
        RTCHitN_primID(hits, args->N, i) = args->primID;
        RTCHitN_geomID(hits, args->N, i) = args->geomID;
        RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
    }
}

void patch_occluded(const RTCOccludedFunctionNArguments* args) {
    const auto* data = static_cast<const PatchData*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i)
        if (args->valid[i] == -1 &&
            patch_hit(*data, ray_from_n(args->ray, args->N, i), args->geomID, args->primID))
            RTCRayN_tfar(args->ray, args->N, i) = -INFINITY;
}

// Embree's intersection and occlusion filter of a triangle mesh: a refused candidate is marked
// invalid and traversal goes on. Embree has set the ray's tfar to the candidate's distance.
void triangle_filter(const RTCFilterFunctionNArguments* args) {
    const auto* filter = static_cast<const HitFilter*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const Ray r = ray_from_n(args->ray, args->N, i);
        const GeometryHit h{r.t_max,
                            RTCHitN_geomID(args->hit, args->N, i),
                            RTCHitN_primID(args->hit, args->N, i),
                            RTCHitN_u(args->hit, args->N, i),
                            RTCHitN_v(args->hit, args->N, i),
                            RTCHitN_instID(args->hit, args->N, i, 0)};
        if (!filter->accept(r, h)) args->valid[i] = 0;
    }
}

// A user geometry of `count` primitives (a sphere, a disk: one) whose callbacks read `data`.
RTCGeometry new_user_geometry(RTCDevice device, void* data, RTCBoundsFunction bounds,
                              RTCIntersectFunctionN intersect, RTCOccludedFunctionN occluded,
                              unsigned count = 1) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, count);
    rtcSetGeometryUserData(g, data);
    rtcSetGeometryBoundsFunction(g, bounds, nullptr);
    rtcSetGeometryIntersectFunction(g, intersect);
    rtcSetGeometryOccludedFunction(g, occluded);
    return g;
}

// Commits g into the scene, which then holds the only reference, and returns its geometry id.
unsigned attach(RTCDevice device, RTCScene scene, RTCGeometry g, const char* what) {
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    check(device, what);
    return id;
}

} // namespace

EmbreeScene::EmbreeScene() {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw Error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(device_, on_embree_error, nullptr);
    scene_ = rtcNewScene(device_);
    // Embree's default quality. HIGH (spatial splits) built the killeroos' BVH with twice the
    // instructions (198 M against 98 M, callgrind) for the same traversal cost (+0.01 % over the
    // render): a tenth of the scene's time to first pixel for nothing.
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
    check(device_, "scene creation");
}

EmbreeScene::~EmbreeScene() {
    // The instances hold references to the objects: release the top level first.
    if (scene_) rtcReleaseScene(scene_);
    for (RTCScene o : objects_) rtcReleaseScene(o);
    if (device_) rtcReleaseDevice(device_);
}

RTCScene EmbreeScene::target(unsigned object) const {
    if (object == kTopLevel) return scene_;
    if (object >= objects_.size())
        throw Error("Embree scene: object " + std::to_string(object) + " does not exist");
    return objects_[object];
}

unsigned EmbreeScene::add_object() {
    RTCScene o = rtcNewScene(device_);
    rtcSetSceneBuildQuality(o, RTC_BUILD_QUALITY_MEDIUM); // as the top level's
    check(device_, "object creation");
    objects_.push_back(o);
    return unsigned(objects_.size() - 1);
}

unsigned EmbreeScene::add_instance(unsigned object, const Transform& render_from_object) {
    RTCScene o = target(object);
    if (o == scene_) throw Error("Embree scene: an instance places an object, not the top level");
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, o);
    rtcSetGeometryTimeStepCount(g, 1);
    // Column-major 3 × 4: the linear part's columns, then the translation.
    const auto& m = render_from_object.matrix().m;
    float xfm[12];
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) xfm[3 * c + r] = float(m[r][c]);
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    return attach(device_, scene_, g, "adding an instance");
}

unsigned EmbreeScene::add_mesh(const TriangleMesh& mesh, const HitFilter* filter, unsigned object) {
    RTCScene into = target(object);
    mesh.validate();
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        v[3 * i + 0] = mesh.positions[i].x;
        v[3 * i + 1] = mesh.positions[i].y;
        v[3 * i + 2] = mesh.positions[i].z;
    }
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                mesh.triangle_count()));
    std::copy(mesh.indices.begin(), mesh.indices.end(), idx);
    if (filter) {
        rtcSetGeometryUserData(g, const_cast<HitFilter*>(filter));
        rtcSetGeometryIntersectFilterFunction(g, triangle_filter);
        rtcSetGeometryOccludedFilterFunction(g, triangle_filter);
    }
    triangles_ += mesh.triangle_count();
    return attach(device_, into, g, "adding a triangle mesh");
}

unsigned EmbreeScene::add_sphere(const Sphere& sphere, const HitFilter* filter, unsigned object) {
    RTCScene into = target(object);
    spheres_.push_back(std::make_unique<SphereData>(SphereData{sphere, filter}));
    return attach(device_, into,
                  new_user_geometry(device_, spheres_.back().get(), sphere_bounds, sphere_intersect,
                                    sphere_occluded),
                  "adding a sphere");
}

unsigned EmbreeScene::add_disk(const Disk& disk, unsigned object) {
    RTCScene into = target(object);
    disks_.push_back(std::make_unique<Disk>(disk));
    return attach(
        device_, into,
        new_user_geometry(device_, disks_.back().get(), disk_bounds, disk_intersect, disk_occluded),
        "adding a disk");
}

unsigned EmbreeScene::add_patches(std::shared_ptr<const BilinearPatchMesh> mesh,
                                  const HitFilter* filter, unsigned object) {
    RTCScene into = target(object);
    mesh->validate();
    const auto count = unsigned(mesh->patch_count());
    patches_.push_back(std::make_unique<PatchData>(PatchData{std::move(mesh), filter}));
    return attach(device_, into,
                  new_user_geometry(device_, patches_.back().get(), patch_bounds, patch_intersect,
                                    patch_occluded, count),
                  "adding a bilinear patch mesh");
}

void EmbreeScene::commit() {
    // Embree builds an instance over its object's committed structure.
    for (RTCScene o : objects_) rtcCommitScene(o);
    check(device_, "object commit");
    rtcCommitScene(scene_);
    check(device_, "scene commit");
}

namespace {

RTCRay to_embree_ray(const Ray& ray);

RTCRayHit to_embree_rayhit(const Ray& ray) {
    RTCRayHit rh;
    rh.ray = to_embree_ray(ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

RTCRay to_embree_ray(const Ray& ray) {
    RTCRay r;
    r.org_x = ray.o.x;
    r.org_y = ray.o.y;
    r.org_z = ray.o.z;
    r.tnear = ray.t_min;
    r.dir_x = ray.d.x;
    r.dir_y = ray.d.y;
    r.dir_z = ray.d.z;
    r.time = 0;
    r.tfar = ray.t_max;
    r.mask = 0xffffffffu;
    r.id = 0;
    r.flags = 0;
    return r;
}

RTCIntersectContext stream_context(RayCoherence coherence) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = coherence == RayCoherence::coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT
                                                    : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    return ctx;
}

std::optional<GeometryHit> from_embree(const RTCRayHit& rh) {
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    GeometryHit h;
    h.t = rh.ray.tfar;
    h.geometry_id = rh.hit.geomID;
    h.primitive_id = rh.hit.primID;
    h.u = rh.hit.u;
    h.v = rh.hit.v;
    h.instance_id = rh.hit.instID[0];
    return h;
}

} // namespace

std::optional<GeometryHit> EmbreeScene::intersect(const Ray& ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh = to_embree_rayhit(ray);
    rtcIntersect1(scene_, &ctx, &rh);
    return from_embree(rh);
}

void EmbreeScene::intersect_batch(std::span<const Ray> rays,
                                  std::span<std::optional<GeometryHit>> hits,
                                  RayCoherence coherence) const {
    if (hits.size() != rays.size()) throw Error("intersect_batch: one hit slot per ray");
    RTCIntersectContext ctx = stream_context(coherence);
    std::array<RTCRayHit, kRayStreamChunk> batch; // 20 KB: no allocation
    for (size_t start = 0; start < rays.size(); start += kRayStreamChunk) {
        const size_t n = std::min(kRayStreamChunk, rays.size() - start);
        for (size_t i = 0; i < n; ++i) batch[i] = to_embree_rayhit(rays[start + i]);
        rtcIntersect1M(scene_, &ctx, batch.data(), unsigned(n), sizeof(RTCRayHit));
        for (size_t i = 0; i < n; ++i) hits[start + i] = from_embree(batch[i]);
    }
}

void EmbreeScene::occluded_batch(std::span<const Ray> rays, std::span<uint8_t> blocked,
                                 RayCoherence coherence) const {
    if (blocked.size() != rays.size()) throw Error("occluded_batch: one result per ray");
    RTCIntersectContext ctx = stream_context(coherence);
    std::array<RTCRay, kRayStreamChunk> batch;
    for (size_t start = 0; start < rays.size(); start += kRayStreamChunk) {
        const size_t n = std::min(kRayStreamChunk, rays.size() - start);
        for (size_t i = 0; i < n; ++i) batch[i] = to_embree_ray(rays[start + i]);
        rtcOccluded1M(scene_, &ctx, batch.data(), unsigned(n), sizeof(RTCRay));
        for (size_t i = 0; i < n; ++i) blocked[start + i] = batch[i].tfar < 0;
    }
}

bool EmbreeScene::occluded(const Ray& ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r = to_embree_ray(ray);
    rtcOccluded1(scene_, &ctx, &r);
    return r.tfar < 0;
}

unsigned EmbreeScene::raw_intersect(const Ray& ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh = to_embree_rayhit(ray);
    rtcIntersect1(scene_, &ctx, &rh);
    return rh.hit.geomID;
}

} // namespace lumis
