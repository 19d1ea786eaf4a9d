#include "lumis/samplers/point_spectrum.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lumis/math/error.h"

namespace lumis {

Periodogram::Periodogram(int size) : size_(size), sum_(size_t(size) * size_t(size)) {
    if (size < 2 || size % 2 != 0) throw Error("the frequency grid needs an even size >= 2");
}

double Periodogram::at(int kx, int ky) const {
    const int h = size_ / 2;
    return sets_ == 0 ? 0 : sum_[size_t(ky + h) * size_t(size_) + size_t(kx + h)] / sets_;
}

namespace {

// table[k] = exp(−2πi (k − h) v), k = 0 … count − 1, by rotating the first value by
// exp(−2πi v) each step. In double: 2h rotations lose about 2h · 1e−16, nothing.
void rotation_table(double v, int h, int count, float* re, float* im) {
    const double a = 2 * std::numbers::pi * v;
    double c = std::cos(a * h), s = std::sin(a * h); // exp(−2πi (−h) v) = exp(+2πi h v)
    const double wc = std::cos(a), ws = -std::sin(a);
    for (int k = 0; k < count; ++k) {
        re[k] = float(c), im[k] = float(s);
        const double nc = c * wc - s * ws;
        s = c * ws + s * wc;
        c = nc;
    }
}

} // namespace

void Periodogram::add(std::span<const Vec2> points, std::span<const float> weights) {
    if (!weights.empty() && weights.size() != points.size())
        throw Error("a weighted periodogram needs one weight per point");
    auto weight = [&](size_t j) { return weights.empty() ? 1.0f : weights[j]; };
    const int h = size_ / 2, columns = size_ + 1, rows = h + 1; // kx ∈ [−h, h], ky ∈ [−h, 0]
    // Points are processed in blocks whose tables stay in cache; each block's sum is added to
    // the complex coefficients in double.
    constexpr size_t kBlock = 64;
    std::vector<double> fre(size_t(rows) * columns), fim(size_t(rows) * columns);
    std::vector<float> xre(kBlock * columns), xim(kBlock * columns), yre(kBlock * rows),
        yim(kBlock * rows), are(columns), aim(columns);
    for (size_t first = 0; first < points.size(); first += kBlock) {
        const size_t count = std::min(kBlock, points.size() - first);
        for (size_t j = 0; j < count; ++j) {
            rotation_table(points[first + j].x, h, columns, &xre[j * columns], &xim[j * columns]);
            rotation_table(points[first + j].y, h, rows, &yre[j * rows], &yim[j * rows]);
        }
        for (int r = 0; r < rows; ++r) {
            std::fill(are.begin(), are.end(), 0.0f);
            std::fill(aim.begin(), aim.end(), 0.0f);
            for (size_t j = 0; j < count; ++j) {
                const float w = weight(first + j);
                const float cr = w * yre[j * rows + r], ci = w * yim[j * rows + r];
                const float* tr = &xre[j * columns];
                const float* ti = &xim[j * columns];
                for (int k = 0; k < columns; ++k) { // vectorised: (tr + i ti)(cr + i ci)
                    are[k] += tr[k] * cr - ti[k] * ci;
                    aim[k] += tr[k] * ci + ti[k] * cr;
                }
            }
            for (int k = 0; k < columns; ++k) {
                fre[size_t(r) * columns + k] += are[k];
                fim[size_t(r) * columns + k] += aim[k];
            }
        }
    }
    // P(k) = |F(k)|²/Σw² on rows ky ≤ 0, and P(−k) = P(k) for the rows above. All weights 0:
    // no power anywhere (rather than 0/0).
    double n = 0;
    for (size_t j = 0; j < points.size(); ++j) n += double(weight(j)) * weight(j);
    if (n == 0) n = 1;
    for (int r = 0; r < rows; ++r)
        for (int k = 0; k < columns; ++k) {
            const size_t f = size_t(r) * columns + k;
            const double power = (fre[f] * fre[f] + fim[f] * fim[f]) / n;
            const int kx = k - h, ky = r - h;
            if (kx < h) sum_[size_t(ky + h) * size_ + size_t(kx + h)] += power;
            if (ky < 0 && -ky < h && -kx >= -h && -kx < h)
                sum_[size_t(-ky + h) * size_ + size_t(-kx + h)] += power;
        }
    ++sets_;
}

std::vector<RadialBin> radial_power(const Periodogram& p) {
    const int h = p.size() / 2;
    std::vector<RadialBin> bins(size_t(std::max(h - 1, 0)));
    std::vector<double> sum(bins.size()), sum2(bins.size());
    for (int ky = -h; ky < h; ++ky)
        for (int kx = -h; kx < h; ++kx) {
            const int r = int(std::lround(std::hypot(double(kx), double(ky))));
            if (r < 1 || r >= h) continue;
            const double v = p.at(kx, ky);
            sum[size_t(r - 1)] += v;
            sum2[size_t(r - 1)] += v * v;
            ++bins[size_t(r - 1)].frequencies;
        }
    for (size_t b = 0; b < bins.size(); ++b) {
        RadialBin& bin = bins[b];
        bin.radius = double(b + 1);
        bin.power = sum[b] / bin.frequencies;
        // The sample variance over the annulus (n − 1 in the denominator).
        const double var =
            (sum2[b] - bin.frequencies * bin.power * bin.power) / std::max(bin.frequencies - 1, 1);
        bin.anisotropy_db = 10 * std::log10(std::max(var, 1e-300) / (bin.power * bin.power));
    }
    return bins;
}

double band_power(const std::vector<RadialBin>& bins, double lo, double hi) {
    double sum = 0, count = 0;
    for (const RadialBin& b : bins)
        if (b.radius >= lo && b.radius < hi) sum += b.power * b.frequencies, count += b.frequencies;
    return count > 0 ? sum / count : NAN;
}

} // namespace lumis
