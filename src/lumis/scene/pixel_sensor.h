// What the film records of the radiance reaching it, as pbrt-v4's PixelSensor defines it for its
// default "cie1931" sensor: the radiance times the imaging ratio (exposure time × ISO / 100,
// 1 by default), then the white balance (math/white_balance.h), if one is asked for. Both are
// linear, so the film applies them to every sample (its mean and variance stay exact).
#pragma once

#include <optional>

#include "lumis/math/white_balance.h"

namespace lumis {

struct PixelSensor {
    float imaging_ratio = 1;
    std::optional<Matrix3> white_balance; // on linear sRGB

    Rgb respond(Rgb radiance) const {
        const Rgb c = radiance * imaging_ratio;
        return white_balance ? *white_balance * c : c;
    }
    bool is_identity() const { return imaging_ratio == 1 && !white_balance; }
};

} // namespace lumis
