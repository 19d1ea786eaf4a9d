// Sampler: the source of every random number an estimator uses.
//
// A render asks for sample `index` of pixel `pixel` with start_pixel_sample(), then draws
// dimensions in order: get_pixel2d() for the position inside the pixel (dimensions 0 and 1),
// then get1d()/get2d() as the integrator needs them (the order is written down once, in
// render/path_integrator.h). A value depends only on (seed, pixel, sample index, dimension) —
// never on the thread or the tile order — so an image is bit-identical for any thread count and
// one pixel can be re-rendered alone. Samplers are cheap to copy: each thread clones its own.
//
// start_pixel_sample(pixel, index, dimension) resumes a sample at a given dimension, as if the
// dimensions before it had been drawn (pbrt-v4's StartPixelSample has the same third argument).
// The renderer uses it to draw every camera position of a tile first, trace those rays together,
// and then the path integrator comes back to each sample at each vertex of its path, at the
// dimension that vertex starts at (or, cheaper, resumes where the sample's previous vertex
// stopped: save() and resume()).
//
// How requests consume dimensions. Dimensions number the *slots* of a sample: get1d() takes one
// (d), get2d() takes two (d and d + 1) as ONE request. A sampler serves each request as a whole
// from a source it chooses for that request, keyed by the request's first dimension d: a padded
// sampler (padded-sobol, pmj02, zsobol, stratified, cmj, bluenoise) gives every 2D request its
// own freshly scrambled (0, 2) pair or n × n jitter, so a 2D request never straddles two of its
// pairs; a global sequence (sobol, halton) reads its dimensions d and d + 1. Because one counter
// numbers both kinds, a path vertex starts at a dimension known in advance whatever kinds of
// requests came before it (render/path_integrator.h writes the layout once), and
// start_pixel_sample(pixel, index, d) must only be given a d at which a request starts.
//
// prepare(spp, width, height) is called by the renderer before a render, on the sampler it then
// clones for each thread: global sequences (sobol, halton, zsobol) spread one sequence over the
// image and stratified samplers split each dimension into spp strata. Sample indices must be
// below spp. A sampler that cannot use spp as given (stratified wants a square, the base-2
// samplers a power of two) rounds as its spp_warning() says; the command line prints that once.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "lumis/math/vec.h"

namespace lumis {

struct PixelCoord {
    int x = 0, y = 0;
};

class Sampler {
  public:
    virtual ~Sampler() = default;

    // Samples per pixel and the image size of the coming render (see above). The default suits
    // samplers that need neither (independent).
    virtual void prepare(int spp, int width, int height) { (void)spp, (void)width, (void)height; }
    // Empty, or what this sampler will do with an spp it cannot use as given (a rounding).
    virtual std::string spp_warning(int spp) const {
        (void)spp;
        return {};
    }

    virtual void start_pixel_sample(PixelCoord pixel, uint32_t index, uint32_t dimension = 0) = 0;

    // Where the current sample stands, for a sampler whose position fits in two words: save()
    // hands it out and resume() continues the sample exactly there, with the values
    // start_pixel_sample(pixel, index, dimension) would give, without starting the sample over.
    // The path integrator keeps one per path between two vertices (render/path_integrator.h). A
    // sampler that cannot save returns nullopt and is resumed by start_pixel_sample.
    struct State {
        uint64_t words[2] = {};
    };
    virtual std::optional<State> save() const { return std::nullopt; }
    virtual void resume(const State& state) { (void)state; }

    virtual float get1d() = 0;
    virtual Vec2 get2d() = 0;
    // The film position inside the pixel, in [0,1)^2. A separate call so that samplers with
    // structure (stratified, Sobol', …) can give the pixel its best-distributed dimensions.
    virtual Vec2 get_pixel2d() = 0;
    // The number of dimensions get_pixel2d() takes. The camera counts them among its own
    // (Camera::sample_dimensions), after which the integrator's start.
    static constexpr uint32_t kPixelDimensions = 2;

    virtual std::unique_ptr<Sampler> clone() const = 0;
    virtual std::string describe() const = 0;
};

} // namespace lumis
