// RgbToSpectrumTable: the coefficients of Jakob & Hanika's sigmoid polynomial
// (rgb_sigmoid_polynomial.h) for every reflectance RGB in [0, 1]³ (linear sRGB), found by lumis'
// own Gauss–Newton fit and interpolated trilinearly.
//
// The fit (Jakob & Hanika 2019, sec. 4): for a target colour c, find the coefficients whose
// spectrum s reproduces c, minimising the CIELAB difference ‖Lab(c) − Lab(ρ(s))‖² where ρ is
// lumis' reflectance reduction (spectrum_to_rgb.h: the colour of the surface lit by D65). The fit
// runs with λ normalised to t = (λ − 360) / 470 ∈ [0, 1] for conditioning, and its coefficients
// are turned into nm at the end. Gauss–Newton: the Jacobian of the residual is ∂Lab/∂rgb (central
// differences of the closed-form Lab) times ∂ρ/∂c (analytic: Σ w_i(λ) S'(x(λ)) t^k); each step is
// halved until the residual falls. Neighbouring colours have neighbouring coefficients, so the
// fit walks each line of the table from a start where zero coefficients are close (continuation).
//
// The table (the paper's layout, as pbrt-v4 uses it): colours are indexed by their largest
// component m (which one, and its value z = c_m) and the other two divided by it,
// x = c_{m+1}/z, y = c_{m+2}/z ∈ [0, 1]. z is spaced by a double smoothstep,
// z_k = S₂(S₂(k/(n−1))) with S₂(u) = 3u² − 2u³, which puts nodes close together near black and
// near white, where the coefficients change fastest; x and y are spaced evenly. A grey
// (r = g = b) is the closed-form constant of RgbSigmoidPolynomial::constant, exactly.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "lumis/math/rgb.h"
#include "lumis/math/rgb_sigmoid_polynomial.h"

namespace lumis {

class RgbToSpectrumTable {
  public:
    // Runs the fit for an n × n × n table per largest component (n ≥ 3) on `threads` threads.
    static RgbToSpectrumTable fit(int n, int threads = 1);
    // The sRGB table lumis renders with: the file the build generated (LUMIS_RGB_TABLE overrides
    // its path), read on first use and kept. A missing or malformed file is a lumis::Error.
    static const RgbToSpectrumTable& srgb();

    // The coefficients of a reflectance colour, c ∈ [0, 1]³ (values outside are clamped),
    // interpolated trilinearly: fast (for texels), but the round trip is off by up to 2.6e-2
    // near white at n = 32 (the coefficients grow like 1 / √(1 − z) there, which no linear
    // interpolation follows; the error halves per doubling of n; 6.6e-3 at worst over a 21³
    // grid). docs/design.md has the figures.
    RgbSigmoidPolynomial operator()(Rgb c) const;
    // The same colour's coefficients refined by the fit, starting from the interpolated ones: the
    // round trip within 1e-5 (7.4e-6 at worst over 20 000 random colours). About 60 µs: for colours
    // fixed when the scene is built.
    RgbSigmoidPolynomial fitted(Rgb c) const;

    int resolution() const { return n_; }
    // Binary file: "lumis-rgb2spec 1" line, n, then the z nodes and the coefficients as floats.
    void write(const std::string& path) const;
    static RgbToSpectrumTable read(const std::string& path);

  private:
    RgbToSpectrumTable(int n) : n_(n), z_(n), coefficients_(size_t(3) * n * n * n) {}
    using Coefficients = std::array<float, 3>;
    Coefficients& at(int m, int k, int j, int i) { return coefficients_[index(m, k, j, i)]; }
    const Coefficients& at(int m, int k, int j, int i) const {
        return coefficients_[index(m, k, j, i)];
    }
    size_t index(int m, int k, int j, int i) const {
        return ((size_t(m) * n_ + k) * n_ + j) * n_ + i;
    }

    int n_;
    std::vector<float> z_;                   // z_k, increasing from 0 to 1
    std::vector<Coefficients> coefficients_; // [m][k (z)][j (y)][i (x)], nm coefficients
};

} // namespace lumis
