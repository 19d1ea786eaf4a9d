// The point sets of the samplers figure (`lumis figures`, figure 6): 256 points of random,
// stratified, Sobol', Halton and blue-noise (Poisson-disk) sets, each above the power spectrum
// of its points averaged over 16 randomizations (samplers/point_spectrum.h), as `lumis points`
// draws them (point_plots.h), in one labelled montage.
#pragma once

#include "lumis/image/image.h"
#include "lumis/image/image8.h"

namespace lumis::cli {

Image8 draw_point_sets();

// An 8-bit picture as linear values, which a montage (image/montage.h) encodes back to the
// same codes: how the figures put maps and plots beside renders.
Image decode_srgb8(const Image8& im);

} // namespace lumis::cli
