#include "lumis/textures/texture_mapping.h"

#include <cmath>

namespace lumis {

TextureMapping2D TextureMapping2D::uv(float su, float sv, float du, float dv) {
    TextureMapping2D m;
    m.su_ = su;
    m.sv_ = sv;
    m.du_ = du;
    m.dv_ = dv;
    return m;
}

TextureMapping2D TextureMapping2D::spherical(const Transform& texture_from_render) {
    TextureMapping2D m;
    m.kind_ = Kind::spherical;
    m.texture_from_render_ = texture_from_render;
    return m;
}

TextureMapping2D TextureMapping2D::cylindrical(const Transform& texture_from_render) {
    TextureMapping2D m = spherical(texture_from_render);
    m.kind_ = Kind::cylindrical;
    return m;
}

TextureMapping2D TextureMapping2D::planar(const Transform& texture_from_render, Vec3 v1, Vec3 v2,
                                          float ds, float dt) {
    TextureMapping2D m = spherical(texture_from_render);
    m.kind_ = Kind::planar;
    m.v1_ = v1;
    m.v2_ = v2;
    m.du_ = ds;
    m.dv_ = dt;
    return m;
}

TexCoord2D TextureMapping2D::map(const TextureEvalContext& ctx) const {
    TexCoord2D c;
    if (kind_ == Kind::uv) {
        c.st = {su_ * ctx.uv.x + du_, sv_ * ctx.uv.y + dv_};
        c.dsdx = su_ * ctx.dudx;
        c.dsdy = su_ * ctx.dudy;
        c.dtdx = sv_ * ctx.dvdx;
        c.dtdy = sv_ * ctx.dvdy;
        return c;
    }
    const Vec3 p = texture_from_render_.point(ctx.p);
    const Vec3 dpdx = texture_from_render_.vector(ctx.dpdx);
    const Vec3 dpdy = texture_from_render_.vector(ctx.dpdy);
    // The gradients ∂s/∂p, ∂t/∂p of each mapping turn the footprint into (s, t) derivatives.
    Vec3 dsdp, dtdp;
    const float x2y2 = p.x * p.x + p.y * p.y;
    switch (kind_) {
    case Kind::spherical: {
        const Vec3 d = normalize(p);
        float phi = std::atan2(d.y, d.x);
        if (phi < 0) phi += 2 * kPi;
        c.st = {safe_acos(d.z) * kInvPi, phi * kInv2Pi};
        const float r = std::sqrt(x2y2);
        dsdp = Vec3(-p.y, p.x, 0) / (2 * kPi * x2y2);
        dtdp = Vec3(p.x * p.z / r, p.y * p.z / r, -r) / (kPi * (x2y2 + p.z * p.z));
        break;
    }
    case Kind::cylindrical:
        c.st = {(kPi + std::atan2(p.y, p.x)) * kInv2Pi, p.z};
        dsdp = Vec3(-p.y, p.x, 0) / (2 * kPi * x2y2);
        dtdp = Vec3(0, 0, 1);
        break;
    default: // planar
        c.st = {du_ + dot(p, v1_), dv_ + dot(p, v2_)};
        dsdp = v1_;
        dtdp = v2_;
        break;
    }
    if (ctx.dpdx == Vec3{} && ctx.dpdy == Vec3{}) return c; // no footprint (and no 0/0 at the axis)
    c.dsdx = dot(dsdp, dpdx);
    c.dsdy = dot(dsdp, dpdy);
    c.dtdx = dot(dtdp, dpdx);
    c.dtdy = dot(dtdp, dpdy);
    return c;
}

} // namespace lumis
