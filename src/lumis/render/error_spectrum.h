// The screen-space error spectrum: the power spectrum of a render's pixel error, which tells
// white-noise error (independent samples: every pixel's error on its own) from blue-noise error
// (neighbouring pixels' errors negatively correlated, so the error has little power at low
// frequencies and looks finer than white noise of the same energy; Georgiev & Fajardo 2016,
// Ahmed & Wonka 2020, sec. 6).
//
// The error of pixel (x, y) is e = Y(render) − Y(reference) in luminance. The pixels of the
// centred S × S square, S the largest even number ≤ min(width, height), are the points
// ((x + ½)/S, (y + ½)/S) of the unit torus weighted by their error, and the spectrum is their
// weighted periodogram (samplers/point_spectrum.h) on the S × S frequencies |kx|, |ky| ≤ S/2,
// which is the discrete Fourier transform of the error square:
//     P(k) = |Σ e_j exp(−2πi k·x_j)|² / Σ e_j².
// So P = 1 everywhere for white error, below 1 at low |k| for blue error. A reference with noise
// of its own adds white noise of its variance: it should have many more samples.
// Cost: S⁴/2 complex multiply–adds, about 1 s at S = 256 on one core.
#pragma once

#include "lumis/image/image.h"
#include "lumis/samplers/point_spectrum.h"

namespace lumis {

// The side S of the error square of a width × height image (throws lumis::Error below 2).
int error_spectrum_size(int width, int height);

// Adds the error spectrum of `render` against `reference` to `p`, whose size must be
// error_spectrum_size of the images. Throws lumis::Error if the sizes differ.
void add_error_spectrum(Periodogram& p, const Image& render, const Image& reference);

} // namespace lumis
