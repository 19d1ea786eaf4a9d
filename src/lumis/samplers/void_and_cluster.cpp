#include "lumis/samplers/void_and_cluster.h"

#include <algorithm>
#include <cmath>

#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// The toroidal grid with its energy field, points added and removed one at a time.
class EnergyGrid {
  public:
    explicit EnergyGrid(int n)
        : n_(n), kernel_(size_t(n) * n), energy_(kernel_.size()), present_(kernel_.size()) {
        constexpr double sigma = 1.5;
        for (int dy = 0; dy < n; ++dy)
            for (int dx = 0; dx < n; ++dx) {
                const int tx = std::min(dx, n - dx), ty = std::min(dy, n - dy);
                kernel_[size_t(dy) * n + dx] =
                    std::exp(-double(tx * tx + ty * ty) / (2 * sigma * sigma));
            }
    }

    bool present(int cell) const { return present_[size_t(cell)] != 0; }
    void set(int cell, bool on) {
        present_[size_t(cell)] = on;
        const double sign = on ? 1 : -1;
        const int cx = cell % n_, cy = cell / n_;
        for (int y = 0; y < n_; ++y) {
            const int dy = (y - cy + n_) % n_;
            for (int x = 0; x < n_; ++x)
                energy_[size_t(y) * n_ + x] += sign * kernel_[size_t(dy) * n_ + (x - cx + n_) % n_];
        }
    }
    // The point of highest energy, and the empty cell of lowest energy.
    int tightest_cluster() const { return extreme(true); }
    int largest_void() const { return extreme(false); }

  private:
    int extreme(bool points) const {
        int best = -1;
        for (int c = 0; c < int(energy_.size()); ++c) {
            if (present(c) != points) continue;
            if (best < 0 || (points ? energy_[c] > energy_[best] : energy_[c] < energy_[best]))
                best = c;
        }
        return best;
    }

    int n_;
    std::vector<double> kernel_, energy_;
    std::vector<uint8_t> present_;
};

} // namespace

std::vector<uint16_t> void_and_cluster(int n) {
    if (n < 2 || n > 256) throw Error("void_and_cluster: the size must be in 2..256");
    const int cells = n * n;
    EnergyGrid grid(n);
    // 0. The initial set, relaxed.
    const int initial = std::max(1, cells / 10);
    Pcg32 rng(0x766f6964ULL, 1993);
    for (int placed = 0; placed < initial;) {
        const auto c = int(rng.next_u32() % uint32_t(cells));
        if (!grid.present(c)) grid.set(c, true), ++placed;
    }
    for (;;) {
        const int cluster = grid.tightest_cluster();
        grid.set(cluster, false);
        const int gap = grid.largest_void();
        grid.set(gap, true);
        if (gap == cluster) break;
    }
    std::vector<uint16_t> rank(static_cast<size_t>(cells));
    // 1. Down from the initial set, on a copy.
    EnergyGrid down = grid;
    for (int r = initial - 1; r >= 0; --r) {
        const int c = down.tightest_cluster();
        down.set(c, false);
        rank[size_t(c)] = uint16_t(r);
    }
    // 2. Up from it until full.
    for (int r = initial; r < cells; ++r) {
        const int c = grid.largest_void();
        grid.set(c, true);
        rank[size_t(c)] = uint16_t(r);
    }
    return rank;
}

const std::vector<uint16_t>& blue_noise_mask() {
    static const std::vector<uint16_t> mask = void_and_cluster(kBlueNoiseMaskSize);
    return mask;
}

} // namespace lumis
