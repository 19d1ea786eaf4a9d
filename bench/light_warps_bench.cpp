// ns per sample of the light-sampling warps (sampling/spherical_triangle.h, spherical_rectangle.h,
// bilinear.h, projected_solid_angle.h), beside the area warp sample_uniform_triangle they
// compete with. The lights are those of tests/sampling/spherical_polygons.h's first cases: a
// triangle and a unit square about 1 away, the receiver's normal tilted toward them.
#include <benchmark/benchmark.h>

#include "lumis/sampling/bilinear.h"
#include "lumis/sampling/projected_solid_angle.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/spherical_rectangle.h"
#include "lumis/sampling/spherical_triangle.h"
#include "lumis/sampling/warp.h"

namespace {

using namespace lumis;

const Vec3 kA(-0.5f, -0.4f, 1.0f), kB(0.7f, -0.2f, 1.3f), kC(0.1f, 0.8f, 0.9f);
const Vec3 kS(-0.5f, -0.5f, 1.0f), kEx(1, 0, 0), kEy(0, 1, 0);
const Vec3 kN = normalize(Vec3(1.5f, 0, 1));

// Runs f on a fresh uniform u per iteration; the RNG's own cost is BM_Rng's.
template <class F>
void run(benchmark::State& state, F f) {
    Pcg32 rng;
    for (auto _ : state) {
        const Vec2 u(rng.next_float(), rng.next_float());
        benchmark::DoNotOptimize(f(u));
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_Rng(benchmark::State& state) {
    run(state, [](Vec2 u) { return u; });
}
BENCHMARK(BM_Rng);

void BM_UniformTriangle(benchmark::State& state) {
    // With the point and its direction, as a light sampled by area needs them.
    run(state, [](Vec2 u) {
        const Vec3 b = sample_uniform_triangle(u);
        return normalize(b.x * kA + b.y * kB + b.z * kC);
    });
}
BENCHMARK(BM_UniformTriangle);

void BM_SphericalTriangle(benchmark::State& state) {
    run(state, [](Vec2 u) { return sample_spherical_triangle(kA, kB, kC, u); });
}
BENCHMARK(BM_SphericalTriangle);

void BM_SphericalTrianglePdf(benchmark::State& state) {
    run(state, [](Vec2 u) {
        return spherical_triangle_pdf(kA, kB, kC,
                                      normalize(kA + u.x * (kB - kA) + u.x * u.y * (kC - kB)));
    });
}
BENCHMARK(BM_SphericalTrianglePdf);

void BM_InvertSphericalTriangle(benchmark::State& state) {
    run(state, [](Vec2 u) {
        return invert_spherical_triangle(kA, kB, kC,
                                         normalize(kA + u.x * (kB - kA) + u.x * u.y * (kC - kB)));
    });
}
BENCHMARK(BM_InvertSphericalTriangle);

void BM_SphericalRectangle(benchmark::State& state) {
    run(state, [](Vec2 u) { return sample_spherical_rectangle(kS, kEx, kEy, u); });
}
BENCHMARK(BM_SphericalRectangle);

void BM_InvertSphericalRectangle(benchmark::State& state) {
    run(state, [](Vec2 u) {
        return invert_spherical_rectangle(kS, kEx, kEy, normalize(kS + u.x * kEx + u.y * kEy));
    });
}
BENCHMARK(BM_InvertSphericalRectangle);

void BM_Bilinear(benchmark::State& state) {
    const BilinearWeights w = {0.2f, 0.2f, 0.9f, 0.5f};
    run(state, [&](Vec2 u) { return sample_bilinear(u, w); });
}
BENCHMARK(BM_Bilinear);

void BM_ProjectedSphericalTriangle(benchmark::State& state) {
    run(state, [](Vec2 u) { return sample_projected_spherical_triangle(kA, kB, kC, kN, u); });
}
BENCHMARK(BM_ProjectedSphericalTriangle);

void BM_ProjectedSphericalTrianglePdf(benchmark::State& state) {
    run(state, [](Vec2 u) {
        return projected_spherical_triangle_pdf(
            kA, kB, kC, kN, normalize(kA + u.x * (kB - kA) + u.x * u.y * (kC - kB)));
    });
}
BENCHMARK(BM_ProjectedSphericalTrianglePdf);

void BM_ProjectedSphericalRectangle(benchmark::State& state) {
    run(state, [](Vec2 u) { return sample_projected_spherical_rectangle(kS, kEx, kEy, kN, u); });
}
BENCHMARK(BM_ProjectedSphericalRectangle);

void BM_ProjectedSphericalRectanglePdf(benchmark::State& state) {
    run(state, [](Vec2 u) {
        return projected_spherical_rectangle_pdf(kS, kEx, kEy, kN,
                                                 normalize(kS + u.x * kEx + u.y * kEy));
    });
}
BENCHMARK(BM_ProjectedSphericalRectanglePdf);

} // namespace
