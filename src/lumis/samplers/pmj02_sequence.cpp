// The pmj02 construction; see pmj02_sequence.h.
#include "lumis/samplers/pmj02_sequence.h"

#include <bit>
#include <string>

#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// The top `bits` bits of a 32-bit fixed-point value (0 for none).
uint32_t top(uint32_t v, int bits) { return bits == 0 ? 0 : v >> (32 - bits); }

// One flag per elementary interval of 2^m points, for every shape j = 0 … m (2^−j wide,
// 2^−(m−j) high): interval (a, b) of shape j, a the top j bits of x and b the top m − j of y.
class ElementaryIntervals {
  public:
    ElementaryIntervals(int m, const std::vector<Pmj02Point>& points)
        : m_(m), flags_(size_t(m + 1) << m) {
        for (const Pmj02Point& p : points) mark(p);
    }
    int m() const { return m_; }
    bool occupied(int j, uint32_t a, uint32_t b) const { return flags_[index(j, a, b)] != 0; }
    void mark(Pmj02Point p) {
        for (int j = 0; j <= m_; ++j) flags_[index(j, top(p.x, j), top(p.y, m_ - j))] = 1;
    }

  private:
    size_t index(int j, uint32_t a, uint32_t b) const {
        return (size_t(j) << m_) | (size_t(a) << (m_ - j)) | b;
    }
    int m_;
    std::vector<uint8_t> flags_;
};

// The top `bits` bits of x and of y: the square a new point must fall in.
struct Subquadrant {
    uint32_t x, y;
    int bits;
};

// The m-bit values of one coordinate below `prefix` (its top `bits` bits) whose interval at
// every level l = bits + 1 … m is free, `free(l, v)` saying whether the l-bit value v is: the
// walk down the tree of intervals of pmj02_sequence.h, breadth first, into `values`.
template <typename Free>
void valid_values(uint32_t prefix, int bits, int m, Free free, std::vector<uint32_t>& values,
                  std::vector<uint32_t>& scratch) {
    values.assign(1, prefix);
    for (int l = bits + 1; l <= m; ++l) {
        scratch.clear();
        for (uint32_t v : values)
            for (uint32_t child : {2 * v, 2 * v + 1})
                if (free(l, child)) scratch.push_back(child);
        values.swap(scratch);
    }
    // Cannot happen (pmj02_sequence.h proves a free child always exists); a guard, not a path.
    if (values.empty()) throw Error("pmj02: no free elementary interval (a construction bug)");
}

// One value of `values`, uniformly (multiply-shift: the bias is below 2^−26 for ≤ 64 values).
uint32_t choose(const std::vector<uint32_t>& values, Pcg32& rng) {
    return values[size_t((uint64_t(rng.next_u32()) * values.size()) >> 32)];
}

// A point in subquadrant `s` uniform over the positions that keep every elementary interval of
// 2^m points occupied at most once, then marked in `intervals`.
class Placer {
  public:
    Placer(ElementaryIntervals& intervals, Pcg32& rng) : intervals_(intervals), rng_(rng) {}

    Pmj02Point place(Subquadrant s) {
        const int m = intervals_.m();
        // Shape l > s.bits in x: its top m − l ≤ s.bits bits of y are the subquadrant's.
        valid_values(
            s.x, s.bits, m,
            [&](int l, uint32_t a) {
                return !intervals_.occupied(l, a, s.y >> (s.bits - (m - l)));
            },
            xs_, scratch_);
        valid_values(
            s.y, s.bits, m,
            [&](int l, uint32_t b) {
                return !intervals_.occupied(m - l, s.x >> (s.bits - (m - l)), b);
            },
            ys_, scratch_);
        const uint32_t x = choose(xs_, rng_), y = choose(ys_, rng_);
        // Uniform below the 2^−m strata.
        const Pmj02Point p{(x << (32 - m)) | (rng_.next_u32() >> m),
                           (y << (32 - m)) | (rng_.next_u32() >> m)};
        intervals_.mark(p);
        return p;
    }

  private:
    ElementaryIntervals& intervals_;
    Pcg32& rng_;
    std::vector<uint32_t> xs_, ys_, scratch_;
};

// N = 4^k points → 2N: point N + i diagonally opposite point i in point i's cell (2^−k).
void extend_even(std::vector<Pmj02Point>& points, Pcg32& rng) {
    const auto n = uint32_t(points.size());
    const int m = std::countr_zero(n) + 1, bits = (m + 1) / 2; // m = 2k + 1, k + 1 bits
    ElementaryIntervals intervals(m, points);
    Placer placer(intervals, rng);
    for (uint32_t i = 0; i < n; ++i) {
        const Pmj02Point p = points[i];
        points.push_back(placer.place({top(p.x, bits) ^ 1u, top(p.y, bits) ^ 1u, bits}));
    }
}

// 2N = 2 · 4^k points → 4N: the two empty subquadrants of point i's cell (i < N) go to points
// 2N + i and 3N + i, which one first at random.
void extend_odd(std::vector<Pmj02Point>& points, Pcg32& rng) {
    const auto n = uint32_t(points.size());
    const int m = std::countr_zero(n) + 1, bits = m / 2; // m = 2k + 2, k + 1 bits
    ElementaryIntervals intervals(m, points);
    Placer placer(intervals, rng);
    const uint32_t cells = n / 2;
    std::vector<uint8_t> flip_x(cells);
    for (uint32_t i = 0; i < cells; ++i) {
        const Pmj02Point p = points[i];
        flip_x[i] = uint8_t(rng.next_u32() >> 31);
        const uint32_t x = top(p.x, bits) ^ flip_x[i], y = top(p.y, bits) ^ (1u - flip_x[i]);
        points.push_back(placer.place({x, y, bits}));
    }
    for (uint32_t i = 0; i < cells; ++i) {
        const Pmj02Point p = points[i];
        const uint32_t x = top(p.x, bits) ^ (1u - flip_x[i]), y = top(p.y, bits) ^ flip_x[i];
        points.push_back(placer.place({x, y, bits}));
    }
}

} // namespace

std::vector<Pmj02Point> pmj02_sequence(uint32_t count, uint64_t seed) {
    if (!std::has_single_bit(count) || count > (1u << 16))
        throw Error("pmj02: " + std::to_string(count) +
                    " points requested; a power of two up to 65536 is needed");
    Pcg32 rng(hash_values(seed, 0x706d6a3032ULL), hash_values(seed, 1));
    std::vector<Pmj02Point> points;
    points.reserve(count);
    points.push_back({rng.next_u32(), rng.next_u32()}); // the first point: anywhere
    while (points.size() < count) {
        if (std::countr_zero(points.size()) % 2 == 0)
            extend_even(points, rng);
        else
            extend_odd(points, rng);
    }
    return points;
}

} // namespace lumis
