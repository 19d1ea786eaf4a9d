// Film: per-pixel accumulation of the samples' mean and variance with a box pixel filter (each
// sample counts for the pixel it falls in, with equal weight). Mean and variance use Welford's
// online update in double (Welford 1962; Knuth TAOCP vol. 2, 4.2.2), which stays accurate over
// millions of samples where the naive Σx² − (Σx)²/n cancels catastrophically.
//
// Optional technique channels keep the mean of each technique's weighted contribution (for MIS:
// light sampling and BSDF sampling); they sum to the pixel mean.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lumis/image/image.h"
#include "lumis/math/spectrum.h"
#include "lumis/samplers/sampler.h"

namespace lumis {

inline constexpr int kMaxTechniques = 3;

// What one camera sample brings: the radiance estimate and its split by technique.
struct SampleValue {
    Spectrum value;
    std::array<Spectrum, kMaxTechniques> techniques{};

    // A technique's contribution counts in its channel and in the value.
    void add(int technique, Spectrum c) {
        techniques[technique] += c;
        value += c;
    }
};

class Film {
  public:
    Film(int width, int height, std::vector<std::string> technique_names = {});

    // Only one thread adds to a given pixel at a time (tiles own their pixels).
    void add(PixelCoord p, const SampleValue& s);

    int width() const { return w_; }
    int height() const { return h_; }
    uint64_t samples(PixelCoord p) const { return px_[index(p)].n; }
    uint64_t total_samples() const;
    // Samples that came out NaN or infinite and were dropped (a bug upstream, reported).
    uint64_t dropped_samples() const;

    Image mean() const;
    // Variance of each pixel's mean estimate, s²/n (s² the unbiased sample variance): the
    // expected squared error of that pixel. 0 where a pixel has fewer than two samples.
    Image variance_of_mean() const;
    std::vector<NamedLayer> technique_layers() const;
    const std::vector<std::string>& technique_names() const { return names_; }

  private:
    struct Pixel {
        uint64_t n = 0;
        uint32_t dropped = 0;
        std::array<double, 3> mean{}, m2{};
    };
    using TechniqueSums = std::array<double, 3>;
    size_t index(PixelCoord p) const { return size_t(p.y) * w_ + p.x; }

    int w_, h_;
    std::vector<std::string> names_;
    std::vector<Pixel> px_;
    std::vector<TechniqueSums> technique_sums_; // names_.size() per pixel, only when asked for
};

} // namespace lumis
