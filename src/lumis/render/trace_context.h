// What a render thread keeps about the rays it traces: their count, for the ray rate, and
// optionally every ray itself, for the raw-Embree benchmark to replay.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/math/ray.h"

namespace lumis {

// The renderer traces each kind in batches of its own: camera and shadow rays as coherent
// streams, BSDF rays as incoherent ones.
enum class RayKind : uint8_t { camera, bsdf, shadow };

struct TracedRay {
    Ray ray;
    RayKind kind;
};

struct TraceContext {
    uint64_t rays = 0;
    std::vector<TracedRay>* log = nullptr;

    void record(const Ray& ray, RayKind kind) {
        ++rays;
        if (log) log->push_back({ray, kind});
    }
};

} // namespace lumis
