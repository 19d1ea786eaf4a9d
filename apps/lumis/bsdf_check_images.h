// The pictures of `lumis check-bsdf`, so that a failure can be seen: per chi-square test the
// observed and expected histograms side by side (the same false-colour scale, counts per cell)
// and their difference z = (O − E)/√E (blue below, red above, saturated at |z| = 4); and the
// directional albedo against θ, one line per channel, with the bound 1.
#pragma once

#include <string>

#include "bsdf_checks.h"
#include "lumis/image/image8.h"

namespace lumis::cli {

// Rows are θ from 0° (top) to 180°, columns φ from 0° to 360°; `title` is drawn above.
Image8 draw_histograms(const Histogram& h, const std::string& title);
Image8 draw_albedo_plot(const AlbedoCurve& curve, const std::string& title);

} // namespace lumis::cli
