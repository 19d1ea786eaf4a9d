#include "lumis/samplers/point_sets.h"
#include "lumis/samplers/samplers.h"

#include <algorithm>
#include <cmath>

#include "lumis/math/error.h"
#include "lumis/math/names.h"
#include "lumis/samplers/best_candidate.h"
#include "lumis/samplers/lloyd_relaxation.h"
#include "lumis/samplers/poisson_disk.h"
#include "lumis/samplers/radical_inverse.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// A function's static, not a namespace-scope constant: the registry below is built on first use,
// which may come from another file's static initializer (a benchmark's registration), before
// this file's constants are constructed.
const NameTable<Randomize>& randomize_names() {
    static const NameTable<Randomize> names("randomization", {{"none", Randomize::none},
                                                              {"permute", Randomize::permute},
                                                              {"xor", Randomize::xor_shift},
                                                              {"owen", Randomize::owen}});
    return names;
}

// A double in [0, 1) as a float below 1 (rounding to nearest could give 1.0f).
float unit_float(double v) { return std::min(float(v), 0x1.fffffep-1f); }

// The seed of a set that has no dimensions: each dimension pair is its own set.
uint64_t dims_seed(const PointSetRequest& r) { return hash_values(r.seed, r.dims[0], r.dims[1]); }

std::vector<Vec2> independent_points(const PointSetRequest& r) {
    Pcg32 rng(dims_seed(r), 0x1d);
    std::vector<Vec2> points(r.n);
    for (Vec2& p : points) p = {rng.next_float(), rng.next_float()};
    return points;
}

// Jittered sampling: one uniform point in each cell of an nx × ny grid, nx · ny = N.
std::vector<Vec2> stratified_points(const PointSetRequest& r) {
    uint32_t nx = uint32_t(std::ceil(std::sqrt(double(r.n))));
    while (r.n % nx != 0) ++nx;
    const uint32_t ny = r.n / nx;
    Pcg32 rng(dims_seed(r), 0x57);
    std::vector<Vec2> points(r.n);
    for (uint32_t k = 0; k < r.n; ++k)
        points[k] = {unit_float((k % nx + rng.next_double()) / nx),
                     unit_float((k / nx + rng.next_double()) / ny)};
    return points;
}

std::vector<Vec2> halton_points(const PointSetRequest& r) {
    const uint32_t bx = kPrimes[size_t(r.dims[0])], by = kPrimes[size_t(r.dims[1])];
    // Each dimension its own seed, so the two scrambles are independent.
    const uint64_t sx = hash_values(r.seed, r.dims[0]), sy = hash_values(r.seed, r.dims[1]);
    std::vector<Vec2> points(r.n);
    switch (*r.randomize) {
    case Randomize::permute: {
        const DigitPermutations px(bx, sx), py(by, sy);
        for (uint32_t i = 0; i < r.n; ++i)
            points[i] = {unit_float(scrambled_radical_inverse(i, px)),
                         unit_float(scrambled_radical_inverse(i, py))};
        break;
    }
    case Randomize::owen:
        for (uint32_t i = 0; i < r.n; ++i)
            points[i] = {unit_float(owen_scrambled_radical_inverse(bx, i, sx)),
                         unit_float(owen_scrambled_radical_inverse(by, i, sy))};
        break;
    default:
        for (uint32_t i = 0; i < r.n; ++i)
            points[i] = {unit_float(radical_inverse(bx, i)), unit_float(radical_inverse(by, i))};
    }
    return points;
}

template <typename Randomizer>
std::vector<Vec2> sobol_with(const PointSetRequest& r, Randomizer rx, Randomizer ry) {
    std::vector<Vec2> points(r.n);
    for (uint32_t i = 0; i < r.n; ++i)
        points[i] = {sobol_sample(i, r.dims[0], rx), sobol_sample(i, r.dims[1], ry)};
    return points;
}

std::vector<Vec2> sobol_points(const PointSetRequest& r) {
    const auto sx = uint32_t(hash_values(r.seed, r.dims[0])),
               sy = uint32_t(hash_values(r.seed, r.dims[1]));
    switch (*r.randomize) {
    case Randomize::xor_shift:
        return sobol_with(r, XorRandomizer{sx}, XorRandomizer{sy});
    case Randomize::owen:
        return sobol_with(r, FastOwenRandomizer{sx}, FastOwenRandomizer{sy});
    default:
        return sobol_with(r, NoRandomizer{}, NoRandomizer{});
    }
}

struct Entry {
    PointSetInfo info;
    int max_dimensions; // 0: the set has no dimensions of its own (any dims pick a seed)
    std::function<std::vector<Vec2>(const PointSetRequest&)> generate;
};

// A renderer sampler of the registry in samplers.h, with every randomization it accepts there
// (its default first), so that each choice --randomize offers the renderer can be measured here.
Entry renderer_sampler(std::string_view name, std::string_view description) {
    std::vector<Randomize> randomizations;
    for (const std::string& r : sampler_randomizations(name))
        randomizations.push_back(parse_randomize(r));
    return {{name, description, std::move(randomizations)},
            kSobolDimensions,
            [name](const PointSetRequest& r) {
                const std::string randomize =
                    r.randomize ? std::string(randomize_name(*r.randomize)) : "";
                return sampler_point_set(
                    [&](uint64_t seed) { return make_sampler(name, randomize, seed); })(r);
            }};
}

