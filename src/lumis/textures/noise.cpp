#include "lumis/textures/noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace lumis {

namespace {

// Ken Perlin's permutation of 0…255, from his reference implementation of "Improving Noise"
// (SIGGRAPH 2002, https://mrl.cs.nyu.edu/~perlin/noise/), the table pbrt-v4 uses.
constexpr std::array<uint8_t, 256> kPermutation = {
    151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,  103,
    30,  69,  142, 8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,  0,   26,
    197, 62,  94,  252, 219, 203, 117, 35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174,
    20,  125, 136, 171, 168, 68,  175, 74,  165, 71,  134, 139, 48,  27,  166, 77,  146, 158, 231,
    83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,  55,  46,  245, 40,  244, 102, 143,
    54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187, 208, 89,  18,  169, 200, 196,
    135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250, 124,
    123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212, 207, 206, 59,  227, 47,  16,  58,  17,
    182, 189, 28,  42,  223, 183, 170, 213, 119, 248, 152, 2,   44,  154, 163, 70,  221, 153, 101,
    155, 167, 43,  172, 9,   129, 22,  39,  253, 19,  98,  108, 110, 79,  113, 224, 232, 178, 185,
    112, 104, 218, 246, 97,  228, 251, 34,  242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,
    51,  145, 235, 249, 14,  239, 107, 49,  192, 214, 31,  181, 199, 106, 157, 184, 84,  204, 176,
    115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,  222, 114, 67,  29,  24,  72,  243,
    141, 128, 195, 78,  66,  215, 61,  156, 180};

// The gradient at lattice point h's hash (its low 4 bits): the 12 edge midpoints of the cube
// [−1, 1]³ and 4 of them again, so that a 4-bit hash picks one. The order is pbrt-v4's (its
// Grad() selects the components bit by bit; this is the table that selection makes).
// clang-format off
constexpr std::array<Vec3, 16> kGradients = {{
    {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0},
    {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
    {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1},
    {1, 1, 0}, {-1, 1, 0}, {0, 1, -1}, {0, -1, -1},
}};
// clang-format on

int perm(int i) { return kPermutation[i & 255]; }

// The linear function of lattice point (x, y, z)'s gradient, at offset d from it.
float gradient_weight(int x, int y, int z, Vec3 d) {
    return dot(kGradients[perm(perm(perm(x) + y) + z) & 15], d);
}

// Perlin's quintic fade 6t⁵ − 15t⁴ + 10t³: 0 and 1 at the ends with zero first and second
// derivatives, so the noise is C² across cell faces.
float fade(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }

float lerp(float t, float a, float b) { return (1 - t) * a + t * b; }

float smooth_step(float x, float a, float b) {
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

} // namespace

float perlin_noise(Vec3 p) {
    // The table repeats every 256 cells; reducing first keeps the cell index within an int
    // for coordinates too large for one (as pbrt-v4 does, modulo 2³⁰).
    // fmod is the identity below 2³⁰ and costs a third of the noise: only call it above. A
    // point at infinity (an octave's frequency overflowing) has no cell.
    constexpr float kWrap = float(1 << 30);
    for (int axis = 0; axis < 3; ++axis) {
        if (!(std::abs(p[axis]) < kWrap)) {
            if (!std::isfinite(p[axis])) return 0;
            p[axis] = std::fmod(p[axis], kWrap);
        }
    }
    const int ix = int(std::floor(p.x)), iy = int(std::floor(p.y)), iz = int(std::floor(p.z));
    const Vec3 d(p.x - float(ix), p.y - float(iy), p.z - float(iz));
    const int x = ix & 255, y = iy & 255, z = iz & 255;
    // The eight corners' linear functions, blended trilinearly with faded weights.
    const auto corner = [&](int cx, int cy, int cz) {
        return gradient_weight(x + cx, y + cy, z + cz, d - Vec3(float(cx), float(cy), float(cz)));
    };
    const float wx = fade(d.x), wy = fade(d.y), wz = fade(d.z);
    const float x00 = lerp(wx, corner(0, 0, 0), corner(1, 0, 0));
    const float x10 = lerp(wx, corner(0, 1, 0), corner(1, 1, 0));
    const float x01 = lerp(wx, corner(0, 0, 1), corner(1, 0, 1));
    const float x11 = lerp(wx, corner(0, 1, 1), corner(1, 1, 1));
    return lerp(wz, lerp(wy, x00, x10), lerp(wy, x01, x11));
}

float fbm_octaves(Vec3 dpdx, Vec3 dpdy, int max_octaves) {
    const float len2 = std::max(length_squared(dpdx), length_squared(dpdy));
    // log₂(0) = −∞: a zero footprint resolves every octave; so does one that is not a number
    // (a degenerate footprint carries no information, as a zero one).
    const float n = -1 - std::log2(len2) / 2;
    return std::isnan(n) ? float(max_octaves) : std::clamp(n, 0.0f, float(max_octaves));
}

float fbm(Vec3 p, Vec3 dpdx, Vec3 dpdy, float omega, int max_octaves) {
    const float n = fbm_octaves(dpdx, dpdy, max_octaves);
    const int whole = int(std::floor(n));
    float sum = 0, lambda = 1, o = 1;
    for (int i = 0; i < whole; ++i) {
        sum += o * perlin_noise(lambda * p);
        lambda *= 1.99f; // not 2: the octaves' lattices do not line up
        o *= omega;
    }
    // The partly resolved octave fades in, instead of popping in as the footprint shrinks.
    return sum + o * smooth_step(n - float(whole), 0.3f, 0.7f) * perlin_noise(lambda * p);
}

float turbulence(Vec3 p, Vec3 dpdx, Vec3 dpdy, float omega, int max_octaves) {
    const float n = fbm_octaves(dpdx, dpdy, max_octaves);
    const int whole = int(std::floor(n));
    float sum = 0, lambda = 1, o = 1;
    for (int i = 0; i < whole; ++i) {
        sum += o * std::abs(perlin_noise(lambda * p));
        lambda *= 1.99f;
        o *= omega;
    }
    // Octaves the footprint cannot resolve count by |noise|'s average, about 0.2, rather than
    // not at all, so that the texture's mean does not drop with distance. As in pbrt-v4, the
    // fading octave blends from 0.2 to its value; with every octave resolved this still adds
    // 0.2 ωⁿ for octave n.
    sum += o * lerp(smooth_step(n - float(whole), 0.3f, 0.7f), 0.2f,
                    std::abs(perlin_noise(lambda * p)));
    for (int i = whole; i < max_octaves; ++i) {
        sum += o * 0.2f;
        o *= omega;
    }
    return sum;
}

} // namespace lumis
