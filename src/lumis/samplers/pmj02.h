// The pmj02 sampler: progressive multi-jittered (0, 2) sequences (Christensen, Kensler &
// Kilpatrick 2018) from a pool of sets generated at start-up by pmj02_sequence.h, one set (and
// one permutation and digital shift of it) per (pixel, request), each sample an O(1) lookup
// (pbrt-v4's PMJ02BNSampler has the same shape, over precomputed tables of pmj02bn).
//
// A request at dimension d of sample i of pixel p, with h = hash(hash(seed, p), d):
// - set (hash(seed, p) + d + ⌊i / kPmj02SetSize⌋) mod kPmj02Sets: the requests of one sample
//   that start less than kPmj02Sets dimensions apart read different sets, and indices past
//   kPmj02SetSize move on to another set;
// - index: i keeps its "level" [2^l, 2^(l+1)) and is permuted inside it by h (Burley's index
//   shuffle on its l low bits). pmj02 is progressive, not a (0, 2)-sequence: its prefixes are
//   nets but other aligned blocks need not be (pmj02_sequence_test.cpp), so a permutation must
//   map each prefix of 2^m onto that prefix; this one does, while two requests that share a set
//   take its points in different orders;
// - value: both coordinates xored by a digital shift hashed from h, which maps every elementary
//   interval onto one of the same shape, so every prefix of 2^m samples of every request is a
//   (0, m, 2)-net, and makes each point uniform.
// The pool is built once per seed and shared by the clones (start-up cost: bench/, BM_Pmj02Pool).
#pragma once

#include <memory>
#include <vector>

#include "lumis/samplers/indexed_sampler.h"
#include "lumis/samplers/pmj02_sequence.h"

namespace lumis {

inline constexpr uint32_t kPmj02Sets = 16;
inline constexpr uint32_t kPmj02SetSize = 4096; // a power of two

class Pmj02Sampler final : public IndexedSampler<Pmj02Sampler> {
    friend IndexedSampler<Pmj02Sampler>;

  public:
    explicit Pmj02Sampler(uint64_t seed);

    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<Pmj02Sampler>(*this);
    }
    std::string describe() const override;

    // Set `set` of the pool (for tests).
    const Pmj02Point* set(uint32_t set) const {
        return pool_->data() + size_t(set) * kPmj02SetSize;
    }

  protected:
    float sample1d(uint32_t dimension) const;
    Vec2 sample2d(uint32_t dimension) const;

  private:
    Pmj02Point point(uint32_t dimension) const; // fixed point, bits.h

    uint64_t seed_;
    std::shared_ptr<const std::vector<Pmj02Point>> pool_; // kPmj02Sets × kPmj02SetSize
};

} // namespace lumis
