#include "lumis/scene/alpha_test.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "lumis/sampling/rng.h"

namespace lumis {

namespace {
uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }
} // namespace

float alpha_test_sample(const Ray& ray, float t) {
    const uint64_t h = hash_values(bits(ray.o.x), bits(ray.o.y), bits(ray.o.z), bits(ray.d.x),
                                   bits(ray.d.y), bits(ray.d.z), bits(t));
    return float(h >> 40) * 0x1p-24f;
}

bool AlphaTest::accept(const Ray& ray, const GeometryHit& hit) const {
    float a;
    if (alpha_->is_constant()) {
        a = alpha_->evaluate({});
    } else {
        SurfaceInteraction si;
        if (mesh_) {
            mesh_->interaction(hit.primitive_id, hit.u, hit.v, ray, hit.t, si);
            mesh_->parametrise(si);
        } else if (patches_) {
            patches_->interaction(hit.primitive_id, {hit.u, hit.v}, ray, hit.t, si);
            patches_->parametrise(si);
        } else {
            si = sphere_->interaction(ray, hit.t);
            sphere_->parametrise(si);
        }
        a = alpha_->evaluate(TextureEvalContext(si));
    }
    if (a >= 1) return true;
    if (a <= 0) return false;
    return alpha_test_sample(ray, hit.t) < a;
}

namespace {
// Barycentrics (b1, b2) of the projection of p onto triangle t, and how far outside the
// triangle they are (0 inside).
Vec2 barycentrics(const TriangleMesh& m, uint32_t t, Vec3 p, float& outside) {
    const Vec3 p0 = m.positions[m.indices[3 * t]], p1 = m.positions[m.indices[3 * t + 1]],
               p2 = m.positions[m.indices[3 * t + 2]];
    const Vec3 e1 = p1 - p0, e2 = p2 - p0, d = p - p0;
    const float a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), r1 = dot(d, e1), r2 = dot(d, e2);
    const float det = a * c - b * b;
    const Vec2 bc = det > 0 ? Vec2((c * r1 - b * r2) / det, (a * r2 - b * r1) / det) : Vec2(0, 0);
    outside = std::max({0.0f, -bc.x, -bc.y, bc.x + bc.y - 1});
    return bc;
}
} // namespace

SurfaceInteraction EmitterAlphaMask::at(const ShapeSample& s) const {
    SurfaceInteraction si;
    const Ray ray{s.p + s.n, -s.n}; // any ray reaching p: it only sets wo
    if (mesh_) {
        uint32_t best = first_;
        float best_out = INFINITY;
        Vec2 bc;
        for (uint32_t t = first_; t < first_ + count_; ++t) {
            float out;
            const Vec2 b = barycentrics(*mesh_, t, s.p, out);
            if (out < best_out) {
                best = t;
                best_out = out;
                bc = b;
            }
        }
        mesh_->interaction(best, bc.x, bc.y, ray, 1, si);
        mesh_->parametrise(si);
    } else if (patches_) {
        patches_->interaction(first_, patches_->uv_of(first_, s.p), ray, 1, si);
        patches_->parametrise(si);
    } else {
        si.p = s.p;
        si.ng = si.ns = s.n;
        sphere_->parametrise(si);
    }
    return si;
}

bool EmitterAlphaMask::masked(const ShapeSample& s) const {
    const float a =
        alpha_->is_constant() ? alpha_->evaluate({}) : alpha_->evaluate(TextureEvalContext(at(s)));
    if (a >= 1) return false;
    if (a <= 0) return true;
    const uint64_t h = hash_values(bits(s.p.x), bits(s.p.y), bits(s.p.z));
    return float(h >> 40) * 0x1p-24f > a;
}

} // namespace lumis
