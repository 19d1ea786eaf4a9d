// Perlin noise, FBm and turbulence (textures/noise.h) against their definitions: zero on the
// lattice, bounded, continuous, mean zero, the octave sums and their footprint-antialiasing at
// values worked out by hand, and the point values of the noise from Perlin's table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lumis/textures/noise.h"

namespace lumis {
namespace {

// Uniform floats in [lo, hi) from a fixed-seed Mersenne twister (its sequence is fixed by the
// standard; the conversion is done here, not by a distribution, which is not).
class Uniform {
  public:
    explicit Uniform(uint32_t seed) : g_(seed) {}
    float operator()(float lo, float hi) { return lo + (hi - lo) * float(g_() >> 8) * 0x1p-24f; }
    Vec3 point(float lo, float hi) { return {(*this)(lo, hi), (*this)(lo, hi), (*this)(lo, hi)}; }

  private:
    std::mt19937 g_;
};

TEST(PerlinNoise, IsZeroOnTheLattice) {
    // At a lattice point every corner offset but one's own is a whole cell away and its fade
    // weight 0; its own gradient meets offset 0.
    for (int x = -3; x <= 3; ++x)
        for (int y = -3; y <= 3; ++y)
            for (int z = -3; z <= 3; ++z)
                EXPECT_EQ(perlin_noise(Vec3(float(x), float(y), float(z))), 0)
                    << x << " " << y << " " << z;
    EXPECT_EQ(perlin_noise(Vec3(255, 256, 1000)), 0);
    EXPECT_EQ(perlin_noise(Vec3(-1e6f, 3e7f, 0)), 0); // large lattice points too
}

TEST(PerlinNoise, MatchesHandComputedValues) {
    // The hash of lattice point (x, y, z) is h = P[P[P[x] + y] + z] & 15, P Perlin's table;
    // for the cell [0, 1]³: P[0] = 151, P[1] = 160, and
    //   (0,0,0): P[151] = 17,  P[17] = 36    h = 4   g = ( 1, 0,  1)
    //   (1,0,0): P[160] = 119, P[119] = 86   h = 6   g = ( 1, 0, −1)
    //   (0,1,0): P[152] = 182, P[182] = 108  h = 12  g = ( 1, 1,  0)
    //   (1,1,0): P[161] = 248, P[248] = 128  h = 0   g = ( 1, 1,  0)
    //   (0,0,1): P[18] = 103                 h = 7   g = (−1, 0, −1)
    //   (1,0,1): P[120] = 164                h = 4   g = ( 1, 0,  1)
    //   (0,1,1): P[183] = 110                h = 14  g = ( 0, 1, −1)
    //   (1,1,1): P[249] = 195                h = 3   g = (−1, −1, 0)
    // (gradients by pbrt-v4's Grad: u = dx for h < 8 or h ∈ {12, 13}, else dy; v = dy for
    // h < 4 or h ∈ {12, 13}, else dz; signs by bits 0 and 1).
    // p = (¼, 0, 0): only the x edge counts (fade(0) = 0 in y, z); fade(¼) = 6/4⁵ − 15/4⁴ +
    // 10/4³ = 53/512, so (1 − 53/512) · g000·(¼,0,0) + 53/512 · g100·(−¾,0,0)
    //   = (1 − 53/512) · ¼ − 53/512 · ¾ = ¼ − 53/512 = 75/512.
    EXPECT_FLOAT_EQ(perlin_noise(Vec3(0.25f, 0, 0)), 75.0f / 512);
    // p = (½, 0, 0): ½ · g000·(½,0,0) + ½ · g100·(−½,0,0) = ½ · ½ − ½ · ½ = 0.
    EXPECT_FLOAT_EQ(perlin_noise(Vec3(0.5f, 0, 0)), 0);
    // p = (0, ½, 0): ½ · g000·(0,½,0) + ½ · g010·(0,−½,0) = 0 − ¼ = −¼.
    EXPECT_FLOAT_EQ(perlin_noise(Vec3(0, 0.5f, 0)), -0.25f);
    // p = (½, ½, ½): the mean of the eight g·(p − corner):
    //   1, −1, 0, −1, 0, −1, 0, 1 (in the order above) → −1/8.
    EXPECT_FLOAT_EQ(perlin_noise(Vec3(0.5f, 0.5f, 0.5f)), -0.125f);
    // The 2D form is the plane z = ½, and the noise repeats every 256 cells.
    EXPECT_FLOAT_EQ(perlin_noise(0.5f, 0.5f), -0.125f);
    EXPECT_FLOAT_EQ(perlin_noise(Vec3(256.25f, -256, 512)), 75.0f / 512);
}

TEST(PerlinNoise, StaysWithinItsBound) {
    // pbrt-v4's noise is not bounded by 1: with these gradients it reaches ±1.0364 (found by
    // hill-climbing from 2·10⁷ random starts; the point below is one of the maxima). So the
    // bound held here is 1.04, and the point shows that [−1, 1] would be wrong.
    EXPECT_GT(std::abs(perlin_noise(Vec3(12.355081f, 187.5186f, 5.500007f))), 1.036f);
    Uniform u(1);
    float largest = 0;
    for (int i = 0; i < 200000; ++i)
        largest = std::max(largest, std::abs(perlin_noise(u.point(-300, 300))));
    EXPECT_LT(largest, 1.04f);
    EXPECT_GT(largest, 0.9f); // and the noise does use its range
}

TEST(PerlinNoise, IsContinuous) {
    // A Lipschitz bound from the definition: noise = Σ_c w_c(d) g_c·(d − c) over the 8 corners,
    // with Σ w_c = 1, |g_c| = √2, |d − c| ≤ √3 and fade' ≤ 15/8, so ∂noise/∂x ≤ √2 +
    // 2 · 15/8 · √6 per axis and |∇noise| ≤ √2 + √3 · 3.75 · √6 < 17.3. Steps of h = 10⁻³ change
    // the noise by at most 17.3 h (plus float rounding), also across cell faces, where a wrong
    // hash or gradient would jump by O(1).
    const float h = 1e-3f, bound = 17.3f * h + 1e-5f;
    Uniform u(2);
    for (int i = 0; i < 20000; ++i) {
        Vec3 p = u.point(-50, 50);
        if (i % 2) p.x = std::round(p.x) - h / 2; // straddle a face in x
        const Vec3 dir = normalize(u.point(-1, 1));
        EXPECT_LE(std::abs(perlin_noise(p + h * dir) - perlin_noise(p)), bound)
            << p.x << " " << p.y << " " << p.z;
    }
}

TEST(PerlinNoise, MeanEstimateIsZero) {
    // Points spread over [0, 256)³ are many cells apart, so their values are nearly
    // independent; the sample mean of n = 10⁵ then lies within 4 standard errors of the true
    // mean 0 (a gradient and its negative are equally likely) but with probability 6·10⁻⁵
    // (two-sided, normal approximation). Fixed seed. The standard deviation (≈ 0.27) is
    // estimated from the sample.
    Uniform u(3);
    const int n = 100000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        const double v = perlin_noise(u.point(0, 256));
        sum += v;
        sum2 += v * v;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_LT(std::abs(mean), 4 * sd / std::sqrt(double(n))) << mean;
    EXPECT_GT(sd, 0.2);
}

TEST(PerlinNoise, TakesAnyCoordinate) {
    // Beyond 2³⁰ coordinates are reduced modulo 2³⁰ (as pbrt-v4 does) so the cell index fits an
    // int; infinity, which an octave's frequency reaches after ~128 octaves, reads 0.
    EXPECT_EQ(perlin_noise(Vec3(3e9f, 0.25f, 0)), perlin_noise(Vec3(852516352.0f, 0.25f, 0)));
    EXPECT_EQ(perlin_noise(Vec3(INFINITY, 0.25f, 0)), 0);
    EXPECT_EQ(perlin_noise(Vec3(0.25f, NAN, 0)), 0);
    const float many = fbm(Vec3(0.3f, 0.2f, 0.1f), {}, {}, 0.5f, 300);
    EXPECT_TRUE(std::isfinite(many));
    EXPECT_NEAR(many, fbm(Vec3(0.3f, 0.2f, 0.1f), {}, {}, 0.5f, 40), 1e-6f); // ω³⁰⁰ adds nothing
}

TEST(FBm, OneOctaveIsTheNoise) {
    Uniform u(4);
    for (int i = 0; i < 100; ++i) {
        const Vec3 p = u.point(-20, 20);
        EXPECT_EQ(fbm(p, {}, {}, 0.5f, 1), perlin_noise(p));
    }
}

TEST(FBm, SumsItsOctavesAsTheFootprintAllows) {
    const Vec3 p(0.3f, 1.7f, -2.2f);
    const float n0 = perlin_noise(p), n1 = perlin_noise(1.99f * p),
                n2 = perlin_noise(1.99f * 1.99f * p);
    // Zero footprint, 3 octaves, ω = 0.6: n0 + 0.6 n1 + 0.36 n2 (the fading 4th octave gets
    // smoothstep(0) = 0).
    EXPECT_NEAR(fbm(p, {}, {}, 0.6f, 3), n0 + 0.6f * n1 + 0.36f * n2, 1e-6f);
    // |∂p| = 2^−2.5: −1 − log₂|∂p| = 1.5 octaves, of 4: n0 plus octave 1 faded by
    // smoothstep((0.5 − 0.3)/0.4) = smoothstep(½) = ½.
    const Vec3 d(std::exp2(-2.5f), 0, 0);
    EXPECT_FLOAT_EQ(fbm_octaves(d, {}, 4), 1.5f);
    EXPECT_NEAR(fbm(p, d, {}, 0.6f, 4), n0 + 0.6f * 0.5f * n1, 1e-6f);
    // The larger of the two footprints counts; a footprint of a whole cell leaves nothing.
    EXPECT_NEAR(fbm(p, {}, d, 0.6f, 4), n0 + 0.3f * n1, 1e-6f);
    EXPECT_EQ(fbm(p, Vec3(0, 1, 0), {}, 0.6f, 4), 0);
    EXPECT_EQ(fbm_octaves({}, {}, 7), 7);              // zero footprint: every octave
    EXPECT_EQ(fbm_octaves(Vec3(NAN, 0, 0), {}, 7), 7); // and a degenerate one likewise
}

TEST(Turbulence, IsNonNegativeAndMatchesItsSum) {
    Uniform u(5);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 p = u.point(-30, 30), d = u.point(-0.3f, 0.3f);
        EXPECT_GE(turbulence(p, d, {}, 0.5f, 8), 0);
    }
    const Vec3 p(0.3f, 1.7f, -2.2f);
    const float a0 = std::abs(perlin_noise(p)), a1 = std::abs(perlin_noise(1.99f * p));
    // Zero footprint, 2 octaves, ω = ½: a0 + ½ a1, and the octave past the last as pbrt-v4
    // counts it, lerp(smoothstep(0) = 0, 0.2, …) · ω² = 0.2 · ¼.
    EXPECT_NEAR(turbulence(p, {}, {}, 0.5f, 2), a0 + 0.5f * a1 + 0.05f, 1e-6f);
    // A footprint of a whole cell (0 octaves of 3): the fading octave's 0.2 and then pbrt-v4's
    // 0.2 ωⁱ for each of the 3 octaves, 0.2 + 0.2 (1 + ½ + ¼) = 0.55.
    EXPECT_NEAR(turbulence(p, Vec3(0, 0, 1), {}, 0.5f, 3), 0.55f, 1e-6f);
}

} // namespace
} // namespace lumis
