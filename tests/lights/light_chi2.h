// The chi-square of an area light's sample_li against a pdf, seen from one receiver, on a sphere
// grid over the cap of directions that holds the light's outline (given by points on it), so the
// cells are small where the light is. Shared by the polygon and disk lights' tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/lights/diffuse_area_light.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/stats/sphere_chi2.h"

namespace lumis::test {

// The grid around the direction to `centre`, over the cap that holds every outline point.
inline stats::SphereChi2Config cap_grid(const Receiver& ref, Vec3 centre,
                                        const std::vector<Vec3>& outline, uint64_t seed) {
    stats::SphereChi2Config cfg;
    cfg.seed = seed;
    const Vec3 axis = normalize(centre - ref.p);
    cfg.frame = Frame(axis);
    double cap = 0;
    for (Vec3 v : outline)
        cap = std::max(cap,
                       std::acos(std::clamp(double(dot(normalize(v - ref.p), axis)), -1.0, 1.0)));
    cfg.theta_max = std::min(1.05 * cap, stats::kPiD);
    // The pdfs are normalized exactly, but their support ends at the outline, which crosses
    // cells at every angle: the adaptive quadrature stops at its region budget there with
    // ∫pdf ≈ 1 − 5e-5, which the lost cell would read as some 50 missing samples. A fitted scale
    // within 1e-4 forgives that (stats/sphere_chi2.h); check the pdf's integral on its own.
    cfg.normalization_slack = 1e-4;
    return cfg;
}

// sample_li's pdf is pdf_li's at the direction it returns, but for a direction on the very
// outline that rounding moves a float step off it, where pdf_li is 0: a few in a million.
inline stats::SphereChi2Result light_chi2(const DiffuseAreaLight& l, const Receiver& ref,
                                          const stats::DirectionPdf& pdf,
                                          const stats::SphereChi2Config& cfg) {
    const SampledWavelengths rgb = SampledWavelengths::rgb();
    int mismatches = 0;
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float) -> std::optional<Vec3> {
            const auto ls = l.sample_li(ref, u, rgb);
            if (!ls) return std::nullopt;
            if (!(std::abs(ls->pdf - l.pdf_li(ref, ls->wi)) <= 1e-4f * ls->pdf)) ++mismatches;
            return ls->wi;
        },
        pdf, cfg);
    EXPECT_LE(mismatches, 3);
    return r;
}

} // namespace lumis::test
