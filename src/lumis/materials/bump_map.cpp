#include "lumis/materials/bump_map.h"

#include <cmath>

#include "lumis/math/error.h"

namespace lumis {

namespace {

struct ShadingTangents {
    Vec3 dpdu, dpdv;
};

ShadingTangents shading_tangents(const SurfaceInteraction& si) {
    if (si.ns == si.ng) return {si.dpdu, si.dpdv};
    const Vec3 ss = si.dpdu - si.ns * dot(si.ns, si.dpdu);
    const Vec3 ts = cross(si.ns, si.dpdu);
    if (length_squared(ts) == 0) return {si.dpdu, si.dpdv};
    return {ss, ts};
}

// The interaction with a new unit shading normal n (turned toward ng) and tangents.
SurfaceInteraction with_shading(const SurfaceInteraction& si, Vec3 n, Vec3 dpdu, Vec3 dpdv) {
    SurfaceInteraction out = si;
    if (!(length_squared(n) > 0) || !std::isfinite(n.x + n.y + n.z)) return out;
    out.ns = dot(n, si.ng) < 0 ? -n : n;
    out.dpdu = dpdu;
    out.dpdv = dpdv;
    return out;
}

} // namespace

SurfaceInteraction bump_mapped(const SurfaceInteraction& si, const FloatTexture& displacement) {
    const ShadingTangents t = shading_tangents(si);
    const TextureEvalContext ctx(si);
    TextureEvalContext shifted = ctx;
    // Half the footprint's extent in u, or pbrt-v4's fallback step without a footprint.
    const float du = 0.5f * (std::abs(ctx.dudx) + std::abs(ctx.dudy)) > 0
                         ? 0.5f * (std::abs(ctx.dudx) + std::abs(ctx.dudy))
                         : 0.0005f;
    shifted.p = ctx.p + t.dpdu * du;
    shifted.uv = ctx.uv + Vec2(du, 0);
    const float u_displace = displacement.evaluate(shifted);
    const float dv = 0.5f * (std::abs(ctx.dvdx) + std::abs(ctx.dvdy)) > 0
                         ? 0.5f * (std::abs(ctx.dvdx) + std::abs(ctx.dvdy))
                         : 0.0005f;
    shifted.p = ctx.p + t.dpdv * dv;
    shifted.uv = ctx.uv + Vec2(0, dv);
    const float v_displace = displacement.evaluate(shifted);
    const float d = displacement.evaluate(ctx);
    const Vec3 dpdu = t.dpdu + si.ns * ((u_displace - d) / du) + si.dndu * d;
    const Vec3 dpdv = t.dpdv + si.ns * ((v_displace - d) / dv) + si.dndv * d;
    return with_shading(si, normalize(cross(dpdu, dpdv)), dpdu, dpdv);
}

SurfaceInteraction normal_mapped(const SurfaceInteraction& si, const TextureFile& normal_map) {
    const ShadingTangents t = shading_tangents(si);
    const Rgb c = normal_map.rgb({si.uv.x, 1 - si.uv.y});
    const Vec3 local = normalize(Vec3(2 * c.r - 1, 2 * c.g - 1, 2 * c.b - 1));
    // The frame x = ∂p/∂u, z = n (pbrt-v4's Frame::FromXZ).
    const Vec3 x = normalize(t.dpdu), z = si.ns, y = cross(z, x);
    const Vec3 n = normalize(x * local.x + y * local.y + z * local.z);
    const float ulen = length(t.dpdu), vlen = length(t.dpdv);
    const Vec3 dpdu = normalize(t.dpdu - n * dot(n, t.dpdu)) * ulen;
    const Vec3 dpdv = normalize(cross(n, dpdu)) * vlen;
    return with_shading(si, n, dpdu, dpdv);
}

BumpMappedMaterial::BumpMappedMaterial(std::shared_ptr<const Material> material,
                                       std::shared_ptr<const FloatTexture> displacement,
                                       std::shared_ptr<const TextureFile> normal_map)
    : material_(std::move(material)), displacement_(std::move(displacement)),
      normal_map_(std::move(normal_map)) {
    if (!displacement_ && !normal_map_)
        throw Error("a bump-mapped material needs a displacement texture or a normal map");
}

ShadingPoint BumpMappedMaterial::shade(const SurfaceInteraction& si,
                                       const SampledWavelengths& lambda,
                                       ScratchBuffer& scratch) const {
    if (!material_) return {nullptr, si.ns};
    const SurfaceInteraction bumped =
        normal_map_ ? normal_mapped(si, *normal_map_) : bump_mapped(si, *displacement_);
    return material_->shade(bumped, lambda, scratch);
}

std::string BumpMappedMaterial::describe() const {
    return (material_ ? material_->describe() : std::string("black")) +
           (normal_map_ ? ", normal-mapped (" + normal_map_->path() + ")" : ", bump-mapped");
}

} // namespace lumis
