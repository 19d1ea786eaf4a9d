// What a render thread keeps about the rays it traces: their count, for the ray rate, and
// optionally every ray itself, for the raw-Embree benchmark to replay.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/math/ray.h"

namespace lumis {

struct TracedRay {
    Ray ray;
    bool shadow;
};

struct TraceContext {
    uint64_t rays = 0;
    std::vector<TracedRay>* log = nullptr;

    void record(const Ray& ray, bool shadow) {
        ++rays;
        if (log) log->push_back({ray, shadow});
    }
};

} // namespace lumis
