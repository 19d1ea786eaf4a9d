#include "lumis/sampling/projected_solid_angle.h"

#include <cmath>

namespace lumis {

namespace {
float abs_cos(Vec3 n, Vec3 v) { return std::abs(dot(n, normalize(v))); }
} // namespace

BilinearWeights spherical_triangle_cos_weights(Vec3 a, Vec3 b, Vec3 c, Vec3 n) {
    const float wb = abs_cos(n, b);
    return {wb, wb, abs_cos(n, a), abs_cos(n, c)};
}

BilinearWeights spherical_rectangle_cos_weights(Vec3 s, Vec3 ex, Vec3 ey, Vec3 n) {
    return {abs_cos(n, s), abs_cos(n, s + ex), abs_cos(n, s + ey), abs_cos(n, s + ex + ey)};
}

std::optional<SphericalTriangleSample> sample_projected_spherical_triangle(Vec3 a, Vec3 b, Vec3 c,
                                                                           Vec3 n, Vec2 u) {
    const BilinearWeights w = spherical_triangle_cos_weights(a, b, c, n);
    const Vec2 v = sample_bilinear(u, w);
    auto s = sample_spherical_triangle(a, b, c, v);
    if (!s) return std::nullopt;
    s->pdf *= bilinear_pdf(v, w);
    if (!(s->pdf > 0)) return std::nullopt; // a corner whose weight is 0
    return s;
}

float projected_spherical_triangle_pdf(Vec3 a, Vec3 b, Vec3 c, Vec3 n, Vec3 w) {
    const float pdf = spherical_triangle_pdf(a, b, c, w);
    if (pdf == 0) return 0;
    return pdf * bilinear_pdf(*invert_spherical_triangle(a, b, c, w),
                              spherical_triangle_cos_weights(a, b, c, n));
}

std::optional<SphericalRectangleSample>
sample_projected_spherical_rectangle(Vec3 s, Vec3 ex, Vec3 ey, Vec3 n, Vec2 u) {
    const BilinearWeights w = spherical_rectangle_cos_weights(s, ex, ey, n);
    const Vec2 v = sample_bilinear(u, w);
    auto r = sample_spherical_rectangle(s, ex, ey, v);
    if (!r) return std::nullopt;
    r->pdf *= bilinear_pdf(v, w);
    if (!(r->pdf > 0)) return std::nullopt;
    return r;
}

float projected_spherical_rectangle_pdf(Vec3 s, Vec3 ex, Vec3 ey, Vec3 n, Vec3 w) {
    const float pdf = spherical_rectangle_pdf(s, ex, ey, w);
    if (pdf == 0) return 0;
    return pdf * bilinear_pdf(*invert_spherical_rectangle(s, ex, ey, w),
                              spherical_rectangle_cos_weights(s, ex, ey, n));
}

} // namespace lumis
