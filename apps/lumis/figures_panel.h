// The panel of one figure (`lumis figures`): a PNG drawn from a finished study directory, so it
// shows the study's own pictures and numbers. Rows, each image labelled (image/montage.h):
// the renders (with their relMSE), the false-colour relative-error maps on one scale, then, as
// the figure asks, crops of its regions (with each crop's relMSE), the technique layers of the
// MIS estimators, the screen-space error spectra; under them the convergence plot (relMSE against
// spp, log–log, with each fitted slope in the legend).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "figures_catalog.h"
#include "lumis/image/image8.h"

namespace lumis::cli {

// relMSE of one estimator on one region of a figure (the first seed at its largest count).
struct RegionError {
    std::string region, estimator;
    double rel_mse = 0;
};

struct FigurePanel {
    Image8 image;
    std::vector<RegionError> regions;
};

// Reads DIR/study.json and the images it names; lumis::Error if they are missing.
FigurePanel draw_figure_panel(const Figure& figure, const std::filesystem::path& dir);

} // namespace lumis::cli
