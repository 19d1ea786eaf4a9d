#include "lumis/math/rgb_to_spectrum_table.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "lumis/math/cie.h"
#include "lumis/math/error.h"
#include "lumis/math/spectrum_to_rgb.h"

namespace lumis {
namespace {

using Vec = std::array<double, 3>;
using Mat = std::array<Vec, 3>;

constexpr double kLambdaSpan = cie::kLambdaMax - cie::kLambdaMin;

Mat inverse(const Mat& a) {
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    Mat r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            // Cofactor of a[j][i], by the cyclic-index rule.
            const int j1 = (j + 1) % 3, j2 = (j + 2) % 3, i1 = (i + 1) % 3, i2 = (i + 2) % 3;
            r[i][j] = (a[j1][i1] * a[j2][i2] - a[j1][i2] * a[j2][i1]) / det;
        }
    return r;
}

Vec times(const Mat& a, const Vec& v) {
    Vec r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i] += a[i][j] * v[j];
    return r;
}

// The map the fit inverts: polynomial coefficients (in t) → ρ(s) in linear sRGB, and CIELAB.
class RoundTrip {
  public:
    RoundTrip() : w_(reflectance_weights()) {
        Mat m;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m[i][j] = cie::kXyzToLinearSrgb[i][j];
        xyz_from_rgb_ = inverse(m);
        white_ = times(xyz_from_rgb_, {1, 1, 1});
    }

    // ρ(s) and ∂ρ_i/∂c_k. S'(x) = 1 / (2 (1 + x²)^{3/2}).
    Vec rgb(const Vec& c, Mat* jacobian) const {
        Vec rgb{};
        Mat d{};
        for (int n = 0; n < cie::kSamples; ++n) {
            const double t = n / kLambdaSpan, x = (c[0] * t + c[1]) * t + c[2];
            const double root = std::sqrt(1 + x * x);
            const double s = 0.5 + x / (2 * root), ds = 0.5 / (root * root * root);
            const Vec dc{t * t * ds, t * ds, ds};
            for (int i = 0; i < 3; ++i) {
                rgb[i] += w_[i][n] * s;
                for (int k = 0; k < 3; ++k) d[i][k] += w_[i][n] * dc[k];
            }
        }
        if (jacobian) *jacobian = d;
        return rgb;
    }

    // CIE 1976 L*a*b* of a linear sRGB colour, white = RGB (1, 1, 1) (D65).
    Vec lab(const Vec& rgb) const {
        const Vec xyz = times(xyz_from_rgb_, rgb);
        auto f = [](double u) {
            constexpr double d = 6.0 / 29.0;
            return u > d * d * d ? std::cbrt(u) : u / (3 * d * d) + 4.0 / 29.0;
        };
        const double fx = f(xyz[0] / white_[0]), fy = f(xyz[1] / white_[1]),
                     fz = f(xyz[2] / white_[2]);
        return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
    }

    // ∂Lab/∂rgb by central differences: Lab is closed-form, so this costs nothing next to ρ.
    Mat lab_jacobian(const Vec& rgb) const {
        constexpr double h = 1e-6;
        Mat j;
        for (int k = 0; k < 3; ++k) {
            Vec lo = rgb, hi = rgb;
            lo[k] -= h;
            hi[k] += h;
            const Vec a = lab(lo), b = lab(hi);
            for (int i = 0; i < 3; ++i) j[i][k] = (b[i] - a[i]) / (2 * h);
        }
        return j;
    }

  private:
    const std::array<std::vector<double>, 3>& w_;
    Mat xyz_from_rgb_;
    Vec white_;
};

double norm2(const Vec& v) { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; }

Mat product(const Mat& a, const Mat& b) {
    Mat r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
    return r;
}

