#include "lumis/render/error_spectrum.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lumis/math/error.h"

namespace lumis {

int error_spectrum_size(int width, int height) {
    const int s = std::min(width, height) / 2 * 2;
    if (s < 2)
        throw Error("an error spectrum needs an image of at least 2x2 pixels, got " +
                    std::to_string(width) + "x" + std::to_string(height));
    return s;
}

void add_error_spectrum(Periodogram& p, const Image& render, const Image& reference) {
    if (render.width() != reference.width() || render.height() != reference.height())
        throw Error("the reference is " + std::to_string(reference.width()) + "x" +
                    std::to_string(reference.height()) + ", the render " +
                    std::to_string(render.width()) + "x" + std::to_string(render.height()));
    const int s = error_spectrum_size(render.width(), render.height());
    if (p.size() != s)
        throw Error("the error spectrum of this image takes " + std::to_string(s) +
                    " frequencies, not " + std::to_string(p.size()));
    const int x0 = (render.width() - s) / 2, y0 = (render.height() - s) / 2;
    std::vector<Vec2> points;
    std::vector<float> error;
    points.reserve(size_t(s) * s);
    error.reserve(size_t(s) * s);
    for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) {
            // Image rows go down; the spectrum's ky goes up (the row flipped).
            points.push_back({(float(x) + 0.5f) / float(s), (float(s - 1 - y) + 0.5f) / float(s)});
            const float e =
                render.at(x0 + x, y0 + y).luminance() - reference.at(x0 + x, y0 + y).luminance();
            // A non-finite pixel (a reference file may hold one) counts as no error, rather
            // than making every frequency NaN.
            error.push_back(std::isfinite(e) ? e : 0.0f);
        }
    p.add(points, error);
}

} // namespace lumis
