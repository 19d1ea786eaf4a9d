// MIS heuristics (sampling/mis.h): the weights of two techniques sum to 1 at every sample (the
// condition for an unbiased MIS estimator), specific values from Veach's definitions, zero
// weight for a technique that cannot produce the sample, and the name registry.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/sampling/mis.h"

namespace lumis {
namespace {

using mis::Heuristic;
const Heuristic kAll[] = {Heuristic::balance, Heuristic::power, Heuristic::maximum,
                          Heuristic::cutoff};

std::string name_of(Heuristic h) { return std::string(mis::heuristic_name(h)); }

// pdfs spanning 1e-8 … 1e8, including exact ties and near-ties around the cutoff threshold.
std::vector<float> pdf_values() {
    std::vector<float> v;
    for (int e = -8; e <= 8; ++e)
        for (float m : {1.0f, 2.5f, 7.0f}) v.push_back(m * std::pow(10.0f, float(e)));
    v.push_back(0.1f);
    v.push_back(0.10000001f);
    v.push_back(0.09999999f);
    return v;
}

TEST(Mis, WeightsOfTwoTechniquesSumToOne) {
    const std::vector<float> ps = pdf_values();
    const int counts[] = {1, 2, 4, 7};
    for (Heuristic h : kAll)
        for (float pa : ps)
            for (float pb : ps)
                for (int na : counts)
                    for (int nb : counts) {
                        const float a = na * pa, b = nb * pb;
                        const float wa = mis::weight(h, a, b), wb = mis::weight(h, b, a);
                        ASSERT_GE(wa, 0.0f);
                        ASSERT_LE(wa, 1.0f);
                        ASSERT_NEAR(wa + wb, 1.0f, 1e-6f)
                            << name_of(h) << ": w(" << a << ", " << b << ") = " << wa << ", w(" << b
                            << ", " << a << ") = " << wb;
                    }
}

TEST(Mis, EqualPdfsSplitEvenly) {
    for (Heuristic h : kAll)
        for (float p : {1e-8f, 1.0f, 3.7f, 1e8f})
            EXPECT_FLOAT_EQ(mis::weight(h, p, p), 0.5f) << name_of(h);
}

TEST(Mis, SpecificValues) {
    EXPECT_FLOAT_EQ(mis::weight(Heuristic::balance, 1, 3), 0.25f);
    EXPECT_FLOAT_EQ(mis::weight(Heuristic::balance, 3, 1), 0.75f);
    EXPECT_FLOAT_EQ(mis::weight(Heuristic::power, 1, 3), 0.1f); // 1 / (1 + 9)
    EXPECT_FLOAT_EQ(mis::weight(Heuristic::power, 3, 1), 0.9f);
    EXPECT_EQ(mis::weight(Heuristic::maximum, 1, 3), 0.0f);
    EXPECT_EQ(mis::weight(Heuristic::maximum, 3, 1), 1.0f);
    // Cutoff, α = 0.1: below α·max a technique is dropped; otherwise balance among the rest.
    ASSERT_FLOAT_EQ(mis::kCutoffAlpha, 0.1f);
    EXPECT_EQ(mis::weight(Heuristic::cutoff, 1, 20), 0.0f);
    EXPECT_EQ(mis::weight(Heuristic::cutoff, 20, 1), 1.0f);
    EXPECT_FLOAT_EQ(mis::weight(Heuristic::cutoff, 5, 10), 1.0f / 3.0f);
    EXPECT_FLOAT_EQ(mis::weight(Heuristic::cutoff, 10, 5), 2.0f / 3.0f);
    // Count scaling is the caller's: weight(h, n_a p_a, n_b p_b). Two samples of a at p = 1
    // against one of b at p = 2 is a tie.
    EXPECT_FLOAT_EQ(mis::weight(Heuristic::balance, 2 * 1.0f, 1 * 2.0f), 0.5f);
    // The power heuristic does not overflow for huge pdfs (squares of 1e30 overflow float).
    EXPECT_FLOAT_EQ(mis::weight(Heuristic::power, 1e30f, 3e30f), 0.1f);
}

TEST(Mis, TechniqueThatCannotSampleHasZeroWeight) {
    for (Heuristic h : kAll)
        for (float p : {1e-8f, 0.5f, 1.0f, 1e8f}) {
            EXPECT_EQ(mis::weight(h, 0.0f, p), 0.0f) << name_of(h);
            EXPECT_EQ(mis::weight(h, p, 0.0f), 1.0f) << name_of(h); // the other cannot: all mine
        }
    for (Heuristic h : kAll) EXPECT_EQ(mis::weight(h, 0.0f, 0.0f), 0.0f) << name_of(h);
}

TEST(Mis, NamesRoundTrip) {
    for (Heuristic h : kAll) EXPECT_EQ(mis::heuristic_from_name(mis::heuristic_name(h)), h);
    EXPECT_EQ(mis::heuristic_from_name("balance"), Heuristic::balance);
    EXPECT_EQ(mis::heuristic_from_name("power"), Heuristic::power);
    EXPECT_EQ(mis::heuristic_from_name("max"), Heuristic::maximum);
    EXPECT_EQ(mis::heuristic_from_name("maximum"), Heuristic::maximum);
    EXPECT_EQ(mis::heuristic_from_name("cutoff"), Heuristic::cutoff);
}

TEST(Mis, UnknownNameThrowsAndListsTheValidNames) {
    for (const char* bad : {"balanse", "", "Power", "maxi"}) {
        try {
            mis::heuristic_from_name(bad);
            ADD_FAILURE() << "no exception for '" << bad << "'";
        } catch (const Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(std::string("'") + bad + "'"), std::string::npos) << what;
            for (const char* valid : {"balance", "power", "max", "cutoff"})
                EXPECT_NE(what.find(valid), std::string::npos) << what;
        }
    }
}

// A delta technique (infinite density) takes the whole weight against a finite one, and the
// finite one gets 0 — for every heuristic. (The header says a delta technique has weight 1;
// callers usually skip MIS for it, but the weights must still be a partition of unity.)
TEST(Mis, InfinitePdfAgainstFinite) {
    const float inf = std::numeric_limits<float>::infinity();
    for (Heuristic h : kAll) {
        EXPECT_EQ(mis::weight(h, inf, 2.0f), 1.0f) << name_of(h);
        EXPECT_EQ(mis::weight(h, 2.0f, inf), 0.0f) << name_of(h);
    }
}

} // namespace
} // namespace lumis