// Gauss–Newton from c (t-coefficients) toward the target; c is updated in place.
void gauss_newton(const RoundTrip& model, const Vec& target_rgb, Vec& c) {
    constexpr int kIterations = 30;
    constexpr double kConverged = 1e-10; // ‖ΔLab‖², far below the 1e-3 RGB the table needs
    const Vec target = model.lab(target_rgb);
    auto residual = [&](const Vec& rgb) {
        const Vec lab = model.lab(rgb);
        return Vec{lab[0] - target[0], lab[1] - target[1], lab[2] - target[2]};
    };
    Mat drgb;
    Vec rgb = model.rgb(c, &drgb), r = residual(rgb);
    for (int it = 0; it < kIterations && norm2(r) > kConverged; ++it) {
        const Mat j = product(model.lab_jacobian(rgb), drgb);
        const Mat ji = inverse(j);
        const Vec step = times(ji, r);
        if (!std::isfinite(step[0] + step[1] + step[2])) break;
        // Halve the step until the residual falls (at most 8 times, else accept the last).
        for (double scale = 1; scale > 1.0 / 256; scale /= 2) {
            const Vec trial{c[0] - scale * step[0], c[1] - scale * step[1], c[2] - scale * step[2]};
            Mat dtrial;
            const Vec trial_rgb = model.rgb(trial, &dtrial), trial_r = residual(trial_rgb);
            if (norm2(trial_r) < norm2(r) || scale <= 2.0 / 256) {
                c = trial, rgb = trial_rgb, r = trial_r, drgb = dtrial;
                break;
            }
        }
    }
}

// p(t) = a t² + b t + c with t = (λ − λ0) / Δ, as a polynomial in λ.
RgbSigmoidPolynomial to_nanometres(const Vec& ct) {
    const double l0 = cie::kLambdaMin, d = kLambdaSpan;
    const double a = ct[0], b = ct[1], c = ct[2];
    return {float(a / (d * d)), float(b / d - 2 * a * l0 / (d * d)),
            float(a * l0 * l0 / (d * d) - b * l0 / d + c)};
}

// The inverse of to_nanometres: p(λ0 + Δ t) expanded in t.
Vec to_unit_interval(const RgbSigmoidPolynomial& p) {
    const double l0 = cie::kLambdaMin, d = kLambdaSpan;
    return {p.c0 * d * d, (2 * p.c0 * l0 + p.c1) * d, (p.c0 * l0 + p.c1) * l0 + p.c2};
}

const RoundTrip& round_trip() {
    static const RoundTrip model;
    return model;
}

double smoothstep(double u) { return u * u * (3 - 2 * u); }

constexpr char kMagic[] = "lumis-rgb2spec 1\n";

} // namespace

RgbToSpectrumTable RgbToSpectrumTable::fit(int n, int threads) {
    if (n < 3) throw Error("RgbToSpectrumTable::fit: resolution " + std::to_string(n) + " < 3");
    RgbToSpectrumTable table(n);
    for (int k = 0; k < n; ++k) table.z_[k] = float(smoothstep(smoothstep(k / double(n - 1))));
    const RoundTrip& model = round_trip();
    // One line of the table: fixed (m, x_i, y_j), every z, continued outward from k0 = n / 5 (≥ 1).
    auto fit_line = [&](int m, int j, int i) {
        const double x = i / double(n - 1), y = j / double(n - 1);
        auto solve = [&](int k, Vec& c) {
            const double z = table.z_[k];
            Vec target;
            target[m] = z, target[(m + 1) % 3] = x * z, target[(m + 2) % 3] = y * z;
            gauss_newton(model, target, c);
            const RgbSigmoidPolynomial p = to_nanometres(c);
            table.at(m, k, j, i) = {p.c0, p.c1, p.c2};
        };
        const int k0 = std::max(1, n / 5);
        Vec start{0, 0, 0};
        solve(k0, start);
        Vec c = start;
        for (int k = k0 + 1; k < n; ++k) solve(k, c);
        c = start;
        for (int k = k0 - 1; k >= 1; --k) solve(k, c);
        // z_0 = 0 is black, which only c2 → −∞ reaches; colours below z_1 (≈ 3e-5 at n = 32)
        // take z_1's shape, an error below z_1 itself.
        table.at(m, 0, j, i) = table.at(m, 1, j, i);
    };
    const int lines = 3 * n * n;
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(threads, 1); ++t)
        pool.emplace_back([&, t] {
            for (int line = t; line < lines; line += std::max(threads, 1))
                fit_line(line / (n * n), line / n % n, line % n);
        });
    for (auto& th : pool) th.join();
    return table;
}

