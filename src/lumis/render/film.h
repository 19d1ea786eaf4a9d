// Film: per-pixel accumulation of the samples' weighted mean and its variance. Each camera sample
// counts for the pixel it was drawn for, with the weight w = f/p its filter sample gave it
// (render/filter.h: filter importance sampling), and the pixel is Σ w x / Σ w, as pbrt-v4's film
// computes it. Dividing by the weights' own sum (not by their expectation) makes a constant scene
// give a constant image for every filter, negative lobes (Mitchell) included.
//
// The variance of that ratio estimate is Σ w² (x − m)² / (Σ w)² · n/(n − 1) (the ratio
// estimator's linearised variance; with unit weights s²/n exactly). It is accumulated in double
// around the pixel's first sample value K, Σ w²(x − K)^k for k = 0, 1, 2, so that the expansion
// around the mean does not cancel the digits of a small variance on a large mean (the shifted
// data algorithm; Chan, Golub & LeVeque 1983).
//
// Optional technique channels keep the weighted mean of each technique's contribution (for MIS:
// light sampling and BSDF sampling); they sum to the pixel mean.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lumis/image/image.h"
#include "lumis/math/rgb.h"
#include "lumis/math/spectrum.h"
#include "lumis/math/wavelengths.h"
#include "lumis/samplers/sampler.h"
#include "lumis/scene/pixel_sensor.h"

namespace lumis {

inline constexpr int kMaxTechniques = 3;

// First-hit channels (arbitrary output variables), for denoisers and debugging: what the camera
// ray's first hit is, averaged over the pixel's samples like the image. Zero where it escapes.
//   albedo    the BSDF's directional albedo, estimated by the first direction's f|cos|/p
//   normal    the shading normal (render space = world axes)
//   depth     the distance from the camera
//   position  the hit point in world space
enum class Aov { albedo, normal, depth, position };
inline constexpr int kAovCount = 4;
// Names as on the command line; throws lumis::Error listing the valid ones on a typo.
Aov aov_from_name(std::string_view name);
std::string_view aov_name(Aov a);

// What one camera sample brings: the radiance estimate, its split by technique, and the first
// hit's channels.
struct SampleValue {
    Spectrum value;
    std::array<Spectrum, kMaxTechniques> techniques{};
    std::array<Rgb, kAovCount> aov{};

    // A technique's contribution counts in its channel and in the value.
    void add(int technique, Spectrum c) {
        techniques[technique] += c;
        value += c;
    }
};

class Film {
  public:
    Film(int width, int height, std::vector<std::string> technique_names = {},
         std::vector<Aov> aovs = {});

    // Only one thread adds to a given pixel at a time (tiles own their pixels). `weight` is the
    // filter's f/p for this sample (1 for the box filter).
    void add(PixelCoord p, const SampleValue& s, float weight = 1.0f,
             const SampledWavelengths& lambda = SampledWavelengths::rgb());
    // What the film makes of the radiance of each sample added from now on (its value and its
    // techniques' terms; the AOVs are not radiance): the scene's sensor, set by the renderer.
    void set_sensor(const PixelSensor& sensor) { sensor_ = sensor; }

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
    // One layer per AOV asked for, named as on the command line.
    std::vector<NamedLayer> aov_layers() const;
    // Pixels where samples were dropped, the first `max` in scanline order.
    std::vector<PixelCoord> pixels_with_dropped_samples(size_t max) const;
    const std::vector<std::string>& technique_names() const { return names_; }

  private:
    struct Pixel {
        uint64_t n = 0;
        uint32_t dropped = 0;
        double w = 0, w2 = 0;                        // Σ w, Σ w²
        std::array<double, 3> shift{};               // K: the first sample's value
        std::array<double, 3> sum{};                 // Σ w (x − K)
        std::array<double, 3> sum_w2{}, sum_w2_sq{}; // Σ w² (x − K), Σ w² (x − K)²
    };
    using TechniqueSums = std::array<double, 3>;
    size_t index(PixelCoord p) const { return size_t(p.y) * w_ + p.x; }

    int w_, h_;
    PixelSensor sensor_;
    std::vector<std::string> names_;
    std::vector<Pixel> px_;
    std::vector<TechniqueSums> technique_sums_; // names_.size() per pixel, only when asked for
    std::vector<Aov> aovs_;
    std::vector<TechniqueSums> aov_sums_; // aovs_.size() per pixel
    // The weighted means of `sums` (count per pixel), as an image.
    Image weighted_mean(const std::vector<TechniqueSums>& sums, size_t count, size_t which) const;
};

} // namespace lumis
