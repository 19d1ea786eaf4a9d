#include "figures_points.h"

#include <string>
#include <vector>

#include "lumis/image/montage.h"
#include "lumis/image/tonemap.h"
#include "lumis/samplers/point_sets.h"
#include "lumis/samplers/point_spectrum.h"
#include "point_plots.h"

namespace lumis::cli {

namespace {

constexpr uint32_t kPoints = 256;
constexpr int kSets = 16;        // randomizations averaged in each spectrum
constexpr int kFrequencies = 64; // spectrum grid: |k| up to 32, past the 256 points' 8 per axis
constexpr int kSize = 192;       // pixels per picture

struct PointSetFigure {
    const char* label;
    const char* name; // samplers/point_sets.h
};

constexpr PointSetFigure kSetsShown[] = {{"random", "independent"},
                                         {"stratified", "stratified"},
                                         {"sobol (owen)", "sobol"},
                                         {"halton (owen)", "halton"},
                                         {"blue noise (poisson)", "poisson"}};

} // namespace

Image decode_srgb8(const Image8& im) {
    Image out(im.width, im.height);
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            const uint8_t* p = im.at(x, y);
            out.at(x, y) = Rgb(srgb8_to_linear(p[0]), srgb8_to_linear(p[1]), srgb8_to_linear(p[2]));
        }
    return out;
}

Image8 draw_point_sets() {
    std::vector<Image> points, spectra;
    for (const PointSetFigure& s : kSetsShown) {
        const PointSetGenerator generate = make_point_set(s.name);
        Periodogram p(kFrequencies);
        for (int k = 0; k < kSets; ++k) {
            const std::vector<Vec2> set =
                generate({kPoints, seed_of_set(1, uint32_t(k)), {0, 1}, std::nullopt});
            p.add(set);
            if (k == 0) points.push_back(decode_srgb8(draw_points(set, kSize, {})));
        }
        spectra.push_back(decode_srgb8(draw_periodogram(p, kSize / kFrequencies)));
    }
    std::vector<std::vector<MontageCell>> rows(2);
    for (size_t i = 0; i < points.size(); ++i) {
        rows[0].push_back({&points[i], kSetsShown[i].label});
        rows[1].push_back({&spectra[i], "spectrum"});
    }
    return make_montage(rows);
}

} // namespace lumis::cli
