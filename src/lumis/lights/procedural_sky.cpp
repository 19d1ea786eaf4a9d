#include "lumis/lights/procedural_sky.h"

#include <algorithm>
#include <cmath>

namespace lumis {

Image make_procedural_sky(const SkyParameters& p) {
    Image sky(p.width, p.height);
    const Vec3 sun = normalize(p.sun_direction);
    const float cos_sun = std::cos(p.sun_angular_radius);
    const Rgb zenith(0.15f, 0.3f, 0.8f), horizon(0.9f, 0.85f, 0.8f), ground(0.12f, 0.1f, 0.08f);
    const Rgb sun_colour = Rgb(1.0f, 0.9f, 0.75f) * (p.sun_radiance / 0.8833f);
    for (int y = 0; y < p.height; ++y) {
        const float theta = kPi * (y + 0.5f) / p.height;
        for (int x = 0; x < p.width; ++x) {
            const float phi = 2 * kPi * (x + 0.5f) / p.width;
            const Vec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta));
            Rgb c;
            if (d.z >= 0) {
                const float t = std::pow(d.z, 0.4f); // 0 at the horizon, 1 at the zenith
                c = horizon * (1 - t) + zenith * t;
                // A glow around the sun, so that the sky is not only a gradient.
                c += Rgb(1.0f, 0.8f, 0.5f) * (0.6f * std::pow(std::max(0.0f, dot(d, sun)), 32.0f));
            } else {
                c = ground;
            }
            if (dot(d, sun) >= cos_sun) c = sun_colour;
            sky.at(x, y) = c;
        }
    }
    return sky;
}

} // namespace lumis
