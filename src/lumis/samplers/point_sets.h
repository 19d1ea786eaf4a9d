// Point sets for the point-set lab (`lumis points`): N points in [0, 1)², made by name.
//
// A generator is a function (request → points). The request says how many points, the seed of
// the randomization, which two dimensions of a multi-dimensional sequence to project onto (Halton:
// indices into kPrimes, so dims 0,1 are bases 2 and 3; Sobol': Joe–Kuo dimensions), and how to
// randomize it. The registry (point_set_infos, make_point_set) is the one place names are mapped.
//
//   independent     PCG32 uniform points (plain Monte Carlo)
//   stratified      jittered nx × ny grid, nx the smallest divisor of N that is ≥ √N (a square
//                   N gives √N × √N, 2^m gives 2^⌈m/2⌉ × 2^⌊m/2⌋, a prime N degenerates to strips)
//   halton          radical inverses in bases kPrimes[i], kPrimes[j]; owen (default) | permute |
//   none sobol           Sobol' dimensions i, j; owen (default, fast_owen_scramble) | xor | none
//   poisson         dart throwing, toroidal (poisson_disk.h)
//   best-candidate  Mitchell's best-candidate points, toroidal (best_candidate.h)
//   lloyd           Lloyd relaxation from random points, toroidal (lloyd_relaxation.h)
//
// The sets without dimensions (independent, stratified and the blue-noise sets) hash the dims
// into their seed, so each dimension pair is a different set. Each set r of a study of M sets is
// the generator at seed hash(seed, r) (seed_of_set).
//
// Adding a renderer Sampler (samplers/sampler.h) to the registry: sampler_point_set() wraps one
// as a generator — point i is sample i of pixel (0, 0) started at dimension dims[0], its get2d()
// (the sampler decides which dimension pair a 2D request lands on; dims[1] must be dims[0] + 1).
// Such an entry accepts every randomization the renderer's registry accepts for that sampler.
// The entry then reads, in point_sets.cpp's table,
//     {"pmj02", sampler_point_set([](uint64_t seed) { return std::make_unique<Pmj02Sampler>(seed);
//     })}
// and, once the Sampler interface is told the sample count before the render (issue 9), the
// wrapper tells it N samples per pixel of a 1×1 image first.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lumis/math/vec.h"
#include "lumis/samplers/sampler.h"

namespace lumis {

enum class Randomize { none, permute, xor_shift, owen };

// "none", "permute", "xor", "owen"; parse throws lumis::Error listing them.
Randomize parse_randomize(std::string_view name);
std::string_view randomize_name(Randomize r);

struct PointSetRequest {
    uint32_t n = 0;
    uint64_t seed = 0;
    std::array<int, 2> dims = {0, 1};
    // Only for the sets that list randomizations (PointSetInfo); nullopt: the set's default.
    std::optional<Randomize> randomize;
};

using PointSetGenerator = std::function<std::vector<Vec2>(const PointSetRequest&)>;

struct PointSetInfo {
    std::string_view name;
    std::string_view description;
    std::vector<Randomize> randomizations; // the ones it accepts, default first; empty: none
};

// Every registered set, in the order of the table.
const std::vector<PointSetInfo>& point_set_infos();

// The generator of `name` (throws lumis::Error listing the names). It checks the request
// (n ≥ 1, dims in range, a randomization the set accepts) and throws lumis::Error otherwise.
PointSetGenerator make_point_set(std::string_view name);

// The seed of set r of a study of several randomizations.
uint64_t seed_of_set(uint64_t seed, uint32_t r);

// A Sampler as a point set: see the file comment.
using SamplerFactory = std::function<std::unique_ptr<Sampler>(uint64_t seed)>;
PointSetGenerator sampler_point_set(SamplerFactory make);

} // namespace lumis
