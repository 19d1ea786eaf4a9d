// The pmj02 sampler: progressive (0, 2)-sequences from a pool of sets built at start-up, one set
// (and one shuffle and digital shift of it) per (pixel, request), each sample an O(1) lookup
// (pbrt-v4's PMJ02BNSampler has the same shape, over precomputed tables).
//
// Progressive multi-jittered (0, 2) sequences (Christensen, Kensler & Kilpatrick 2018) are
// sequences whose every prefix of 2^m points is a (0, m, 2)-net, each point uniform in its
// finest stratum. The sets of the pool are built by lumis by the second route the brief allows,
// not by Christensen et al.'s construction: Owen-scrambled, index-shuffled Sobol' dimensions 0
// and 1 (sobol_02.h), which have exactly that property (they measure Owen-scrambled Sobol'
// converging like pmj02). So this sampler draws from the same distribution as padded-sobol with
// owen; what it shows is the pool: the scrambling hashes are paid once per set, at start-up,
// not at every sample. (pmj02's blue-noise "best candidate" variant is not built.)
//
// A request at dimension d of pixel p takes set hash(seed, p, d) mod kPmj02Sets, shuffles the
// index within the set (Burley's shuffle keeps each aligned prefix a net) and xors both
// coordinates by a hashed digital shift (which maps nets to nets and an Owen scrambling to
// another one), so that pixels sharing a set do not share points. Indices past
// kPmj02SetSize move on to another set.
#pragma once

#include <memory>
#include <vector>

#include "lumis/samplers/indexed_sampler.h"
#include "lumis/samplers/sobol_02.h"

namespace lumis {

inline constexpr uint32_t kPmj02Sets = 16;
inline constexpr uint32_t kPmj02SetSize = 4096; // a power of two

class Pmj02Sampler final : public IndexedSampler {
  public:
    explicit Pmj02Sampler(uint64_t seed);

    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<Pmj02Sampler>(*this);
    }
    std::string describe() const override;

  protected:
    float sample1d(uint32_t dimension) const override;
    Vec2 sample2d(uint32_t dimension) const override;

  private:
    Sobol02Point point(uint32_t dimension) const; // fixed point, bits.h

    uint64_t seed_;
    std::shared_ptr<const std::vector<Sobol02Point>> pool_; // kPmj02Sets × kPmj02SetSize
};

} // namespace lumis
