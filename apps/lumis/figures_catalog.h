// The lecture's figures (`lumis figures`): each one study (study_plan.h) of a built-in scene,
// with its caption, the estimator's formula and what its panel shows (figures_panel.h). The
// catalogue is the one place a figure is described; the command, the panels and the page
// (figures_page.h) read it.
#pragma once

#include <string>
#include <vector>

#include "study_plan.h"

namespace lumis::cli {

// tiny: the tests' size (a few seconds a figure); small: `make demo`; full: the lecture's.
enum class FigureSize { tiny, small, full };

// "tiny", "small", "full"; lumis::Error otherwise.
FigureSize parse_figure_size(const std::string& name);

// A part of the image whose error the panel measures alone (fractions of width and height).
struct FigureRegion {
    std::string name;
    float x0, y0, x1, y1;
};

struct Figure {
    std::string name;    // its directory under the output, file-name safe
    std::string title;   // ASCII: also the panel's heading
    std::string help;    // one line, for --help
    std::string caption; // HTML: what the figure shows and why
    std::string formula; // HTML (Unicode): the estimator(s)
    std::string scene;
    std::vector<std::string> variants;   // "NAME: render options", as `lumis study --variant`
    std::vector<FigureRegion> regions;   // crops measured and shown on their own
    std::vector<std::string> techniques; // estimators (variant names) whose technique layers
                                         // (what each MIS technique carries) get a row
    bool error_spectra = false;          // a row of screen-space error spectra
    bool point_sets = false;             // the samplers' 2D point sets and their spectra
    std::string resolution[3];           // per FigureSize; empty: the scene's own
    // The figure's point is the fitted rate: its reference gets 4 × the samples, so that the
    // reference's own error bends the slope less.
    bool shows_rate = false;
    float exposure = 0; // stops, of every PNG of the study and of the panel
};

// The six figures, in the lecture's order.
const std::vector<Figure>& lecture_figures();

// The study of `figure` at `size`, written to `dir`.
StudySpec figure_study(const Figure& figure, FigureSize size, const std::string& dir, int threads,
                       bool quiet);

} // namespace lumis::cli
