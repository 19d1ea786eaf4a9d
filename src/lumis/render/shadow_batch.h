// Deferred shadow rays. A light sample's term f·Li·w·|cos θ|/p is known before its shadow ray is
// traced; the ray only decides whether it counts: the visibility factor V(x, y) of the estimator.
// So the integrator files each term here with its ray, and the renderer answers a tile's worth at
// once. Grouped by light, the rays of a group leave nearby points toward one light: coherent
// enough for Embree to trace them as packets, faster than one by one. (pbrt-v4's wavefront
// integrator defers its shadow rays the same way.)
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lumis/math/ray.h"
#include "lumis/render/film.h"
#include "lumis/render/trace_context.h"
#include "lumis/scene/scene.h"

namespace lumis {

struct ShadowTest {
    Ray ray;
    Spectrum contribution; // added to the sample if nothing blocks the ray
    uint32_t sample;       // the camera sample's index in the batch
    int technique;         // the film channel it counts in
    uint32_t group;        // tests of one group are traced side by side (the light's index)
};

class ShadowBatch {
  public:
    void add(const ShadowTest& test) { tests_.push_back(test); }
    size_t size() const { return tests_.size(); }

    // Traces every shadow ray, adds each unblocked contribution to samples[test.sample], and
    // empties the batch. Contributions are added in the order the tests came, so a sample's sum
    // does not depend on the grouping or on the other samples in the batch.
    void resolve(const Scene& scene, std::span<SampleValue> samples, TraceContext& ctx);

  private:
    std::vector<ShadowTest> tests_;
    // Scratch, kept to avoid allocating per batch: the tests in traced (grouped) order, their
    // rays, and the answers in traced order and in the tests' order.
    std::vector<uint32_t> order_;
    std::vector<Ray> rays_;
    std::vector<uint8_t> traced_blocked_, blocked_;
};

} // namespace lumis
