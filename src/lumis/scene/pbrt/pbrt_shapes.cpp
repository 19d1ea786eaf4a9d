// pbrt-v4's shapes as lumis geometry: triangle meshes (trianglemesh, plymesh, loopsubdiv),
// bilinear patches (bilinearmesh, and a PLY file's quads as in pbrt-v4: exact patches, but
// parallelograms as their two triangles),
// spheres and disks (with their inner radius) exactly; partial disks (phimax < 360), disks with
// an alpha cut-out and cylinders tessellated finely (their area within 1e-5 of the exact one)
// until they have analytic shapes of their own.
#include <cmath>

#include <fmt/format.h>

#include "lumis/geometry/bilinear_patch.h"
#include "lumis/geometry/disk.h"
#include "lumis/geometry/loop_subdivision.h"
#include "lumis/geometry/ply_reader.h"
#include "lumis/math/error.h"
#include "lumis/scene/pbrt/scene_builder.h"

namespace lumis::pbrt {

namespace {

Error error_at(const FileLocation& loc, const std::string& message) {
    return Error(loc.file, loc.line, loc.column, message);
}

// Segments around a tessellated disk or cylinder: the polygon's area is n sin(2π/n)/(2π) of the
// circle's, 1 − 1e-5 at n = 1024.
constexpr int kSegments = 1024;

double determinant3(const Transform& t) {
    const auto& m = t.matrix().m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

TriangleMesh ring_mesh(float phi_max, int rings, auto&& point) {
    const int n = std::max(3, int(std::ceil(kSegments * phi_max / (2 * kPi))));
    TriangleMesh m;
    for (int j = 0; j <= rings; ++j)
        for (int i = 0; i <= n; ++i) m.positions.push_back(point(phi_max * float(i) / float(n), j));
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = b + uint32_t(n + 1),
                           d = a + uint32_t(n + 1);
            m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        }
    return m;
}

// Removes triangles with two equal corners (a disk's centre fan): as emitters their area would
// be 0.
void drop_degenerate_triangles(TriangleMesh& m) {
    std::vector<uint32_t> kept;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                   c = m.positions[m.indices[t + 2]];
        if (a == b || b == c || a == c) continue;
        kept.insert(kept.end(), {m.indices[t], m.indices[t + 1], m.indices[t + 2]});
    }
    m.indices = std::move(kept);
}

// A mesh's "integer indices", `per` to a face, each checked against the point count; a mesh of
// exactly one face may leave them out.
std::vector<uint32_t> face_indices(const ParamList& params, const FileLocation& loc,
                                   const std::string& type, size_t per, size_t points) {
    std::vector<int> indices = params.get_ints("indices");
    if (indices.empty() && points == per)
        for (size_t i = 0; i < per; ++i) indices.push_back(int(i));
    if (indices.empty() || indices.size() % per != 0)
        throw error_at(loc, fmt::format("{}: \"integer indices\" must have a multiple of {} "
                                        "values, got {}",
                                        type, per, indices.size()));
    for (int i : indices)
        if (i < 0 || size_t(i) >= points)
            throw error_at(
                params.find("indices") ? params.find("indices")->location : loc,
                fmt::format("{}: index {} is out of range (there are {} points)", type, i, points));
    return {indices.begin(), indices.end()};
}

// Patch `q` of `m` as its two triangles p00 p10 p11 and p00 p11 p01 (the orientation of
// ∂p/∂u × ∂p/∂v), on four vertices of its own so that they carry the patch's uv: the vertices'
// or, as pbrt-v4's patch has without them, (u, v) itself.
void append_parallelogram(const BilinearPatchMesh& m, uint32_t q, TriangleMesh& out) {
    const auto base = uint32_t(out.positions.size());
    const Vec2 corner_uv[4] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    for (int k = 0; k < 4; ++k) {
        const uint32_t v = m.indices[4 * size_t(q) + k];
        out.positions.push_back(m.positions[v]);
        out.uvs.push_back(m.uvs.empty() ? corner_uv[k] : m.uvs[v]);
        if (!m.normals.empty()) out.normals.push_back(m.normals[v]);
    }
    out.indices.insert(out.indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
}

// The area of a patch mesh in the world (exact for parallelograms too: bilinear_patch.h).
double patch_mesh_area(const BilinearPatchMesh& m, const Transform& world_from_object) {
    const BilinearPatchMesh world = m.transformed(world_from_object);
    double area = 0;
    for (uint32_t q = 0; q < world.patch_count(); ++q) area += world.patch_area(q);
    return area;
}

// pbrt-v4 reads a PLY file's quads as bilinear patches: the quads' triangle pairs (read_ply's
// `quads`: the quad f0 f1 f2 f3 is f0 f1 f2 and f0 f2 f3) leave the mesh and come back as the
// patches p00 p10 p01 p11 = f0 f1 f3 f2, with the mesh's vertices and orientation.
BilinearPatchMesh take_quads(TriangleMesh& mesh, const std::vector<uint32_t>& quads) {
    BilinearPatchMesh patches;
    patches.positions = mesh.positions;
    patches.normals = mesh.normals;
    patches.uvs = mesh.uvs;
    patches.reverse_orientation = mesh.reverse_orientation;
    std::vector<bool> taken(mesh.triangle_count(), false);
    for (uint32_t t : quads) {
        const uint32_t* f = &mesh.indices[3 * size_t(t)];
        patches.indices.insert(patches.indices.end(), {f[0], f[1], f[5], f[2]});
        taken[t] = taken[t + 1] = true;
    }
    std::vector<uint32_t> kept;
    for (size_t t = 0; t < taken.size(); ++t)
        if (!taken[t]) kept.insert(kept.end(), &mesh.indices[3 * t], &mesh.indices[3 * t + 3]);
    mesh.indices = std::move(kept);
    return patches;
}

float radians_param(const ParamList& params, const char* name, double fallback) {
    return float(std::clamp(params.get_float(name, fallback), 0.0, 360.0) * kPi / 180);
}

} // namespace

std::optional<TriangleMesh> SceneBuilder::shape_mesh(const std::string& type,
                                                     const ParamList& params,
                                                     const FileLocation& loc,
                                                     std::vector<uint32_t>* quads) {
    TriangleMesh mesh;
    if (type == "trianglemesh") {
        mesh.positions = params.get_point3s("P");
        mesh.normals = params.get_normals("N");
        mesh.uvs = params.get_point2s("uv");
        params.find("S");
        params.find("faceIndices");
        if (mesh.positions.empty()) throw error_at(loc, fmt::format("{}: no \"point3 P\"", type));
        mesh.indices = face_indices(params, loc, type, 3, mesh.positions.size());
    } else if (type == "plymesh") {
        std::string file = params.get_string("filename", "");
        if (file.empty()) throw error_at(loc, "plymesh: no \"string filename\"");
        if (file[0] != '/') file = directory_ + "/" + file;
        for (const char* ignored : {"displacement", "edgelength"})
            if (const Param* p = params.find(ignored))
                warnings_.warn(p->location, fmt::format("plymesh \"{}\" is not supported yet; "
                                                        "the mesh is not displaced",
                                                        ignored));
        try {
            mesh = read_ply(file, quads);
        } catch (const Error& e) {
            throw error_at(loc, e.what());
        }
    } else if (type == "loopsubdiv") {
        const int levels = params.get_int("levels", 3);
        const std::vector<Vec3> p = params.get_point3s("P");
        const std::vector<int> idx = params.get_ints("indices");
        std::vector<uint32_t> indices;
        for (int i : idx) {
            if (i < 0) throw error_at(loc, fmt::format("loopsubdiv: negative index {}", i));
            indices.push_back(uint32_t(i));
        }
        if (levels > 8)
            throw error_at(loc, fmt::format("loopsubdiv: {} levels would make 4^{} times the "
                                            "triangles; at most 8",
                                            levels, levels));
        try {
            mesh = loop_subdivide(p, indices, levels);
        } catch (const Error& e) {
            throw error_at(loc, std::string("loopsubdiv: ") + e.what());
        }
    } else if (type == "disk") {
        const float h = float(params.get_float("height", 0));
        const float r = float(params.get_float("radius", 1));
        const float ri = float(params.get_float("innerradius", 0));
        const float phi_max = radians_param(params, "phimax", 360);
        if (!(r > 0) || !(ri >= 0) || !(ri < r))
            throw error_at(loc, "disk: expects 0 <= innerradius < radius");
        // Rings from the outer edge inward, so that the winding faces +z (pbrt's disk normal).
        mesh = ring_mesh(phi_max, 1, [&](float phi, int j) {
            const float rr = j == 0 ? r : ri;
            return Vec3(rr * std::cos(phi), rr * std::sin(phi), h);
        });
        if (ri == 0) drop_degenerate_triangles(mesh); // the inner ring is one point
    } else if (type == "cylinder") {
        const float r = float(params.get_float("radius", 1));
        const float z0 = float(params.get_float("zmin", -1)),
                    z1 = float(params.get_float("zmax", 1));
        const float phi_max = radians_param(params, "phimax", 360);
        if (!(r > 0) || !(z0 < z1))
            throw error_at(loc, "cylinder: expects radius > 0 and zmin < zmax");
        mesh = ring_mesh(phi_max, 1, [&](float phi, int j) {
            return Vec3(r * std::cos(phi), r * std::sin(phi), j == 0 ? z0 : z1);
        });
    } else {
        warnings_.warn(loc, fmt::format("Shape \"{}\" is not supported; it is left out", type));
        return std::nullopt;
    }
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
        throw error_at(loc, fmt::format("{}: {} normals for {} points", type, mesh.normals.size(),
                                        mesh.positions.size()));
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
        throw error_at(loc, fmt::format("{}: {} uvs for {} points", type, mesh.uvs.size(),
                                        mesh.positions.size()));
    return mesh;
}

void SceneBuilder::add_disk(const ParamList& params, const FileLocation& loc, const ShapeContext& c,
                            std::optional<AreaEmission> emission, float power) {
    const float h = float(params.get_float("height", 0));
    const float r = float(params.get_float("radius", 1));
    const float ri = float(params.get_float("innerradius", 0));
    params.find("phimax");
    if (!(r > 0) || !(ri >= 0) || !(ri < r))
        throw error_at(loc, "disk: expects 0 <= innerradius < radius");
    const Transform& t = c.world_from_object;
    const Vec3 x = t.vector({1, 0, 0}), y = t.vector({0, 1, 0});
    const float sx = length(x), sy = length(y);
    if (std::abs(sx - sy) > 1e-4f * sx)
        warnings_.warn(loc, "a disk under a non-uniform scale is not supported; its mean scale is "
                            "used");
    // pbrt-v4's normal is +z by the inverse transpose, flipped by ReverseOrientation and by a
    // mirroring transform; x × y is that normal times the determinant's sign, so it needs the
    // ReverseOrientation flip alone.
    const Vec3 n = normalize(cross(x, y)) * (c.reverse_orientation ? -1.0f : 1.0f);
    const float scale = 0.5f * (sx + sy);
    const Disk disk(t.point({0, 0, h}), n, x, r * scale, ri * scale);
    if (emission && power > 0)
        emission->scale *= power / ((emission->two_sided ? 2 : 1) * disk.area() * kPi);
    if (c.object)
        scene_->add_object_disk(*c.object, disk, c.material);
    else
        scene_->add_disk(disk, c.material, emission);
}

void SceneBuilder::add_bilinear_mesh(const ParamList& params, const FileLocation& loc,
                                     const ShapeContext& c, std::optional<AreaEmission> emission,
                                     float power, std::shared_ptr<const FloatTexture> alpha) {
    BilinearPatchMesh all;
    all.positions = params.get_point3s("P");
    all.normals = params.get_normals("N");
    all.uvs = params.get_point2s("uv");
    params.find("faceIndices");
    if (all.positions.empty()) throw error_at(loc, "bilinearmesh: no \"point3 P\"");
    all.indices = face_indices(params, loc, "bilinearmesh", 4, all.positions.size());
    if (!all.normals.empty() && all.normals.size() != all.positions.size())
        throw error_at(loc, fmt::format("bilinearmesh: {} normals for {} points",
                                        all.normals.size(), all.positions.size()));
    if (!all.uvs.empty() && all.uvs.size() != all.positions.size())
        throw error_at(loc, fmt::format("bilinearmesh: {} uvs for {} points", all.uvs.size(),
                                        all.positions.size()));
    // As for triangle meshes: ReverseOrientation turns the vertex normals, which then decide.
    if (c.reverse_orientation)
        for (Vec3& n : all.normals) n = -n;
    all.reverse_orientation = c.reverse_orientation && all.normals.empty();
    if (emission && power > 0) {
        if (all.patch_count() > 1)
            warnings_.warn(loc, "\"power\" of a mesh light: pbrt-v4 gives each patch that "
                                "power, lumis the whole mesh");
        emission->scale *= power / float((emission->two_sided ? 2 : 1) *
                                         patch_mesh_area(all, c.world_from_object) * kPi);
    }
    add_patch_mesh(all, c, emission, alpha);
}

void SceneBuilder::add_patch_mesh(const BilinearPatchMesh& all, const ShapeContext& c,
                                  std::optional<AreaEmission> emission,
                                  std::shared_ptr<const FloatTexture> alpha) {
    // Parallelograms are exactly two triangles (bilinear_patch.h), which Embree intersects
    // faster; an emitting one is a mesh of its own, so that a rectangle is one rectangle light
    // (sampled by solid angle, as pbrt-v4 samples a rectangular patch).
    BilinearPatchMesh curved = all;
    curved.indices.clear();
    std::vector<TriangleMesh> flat(emission ? 0 : 1);
    for (uint32_t q = 0; q < all.patch_count(); ++q) {
        if (!all.is_parallelogram(q)) {
            curved.indices.insert(curved.indices.end(), all.indices.begin() + 4 * q,
                                  all.indices.begin() + 4 * q + 4);
            continue;
        }
        if (emission) flat.emplace_back();
        append_parallelogram(all, q, flat.back());
        flat.back().reverse_orientation = all.reverse_orientation;
    }
    std::erase_if(flat, [](const TriangleMesh& m) { return m.indices.empty(); });
    if (emission) emission->rectangle = true;
    for (const TriangleMesh& m : flat) {
        if (c.object)
            scene_->add_object_mesh(*c.object, m, c.material, c.world_from_object, alpha);
        else
            scene_->add_mesh(m, c.material, c.world_from_object, emission, alpha);
    }
    if (curved.indices.empty()) return;
    if (c.object)
        scene_->add_object_patches(*c.object, curved, c.material, c.world_from_object, alpha);
    else
        scene_->add_patches(curved, c.material, c.world_from_object, emission, alpha);
}

void SceneBuilder::add_shape(const std::string& type, const ParamList& params,
                             const FileLocation& loc, const ShapeContext& c) {
    const std::string where = fmt::format("Shape \"{}\"", type);
    if (c.interface) {
        warnings_.warn(loc, "shapes with the \"interface\" material only bound media; lumis "
                            "leaves them out");
        return;
    }
    // pbrt-v4's "alpha" (a float or a float texture): 1 is opaque, 0 cuts the shape out
    // (scene/alpha_test.h).
    std::shared_ptr<const FloatTexture> alpha = float_texture_param(params, "alpha", loc);
    if (alpha && alpha->is_constant()) {
        const float a = alpha->evaluate({});
        if (a <= 0) return; // fully cut out
        if (a >= 1) alpha = nullptr;
    }
    const bool mirrored = determinant3(c.world_from_object) < 0;
    std::optional<AreaEmission> emission = c.emission;
    const float power = c.area_light ? float(c.area_light->get_float("power", -1)) : -1;
    try {
        if (type == "sphere") {
            const float radius = float(params.get_float("radius", 1));
            if (params.has("zmin") || params.has("zmax") || params.has("phimax")) {
                params.find("zmin");
                params.find("zmax");
                params.find("phimax");
                warnings_.warn(loc, "partial spheres (zmin, zmax, phimax) are not supported yet; "
                                    "the whole sphere is rendered");
            }
            const Transform& t = c.world_from_object;
            const float sx = length(t.vector({1, 0, 0})), sy = length(t.vector({0, 1, 0})),
                        sz = length(t.vector({0, 0, 1}));
            if (std::abs(sx - sy) > 1e-4f * sx || std::abs(sx - sz) > 1e-4f * sx)
                warnings_.warn(loc, "a sphere under a non-uniform scale is not supported; its "
                                    "mean scale is used");
            const Sphere sphere(t.point({0, 0, 0}), radius * (sx + sy + sz) / 3,
                                c.reverse_orientation != mirrored);
            if (emission && power > 0)
                emission->scale *= power / ((emission->two_sided ? 2 : 1) * sphere.area() * kPi);
            if (c.object)
                scene_->add_object_sphere(*c.object, sphere, c.material, alpha);
            else
                scene_->add_sphere(sphere, c.material, emission, alpha);
        } else if (type == "disk" && !alpha && params.get_float("phimax", 360) >= 360) {
            add_disk(params, loc, c, emission, power);
        } else if (type == "bilinearmesh") {
            add_bilinear_mesh(params, loc, c, emission, power, alpha);
        } else {
            std::vector<uint32_t> quads;
            std::optional<TriangleMesh> mesh = shape_mesh(type, params, loc, &quads);
            if (!mesh) return;
            // pbrt-v4 turns a mesh's vertex normals with ReverseOrientation (and the geometric
            // normal follows them); lumis' mesh takes reverse_orientation only without normals.
            if (c.reverse_orientation && !mesh->normals.empty())
                for (Vec3& n : mesh->normals) n = -n;
            mesh->reverse_orientation = c.reverse_orientation && mesh->normals.empty();
            mesh->validate();
            const BilinearPatchMesh patches = take_quads(*mesh, quads);
            if (emission && power > 0) {
                const TriangleMesh world = mesh->transformed(c.world_from_object);
                double area = patch_mesh_area(patches, c.world_from_object);
                for (uint32_t i = 0; i < world.triangle_count(); ++i)
                    area += world.triangle_area(i);
                if (world.triangle_count() + patches.patch_count() > 1)
                    warnings_.warn(loc, "\"power\" of a mesh light: pbrt-v4 gives each triangle "
                                        "that power, lumis the whole mesh");
                emission->scale *= power / float((emission->two_sided ? 2 : 1) * area * kPi);
            }
            // As pbrt-v4 samples them: a triangle mesh by its triangles.
            if (!patches.indices.empty()) add_patch_mesh(patches, c, emission, alpha);
            if (emission) emission->rectangle = false;
            if (mesh->indices.empty()) {
                // A PLY file of quads alone: its patches are all there is.
            } else if (c.object) {
                scene_->add_object_mesh(*c.object, *mesh, c.material, c.world_from_object, alpha);
            } else {
                scene_->add_mesh(*mesh, c.material, c.world_from_object, emission, alpha);
            }
        }
    } catch (const Error& e) {
        const std::string what = e.what();
        if (what.rfind(loc.file, 0) == 0) throw;
        throw error_at(loc, fmt::format("{}: {}", where, what));
    }
    ++shapes_added_;
    warnings_.report_unused(params, where);
}

} // namespace lumis::pbrt
