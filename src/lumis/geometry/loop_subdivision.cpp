// Loop subdivision (loop_subdivision.h has the rules). The mesh is kept as triangles with
// half-edges: half-edge h = 3t + j of triangle t runs from its corner j to corner j + 1, and its
// twin is the half-edge of the neighbour across that edge, running the other way. The input's
// twins are found by sorting its edges; each refinement step then writes the children's twins
// directly from the parents' (no search), so a level costs a few linear passes.
#include "lumis/geometry/loop_subdivision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "lumis/math/error.h"

namespace lumis {

namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

uint32_t next(uint32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
uint32_t prev(uint32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }

struct Mesh {
    std::vector<Vec3> positions;
    std::vector<uint32_t> indices; // indices[h] is the vertex half-edge h starts at
    std::vector<uint32_t> twin;    // per half-edge; kNone on the boundary
};

// What the masks need besides the twins, derived from them.
struct Connectivity {
    std::vector<uint32_t> edge; // per half-edge: its edge, numbered in order of first appearance
    uint32_t edge_count = 0;
    std::vector<uint32_t> start; // per vertex: an outgoing half-edge; the boundary one if any,
                                 // so that a walk from it meets every triangle of the fan
    std::vector<uint32_t> faces; // per vertex: the number of its triangles
    std::vector<uint8_t> boundary;
};

Connectivity connect(const Mesh& m) {
    Connectivity c;
    const size_t vertex_count = m.positions.size();
    c.edge.resize(m.indices.size());
    c.start.assign(vertex_count, kNone);
    c.faces.assign(vertex_count, 0);
    c.boundary.assign(vertex_count, 0);
    for (uint32_t h = 0; h < m.indices.size(); ++h) {
        const uint32_t t = m.twin[h];
        c.edge[h] = (t == kNone || t > h) ? c.edge_count++ : c.edge[t];
        const uint32_t v = m.indices[h];
        ++c.faces[v];
        if (c.start[v] == kNone || t == kNone) c.start[v] = h;
        if (t == kNone) c.boundary[v] = 1;
    }
    return c;
}

uint32_t valence(const Connectivity& c, uint32_t v) { return c.faces[v] + c.boundary[v]; }

// The neighbours of v counter-clockwise (seen from the side the winding faces): the ends of its
// outgoing half-edges, triangle after triangle; on the boundary, from the end of the outgoing
// boundary edge to that of the incoming one, which is pbrt's boundary ring order.
void gather_ring(const Mesh& m, const Connectivity& c, uint32_t v, std::vector<Vec3>& ring) {
    ring.clear();
    uint32_t h = c.start[v];
    for (;;) {
        ring.push_back(m.positions[m.indices[next(h)]]);
        const uint32_t in = prev(h); // the half-edge of the same triangle into v
        const uint32_t t = m.twin[in];
        if (t == kNone) {
            ring.push_back(m.positions[m.indices[in]]);
            return;
        }
        if (t == c.start[v]) return;
        h = t;
    }
}

// A mask that gives v weight (1 − n w) and each neighbour w inside, and v weight (1 − 2 w_b) and
// its two boundary neighbours (the ring's first and last) w_b on the boundary.
Vec3 apply_mask(Vec3 v, const std::vector<Vec3>& ring, bool boundary, float w, float w_b) {
    if (boundary) return (1 - 2 * w_b) * v + w_b * (ring.front() + ring.back());
    Vec3 sum;
    for (Vec3 r : ring) sum += r;
    return (1 - float(ring.size()) * w) * v + w * sum;
}

// Loop's β with Warren's simplification (PBRT 3rd ed. sec. 3.8.2).
float beta(uint32_t n) { return n == 3 ? 3.0f / 16.0f : 3.0f / (8.0f * float(n)); }
// The limit weight γ = 1/(n + 3/(8β)) (PBRT 3rd ed. sec. 3.8.3): 1/5 for n = 3, 1/(2n) else.
float gamma(uint32_t n) { return 1.0f / (float(n) + 3.0f / (8.0f * beta(n))); }

// Tangent across the boundary at p, ring r_0 … r_{n−1} with r_0, r_{n−1} on the boundary
// (PBRT 3rd ed. sec. 3.8.3, after Hoppe et al., "Piecewise Smooth Surface Reconstruction", 1994):
// n = 2: r_0 + r_1 − 2p; n = 3: r_1 − p; n = 4: −r_0 + 2 r_1 + 2 r_2 − r_3 − 2p; else, with
// θ = π/(n − 1), −(sin θ (r_0 + r_{n−1}) + Σ_{k=1}^{n−2} (2 cos θ − 2) sin(kθ) r_k). Every set of
// weights sums to 0, so the tangent does not depend on where the origin is. It points into the
// surface, away from the boundary.
Vec3 across_tangent(Vec3 p, const std::vector<Vec3>& r) {
    const size_t n = r.size();
    if (n == 2) return r[0] + r[1] - 2 * p;
    if (n == 3) return r[1] - p;
    if (n == 4) return -1 * r[0] + 2 * r[1] + 2 * r[2] - r[3] - 2 * p;
    const float theta = kPi / float(n - 1);
    Vec3 t = std::sin(theta) * (r[0] + r[n - 1]);
    for (size_t k = 1; k + 1 < n; ++k)
        t += (2 * std::cos(theta) - 2) * std::sin(float(k) * theta) * r[k];
    return -t;
}

// The limit normal at p from its limit ring. Inside, the tangents are the first Fourier
// components of the ring, S = Σ cos(2πi/n) r_i and T = Σ sin(2πi/n) r_i; with the ring
// counter-clockwise, S × T follows the winding. On the boundary, S runs along the boundary from
// r_0 to r_{n−1}, that is clockwise, so the winding's side is T × S.
Vec3 limit_normal(Vec3 p, const std::vector<Vec3>& ring, bool boundary) {
    if (boundary) return cross(across_tangent(p, ring), ring.back() - ring.front());
    Vec3 s, t;
    const float n = float(ring.size());
    for (size_t i = 0; i < ring.size(); ++i) {
        const float phi = 2 * kPi * float(i) / n;
        s += std::cos(phi) * ring[i];
        t += std::sin(phi) * ring[i];
    }
    return cross(s, t);
}

// Where the masks give no direction (an interior vertex of valence 2: two triangles back to
// back), the sum of the area-weighted normals of the vertex's triangles.
Vec3 fan_normal(const Mesh& m, const Connectivity& c, uint32_t v) {
    Vec3 sum;
    uint32_t h = c.start[v];
    for (uint32_t k = 0; k < c.faces[v]; ++k) {
        const Vec3 p = m.positions[v];
        sum += cross(m.positions[m.indices[next(h)]] - p, m.positions[m.indices[prev(h)]] - p);
        if (m.twin[prev(h)] == kNone) break;
        h = m.twin[prev(h)];
    }
    return sum;
}

// One refinement step: the even vertices (the old ones, same index) and the odd ones (index
// V + edge), then four children per triangle with their twins.
Mesh refine(const Mesh& m, const Connectivity& c) {
    const uint32_t vertex_count = uint32_t(m.positions.size());
    Mesh r;
    r.positions.resize(vertex_count + c.edge_count);
    std::vector<Vec3> ring;
    for (uint32_t v = 0; v < vertex_count; ++v) {
        gather_ring(m, c, v, ring);
        r.positions[v] =
            apply_mask(m.positions[v], ring, c.boundary[v], beta(valence(c, v)), 1.0f / 8.0f);
    }
    for (uint32_t h = 0; h < m.indices.size(); ++h) {
        const uint32_t t = m.twin[h];
        if (t != kNone && t < h) continue; // this edge's vertex is placed already
        const Vec3 a = m.positions[m.indices[h]], b = m.positions[m.indices[next(h)]];
        Vec3& odd = r.positions[vertex_count + c.edge[h]];
        if (t == kNone) {
            odd = 0.5f * (a + b);
        } else {
            const Vec3 d = m.positions[m.indices[prev(h)]], e = m.positions[m.indices[prev(t)]];
            odd = 3.0f / 8.0f * (a + b) + 1.0f / 8.0f * (d + e);
        }
    }
    // Child k < 3 of triangle f is its corner at v_k: (v_k, m_k, m_{k+2}) at corners (k, k+1,
    // k+2), where m_j is the odd vertex of edge j (v_j → v_{j+1}); child 3 is (m_0, m_1, m_2).
    // Parent half-edge 3f + k splits into a first half in child k and a second half in child
    // k + 1, both at position k; child k's position k + 1 faces the middle child's k + 2.
    const uint32_t face_count = uint32_t(m.indices.size() / 3);
    r.indices.resize(12 * size_t(face_count));
    r.twin.resize(12 * size_t(face_count));
    const auto first_half = [](uint32_t h) { return 3 * (4 * (h / 3) + h % 3) + h % 3; };
    const auto second_half = [](uint32_t h) { return 3 * (4 * (h / 3) + (h + 1) % 3) + h % 3; };
    for (uint32_t f = 0; f < face_count; ++f) {
        for (uint32_t k = 0; k < 3; ++k) {
            const uint32_t h = 3 * f + k, corner = 3 * (4 * f + k), middle = 3 * (4 * f + 3);
            const uint32_t mid = vertex_count + c.edge[h];
            r.indices[corner + k] = m.indices[h];
            r.indices[corner + (k + 1) % 3] = mid;
            r.indices[3 * (4 * f + (k + 1) % 3) + k] = mid; // after the next child's corner
            r.indices[middle + k] = mid;
            const uint32_t t = m.twin[h];
            r.twin[first_half(h)] = t == kNone ? kNone : second_half(t);
            r.twin[second_half(h)] = t == kNone ? kNone : first_half(t);
            r.twin[corner + (k + 1) % 3] = middle + (k + 2) % 3;
            r.twin[middle + (k + 2) % 3] = corner + (k + 1) % 3;
        }
    }
    return r;
}

// The limit positions, then the normals from the limit ring (as pbrt does).
TriangleMesh to_limit(Mesh m, const Connectivity& c) {
    const uint32_t vertex_count = uint32_t(m.positions.size());
    std::vector<Vec3> limit(vertex_count), ring;
    for (uint32_t v = 0; v < vertex_count; ++v) {
        gather_ring(m, c, v, ring);
        limit[v] =
            apply_mask(m.positions[v], ring, c.boundary[v], gamma(valence(c, v)), 1.0f / 5.0f);
    }
    m.positions = std::move(limit);
    TriangleMesh out;
    out.normals.resize(vertex_count);
    for (uint32_t v = 0; v < vertex_count; ++v) {
        gather_ring(m, c, v, ring);
        Vec3 n = limit_normal(m.positions[v], ring, c.boundary[v]);
        if (length_squared(n) == 0) n = fan_normal(m, c, v);
        out.normals[v] = length_squared(n) > 0 ? normalize(n) : Vec3(0, 0, 1);
    }
    out.positions = std::move(m.positions);
    out.indices = std::move(m.indices);
    return out;
}

std::string edge_name(const Mesh& m, uint32_t h) {
    return fmt::format("edge ({}, {})", m.indices[h], m.indices[next(h)]);
}

// The input's twins, from its edges sorted by their two vertices; checks what the masks assume.
void find_twins(Mesh& m) {
    struct Entry {
        uint64_t key;
        uint32_t h;
    };
    std::vector<Entry> entries(m.indices.size());
    for (uint32_t h = 0; h < m.indices.size(); ++h) {
        const uint64_t a = m.indices[h], b = m.indices[next(h)];
        entries[h] = {std::min(a, b) << 32 | std::max(a, b), h};
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
        return x.key != y.key ? x.key < y.key : x.h < y.h;
    });
    m.twin.assign(m.indices.size(), kNone);
    for (size_t i = 0; i < entries.size();) {
        size_t j = i + 1;
        while (j < entries.size() && entries[j].key == entries[i].key) ++j;
        const uint32_t h = entries[i].h;
        if (j - i > 2)
            throw Error(fmt::format("loopsubdiv: {} is shared by {} triangles (a non-manifold "
                                    "mesh; at most 2 may share an edge)",
                                    edge_name(m, h), j - i));
        if (j - i == 2) {
            const uint32_t g = entries[i + 1].h;
            if (m.indices[h] == m.indices[g])
                throw Error(fmt::format("loopsubdiv: triangles {} and {} traverse {} in the same "
                                        "direction (the mesh is not consistently oriented)",
                                        h / 3, g / 3, edge_name(m, h)));
            m.twin[h] = g;
            m.twin[g] = h;
        }
        i = j;
    }
}

void check_indices(size_t vertex_count, const std::vector<uint32_t>& indices) {
    if (indices.size() % 3 != 0)
        throw Error(fmt::format("loopsubdiv: {} indices is not a multiple of 3", indices.size()));
    for (size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= vertex_count)
            throw Error(fmt::format("loopsubdiv: index {} of triangle {} is out of range (there "
                                    "are {} vertices)",
                                    indices[i], i / 3, vertex_count));
        const size_t first = i - i % 3;
        for (size_t j = first; j < i; ++j)
            if (indices[j] == indices[i])
                throw Error(
                    fmt::format("loopsubdiv: triangle {} uses vertex {} twice", i / 3, indices[i]));
    }
}

