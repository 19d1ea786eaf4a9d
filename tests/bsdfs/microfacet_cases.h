// The case matrix shared by microfacet_test.cpp and conductor_test.cpp: every (distribution,
// VndfMethod) pair the code defines × outgoing direction (near the normal, 45°, grazing 85°) ×
// roughness (0.01, 0.1, 0.5, 1 isotropic and one anisotropic pair).
#pragma once

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lumis/bsdfs/microfacet.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis::microfacet_cases {

struct Method {
    MicrofacetType type;
    VndfMethod method;
};
inline const Method kMethods[] = {
    {MicrofacetType::ggx, VndfMethod::full},      {MicrofacetType::ggx, VndfMethod::heitz},
    {MicrofacetType::ggx, VndfMethod::caps},      {MicrofacetType::ggx, VndfMethod::bounded},
    {MicrofacetType::beckmann, VndfMethod::full}, {MicrofacetType::beckmann, VndfMethod::heitz},
};
inline constexpr float kThetaO[] = {2.0f, 45.0f, 85.0f};
struct Alpha {
    float x, y;
};
inline constexpr Alpha kAlphas[] = {
    {0.01f, 0.01f}, {0.1f, 0.1f}, {0.5f, 0.5f}, {1.0f, 1.0f}, {0.15f, 0.6f}};

struct Case {
    Method m;
    float theta_o_deg, phi_o_deg;
    Alpha alpha;
    int index;
    MicrofacetDistribution distribution() const {
        return MicrofacetDistribution(m.type, alpha.x, alpha.y, m.method);
    }
    std::string name() const {
        std::string s = fmt::format("{}_{}_t{}_a{}_{}", microfacet_type_name(m.type),
                                    vndf_method_name(m.method), theta_o_deg, alpha.x, alpha.y);
        for (char& ch : s)
            if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        return s;
    }
};

inline std::vector<Case> all_cases() {
    std::vector<Case> cases;
    int k = 0;
    for (const Method& m : kMethods)
        for (float t : kThetaO)
            for (const Alpha& a : kAlphas) {
                // φo varies from case to case, so that anisotropy meets wo at many azimuths.
                cases.push_back({m, t, std::fmod(23.0f + 67.0f * float(k), 360.0f), a, k});
                ++k;
            }
    return cases;
}

inline Vec3 direction_deg(double theta_deg, double phi_deg) {
    const double t = theta_deg * stats::kPiD / 180, p = phi_deg * stats::kPiD / 180;
    return {float(std::sin(t) * std::cos(p)), float(std::sin(t) * std::sin(p)), float(std::cos(t))};
}

inline std::string case_name(const ::testing::TestParamInfo<int>& info) {
    return all_cases()[info.param].name();
}

} // namespace lumis::microfacet_cases