const std::vector<Entry>& entries() {
    using R = Randomize;
    static const std::vector<Entry> table = {
        {{"independent", "uniform random points (PCG32)", {}}, 0, independent_points},
        {{"stratified", "jittered grid, one point per cell", {}}, 0, stratified_points},
        {{"halton", "Halton, bases kPrimes[i], kPrimes[j]", {R::owen, R::permute, R::none}},
         kPrimeCount,
         halton_points},
        {{"sobol", "Sobol' (Joe-Kuo), dimensions i, j", {R::owen, R::xor_shift, R::none}},
         kSobolDimensions,
         sobol_points},
        {{"poisson", "Poisson disk by dart throwing, rho = 0.7", {}},
         0,
         [](const PointSetRequest& r) { return poisson_disk(r.n, dims_seed(r)).points; }},
        {{"best-candidate", "Mitchell's best candidate", {}},
         0,
         [](const PointSetRequest& r) { return best_candidate(r.n, dims_seed(r)); }},
        {{"lloyd", "8 Lloyd iterations from random", {}},
         0,
         [](const PointSetRequest& r) { return lloyd_relaxation(r.n, dims_seed(r)); }},
        // The renderer's samplers, one pixel's samples as the set (samplers.h).
        renderer_sampler("lhs", "the renderer's Latin hypercube sampler"),
        renderer_sampler("cmj", "the renderer's correlated multi-jittered sampler (Kensler)"),
        renderer_sampler("padded-sobol", "the renderer's padded Sobol' sampler"),
        renderer_sampler("pmj02", "the renderer's pmj02 sampler (a pool of (0,2) sequences)"),
        renderer_sampler("zsobol", "the renderer's ZSobol sampler, pixel (0, 0)"),
        renderer_sampler("bluenoise", "the renderer's blue-noise sampler, pixel (0, 0)"),
    };
    return table;
}

const Entry& find(std::string_view name) {
    std::string names;
    for (const Entry& e : entries()) {
        if (e.info.name == name) return e;
        names += (names.empty() ? "" : ", ") + std::string(e.info.name);
    }
    throw Error("unknown point set '" + std::string(name) + "' (expected " + names + ")");
}

// The request with its randomization filled in, or an Error saying what is wrong with it.
PointSetRequest checked(const Entry& e, PointSetRequest r) {
    if (r.n == 0) throw Error("a point set needs at least one point");
    const int limit = e.max_dimensions > 0 ? e.max_dimensions : 1 << 20;
    for (int d : r.dims)
        if (d < 0 || d >= limit)
            throw Error(std::string(e.info.name) + ": dimension " + std::to_string(d) +
                        " out of range [0, " + std::to_string(limit) + ")");
    if (e.max_dimensions > 0 && r.dims[0] == r.dims[1])
        throw Error(std::string(e.info.name) + ": the two dimensions must differ");
    const auto& allowed = e.info.randomizations;
    if (allowed.empty()) {
        if (r.randomize)
            throw Error(std::string(e.info.name) + " is random by construction: no --randomize");
        return r;
    }
    if (!r.randomize) r.randomize = allowed.front();
    if (std::find(allowed.begin(), allowed.end(), *r.randomize) == allowed.end()) {
        std::string names;
        for (Randomize a : allowed)
            names += (names.empty() ? "" : ", ") + std::string(randomize_name(a));
        throw Error(std::string(e.info.name) + " cannot be randomized by '" +
                    std::string(randomize_name(*r.randomize)) + "' (expected " + names + ")");
    }
    return r;
}

} // namespace

Randomize parse_randomize(std::string_view name) { return randomize_names().parse(name); }
std::string_view randomize_name(Randomize r) { return randomize_names().name(r); }

const std::vector<PointSetInfo>& point_set_infos() {
    static const std::vector<PointSetInfo> infos = [] {
        std::vector<PointSetInfo> v;
        for (const Entry& e : entries()) v.push_back(e.info);
        return v;
    }();
    return infos;
}

PointSetGenerator make_point_set(std::string_view name) {
    const Entry& e = find(name);
    return [&e](const PointSetRequest& r) { return e.generate(checked(e, r)); };
}

uint64_t seed_of_set(uint64_t seed, uint32_t r) { return hash_values(seed, r, 0x5e75); }

PointSetGenerator sampler_point_set(SamplerFactory make) {
    return [make = std::move(make)](const PointSetRequest& r) {
        if (r.n == 0) throw Error("a point set needs at least one point");
        if (r.dims[1] != r.dims[0] + 1 || r.dims[0] < 0)
            throw Error("a sampler's 2D request takes two consecutive dimensions i, i+1");
        const std::unique_ptr<Sampler> sampler = make(r.seed);
        sampler->prepare(int(r.n), 1, 1); // N samples of a one-pixel image
        std::vector<Vec2> points(r.n);
        for (uint32_t i = 0; i < r.n; ++i) {
            sampler->start_pixel_sample({0, 0}, i, uint32_t(r.dims[0]));
            points[i] = sampler->get2d();
        }
        return points;
    };
}

} // namespace lumis