// Every vertex must be used, and its triangles must form one fan around it: the walk from its
// start half-edge then meets all of them.
void check_vertices(const Mesh& m, const Connectivity& c) {
    for (uint32_t v = 0; v < m.positions.size(); ++v) {
        if (c.faces[v] == 0)
            throw Error(fmt::format("loopsubdiv: vertex {} is used by no triangle", v));
        uint32_t seen = 1;
        for (uint32_t h = m.twin[prev(c.start[v])]; h != kNone && h != c.start[v];
             h = m.twin[prev(h)])
            if (++seen > c.faces[v]) break;
        if (seen != c.faces[v])
            throw Error(fmt::format("loopsubdiv: the triangles around vertex {} form more than one "
                                    "fan (a non-manifold vertex)",
                                    v));
    }
}

Mesh input_mesh(const std::vector<Vec3>& positions, const std::vector<uint32_t>& indices) {
    check_indices(positions.size(), indices);
    Mesh m{positions, indices, {}};
    find_twins(m);
    return m;
}

} // namespace

TriangleMesh loop_subdivide(const std::vector<Vec3>& positions,
                            const std::vector<uint32_t>& indices, int levels) {
    if (levels < 0) throw Error(fmt::format("loopsubdiv: levels must be >= 0, not {}", levels));
    // Every level quadruples the triangles; indices are 32-bit.
    if (double(indices.size()) * std::pow(4.0, levels) > double(kNone))
        throw Error(fmt::format("loopsubdiv: {} triangles at {} levels is more than 32-bit "
                                "indices can hold",
                                indices.size() / 3, levels));
    Mesh m = input_mesh(positions, indices);
    Connectivity c = connect(m);
    check_vertices(m, c);
    for (int level = 0; level < levels; ++level) {
        m = refine(m, c);
        c = connect(m);
    }
    return to_limit(std::move(m), c);
}

TriangleMesh loop_refine(const std::vector<Vec3>& positions, const std::vector<uint32_t>& indices) {
    const Mesh m = input_mesh(positions, indices);
    const Connectivity c = connect(m);
    check_vertices(m, c);
    Mesh r = refine(m, c);
    TriangleMesh out;
    out.positions = std::move(r.positions);
    out.indices = std::move(r.indices);
    return out;
}

TriangleMesh loop_limit(const std::vector<Vec3>& positions, const std::vector<uint32_t>& indices) {
    return loop_subdivide(positions, indices, 0);
}

} // namespace lumis
