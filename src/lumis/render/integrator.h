// Integrator interface: what the renderer drives. The renderer hands over a batch of camera
// samples (one tile's pixels at one sample index, their rays already generated) and gets back
// each sample's value; how the integrator traces them is its own affair (the path integrator
// traces each bounce of the batch as one Embree stream).
//
// The sampler: each camera sample is stream (pixel, index) of the sampler. A batched integrator
// resumes a sample at its own dimension (start_pixel_sample(pixel, index, dimension)) whenever
// it returns to it; li() gets a sampler already positioned after the camera's dimensions and
// draws on in order. Both see the same numbers, so the two give the same value bit for bit.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lumis/math/ray.h"
#include "lumis/render/film.h"
#include "lumis/render/trace_context.h"
#include "lumis/samplers/sampler.h"
#include "lumis/scene/scene.h"

namespace lumis {

struct CameraSample {
    Ray ray; // in render space
    PixelCoord pixel;
    uint32_t index; // the sample index within the pixel
    // The sample's wavelengths: drawn from the sampler in spectral mode (renderer.h).
    SampledWavelengths lambda = SampledWavelengths::rgb();
};

class Integrator {
  public:
    virtual ~Integrator() = default;

    // Per-thread scratch, reused from batch to batch.
    struct Workspace {
        virtual ~Workspace() = default;
    };
    virtual std::unique_ptr<Workspace> make_workspace() const = 0;

    // The value of every camera sample of a batch; `first_dimension` is where the camera's
    // dimensions end.
    virtual void li_batch(const Scene& scene, std::span<const CameraSample> samples,
                          uint32_t first_dimension, Sampler& sampler, Workspace& ws,
                          std::span<SampleValue> values, TraceContext& ctx) const = 0;
    // One camera ray on its own, the sampler positioned after the camera's dimensions.
    virtual SampleValue li(const Scene& scene, const Ray& ray, Sampler& sampler,
                           TraceContext& ctx) const = 0;

    // Names of the film's technique channels this integrator fills (may be empty).
    virtual std::vector<std::string> technique_names() const { return {}; }
    virtual std::string describe() const = 0;
};

} // namespace lumis
