// Perlin noise and its sums, the building blocks of pbrt-v4's solid procedural textures (PBRT
// 3rd ed., sec. 10.6; pbrt-v4's util/noise.cpp defines them the same way):
//   perlin_noise  gradient noise on the integer lattice: 0 at every lattice point, smooth in
//                 between, periodic with period 256 in each axis;
//   fbm           fractional Brownian motion, Σᵢ ωⁱ noise(λⁱ p) with λ = 1.99;
//   turbulence    the same sum of |noise| (creases where noise crosses 0).
// Both sums are antialiased by the footprint (∂p/∂x, ∂p/∂y): octaves whose frequency exceeds
// the pixel's Nyquist limit are left out, the last one faded in. A zero footprint takes every
// octave.
#pragma once

#include "lumis/math/vec.h"

namespace lumis {

// pbrt-v4's Noise(x, y, z); the 2D form reads the plane z = ½ (pbrt-v4's default arguments).
float perlin_noise(Vec3 p);
inline float perlin_noise(float x, float y, float z = 0.5f) { return perlin_noise(Vec3(x, y, z)); }

// The number of octaves the footprint resolves, in [0, max_octaves]: octave i has frequency
// ≈ 2ⁱ, which a pixel spanning |∂p| resolves while 2ⁱ < 1/(2|∂p|), i.e. i < −1 − log₂|∂p|.
// max_octaves ≥ 0.
float fbm_octaves(Vec3 dpdx, Vec3 dpdy, int max_octaves);

// ω is pbrt-v4's "roughness": each octave's amplitude relative to the one before;
// max_octaves ≥ 0.
float fbm(Vec3 p, Vec3 dpdx, Vec3 dpdy, float omega, int max_octaves);
float turbulence(Vec3 p, Vec3 dpdx, Vec3 dpdy, float omega, int max_octaves);

} // namespace lumis
