// The chi-square of a BSDF's sample() against its pdf() at one outgoing direction, on a grid the
// caller chooses (a cap around the lobe, or the whole sphere for transmission): the one harness
// every BSDF test calls, and the same checks each time — the p-value against the file's α, no
// direction of non-unit length, no invalid value.
#pragma once

#include <optional>

#include <gtest/gtest.h>

#include "lumis/bsdfs/bsdf.h"
#include "lumis/sampling/stats/sphere_chi2.h"

namespace lumis::test {

inline void expect_sample_follows_pdf(const Bsdf& b, Vec3 wo, const stats::SphereChi2Config& cfg,
                                      double alpha) {
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float ue) -> std::optional<Vec3> {
            const auto s = b.sample(wo, ue, u);
            return s ? std::optional<Vec3>(s->wi) : std::nullopt;
        },
        [&](Vec3 wi) { return b.pdf(wo, wi); }, cfg);
    EXPECT_GT(r.p_value, alpha) << b.describe() << "\n" << r.message;
    EXPECT_EQ(r.non_unit, 0) << r.message;
    EXPECT_EQ(r.invalid, 0) << r.message;
}

} // namespace lumis::test
