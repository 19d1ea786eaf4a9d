#include "lumis/scene/alpha_test.h"

#include <bit>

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

} // namespace lumis