RgbSigmoidPolynomial RgbToSpectrumTable::operator()(Rgb rgb) const {
    const Vec c{std::clamp(rgb.r, 0.f, 1.f), std::clamp(rgb.g, 0.f, 1.f),
                std::clamp(rgb.b, 0.f, 1.f)};
    if (c[0] == c[1] && c[1] == c[2]) return RgbSigmoidPolynomial::constant(float(c[0]));
    const int m = c[0] > c[1] ? (c[0] > c[2] ? 0 : 2) : (c[1] > c[2] ? 1 : 2);
    const double z = c[m];
    const double x = c[(m + 1) % 3] / z * (n_ - 1), y = c[(m + 2) % 3] / z * (n_ - 1);
    const int i = std::min(int(x), n_ - 2), j = std::min(int(y), n_ - 2);
    // The last node below z (z_0 = 0 < z, so k ≥ 0).
    const int k = int(std::upper_bound(z_.begin(), z_.end(), float(z)) - z_.begin()) - 1;
    const int kk = std::min(k, n_ - 2);
    const double dx = x - i, dy = y - j, dz = (z - z_[kk]) / (z_[kk + 1] - z_[kk]);
    float out[3];
    for (int q = 0; q < 3; ++q) {
        auto co = [&](int di, int dj, int dk) { return double(at(m, kk + dk, j + dj, i + di)[q]); };
        auto lerp = [](double u, double a, double b) { return (1 - u) * a + u * b; };
        out[q] = float(lerp(
            dz, lerp(dy, lerp(dx, co(0, 0, 0), co(1, 0, 0)), lerp(dx, co(0, 1, 0), co(1, 1, 0))),
            lerp(dy, lerp(dx, co(0, 0, 1), co(1, 0, 1)), lerp(dx, co(0, 1, 1), co(1, 1, 1)))));
    }
    return {out[0], out[1], out[2]};
}

RgbSigmoidPolynomial RgbToSpectrumTable::fitted(Rgb rgb) const {
    const Vec c{std::clamp(rgb.r, 0.f, 1.f), std::clamp(rgb.g, 0.f, 1.f),
                std::clamp(rgb.b, 0.f, 1.f)};
    if (c[0] == c[1] && c[1] == c[2]) return RgbSigmoidPolynomial::constant(float(c[0]));
    Vec ct = to_unit_interval((*this)(rgb));
    gauss_newton(round_trip(), c, ct);
    return to_nanometres(ct);
}

void RgbToSpectrumTable::write(const std::string& path) const {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary);
        f.write(kMagic, sizeof kMagic - 1);
        f.write(reinterpret_cast<const char*>(&n_), sizeof n_);
        f.write(reinterpret_cast<const char*>(z_.data()), std::streamsize(z_.size() * 4));
        f.write(reinterpret_cast<const char*>(coefficients_.data()),
                std::streamsize(coefficients_.size() * sizeof(Coefficients)));
        if (!f) throw Error(tmp + ": cannot write the RGB-to-spectrum table");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        throw Error(path + ": cannot rename " + tmp + " to it");
}

RgbToSpectrumTable RgbToSpectrumTable::read(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path + ": cannot open the RGB-to-spectrum table (the build writes it)");
    char magic[sizeof kMagic - 1];
    int n = 0;
    f.read(magic, sizeof magic);
    f.read(reinterpret_cast<char*>(&n), sizeof n);
    if (!f || std::string(magic, sizeof magic) != kMagic || n < 3 || n > 1024)
        throw Error(path + ": not an RGB-to-spectrum table of this version");
    RgbToSpectrumTable t(n);
    f.read(reinterpret_cast<char*>(t.z_.data()), std::streamsize(t.z_.size() * 4));
    f.read(reinterpret_cast<char*>(t.coefficients_.data()),
           std::streamsize(t.coefficients_.size() * sizeof(Coefficients)));
    if (!f || f.peek() != std::ifstream::traits_type::eof())
        throw Error(path + ": truncated or overlong RGB-to-spectrum table");
    return t;
}

const RgbToSpectrumTable& RgbToSpectrumTable::srgb() {
    static const RgbToSpectrumTable table = [] {
        const char* env = std::getenv("LUMIS_RGB_TABLE");
        return read(env && *env ? env : LUMIS_DEFAULT_RGB_TABLE);
    }();
    return table;
}

} // namespace lumis
