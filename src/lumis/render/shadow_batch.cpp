#include "lumis/render/shadow_batch.h"

#include <array>

#include "lumis/math/error.h"

namespace lumis {

namespace {

// Tests are grouped by light index modulo this: a stable counting sort, O(n) whatever the number
// of lights, and lights that share a bucket still come in runs.
constexpr uint32_t kGroupBuckets = 16;

// The order that puts the tests in runs of one group, keeping their order within a run.
void group_order(std::span<const ShadowTest> tests, std::vector<uint32_t>& order) {
    std::array<uint32_t, kGroupBuckets + 1> start{};
    for (const ShadowTest& t : tests) ++start[t.group % kGroupBuckets + 1];
    for (uint32_t b = 0; b < kGroupBuckets; ++b) start[b + 1] += start[b];
    order.resize(tests.size());
    for (uint32_t i = 0; i < tests.size(); ++i) order[start[tests[i].group % kGroupBuckets]++] = i;
}

} // namespace

void ShadowBatch::resolve(const Scene& scene, std::span<SampleValue> samples, TraceContext& ctx) {
    const size_t n = tests_.size();
    group_order(tests_, order_);
    rays_.resize(n);
    for (size_t k = 0; k < n; ++k) {
        rays_[k] = tests_[order_[k]].ray;
        ctx.record(rays_[k], RayKind::shadow);
    }
    traced_blocked_.resize(n);
    scene.occluded_batch(rays_, traced_blocked_, RayCoherence::coherent);
    blocked_.resize(n);
    for (size_t k = 0; k < n; ++k) blocked_[order_[k]] = traced_blocked_[k];

    for (size_t i = 0; i < n; ++i) {
        const ShadowTest& t = tests_[i];
        if (t.sample >= samples.size()) throw Error("shadow test for a sample outside the batch");
        if (!blocked_[i]) samples[t.sample].add(t.technique, t.contribution);
    }
    tests_.clear();
}

} // namespace lumis
