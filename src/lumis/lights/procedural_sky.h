// A procedural HDR sky, made in memory so that the environment scenes run with no files: a smooth
// gradient from a bright horizon to a deeper zenith, a darker ground, and a small, very bright
// sun disk — the case that makes uniform and BSDF sampling of an environment noisy and image
// sampling worth it. A lat-long image in ImageEnvironment's layout (+z up).
#pragma once

#include "lumis/image/image.h"
#include "lumis/math/vec.h"

namespace lumis {

struct SkyParameters {
    int width = 512, height = 256;
    Vec3 sun_direction{0.5f, -0.3f, 0.6f}; // toward the sun, map frame (+z up); normalized
    float sun_angular_radius = 0.03f;      // radians (the real sun: 0.0047)
    float sun_radiance = 2000;             // per channel average
};

Image make_procedural_sky(const SkyParameters& p = {});

} // namespace lumis
