// The figures page (`lumis figures`): DIR/index.html, one offline page (file://, no script, no
// network) with every figure's panel (figures_panel.h), its caption, the estimator's formula
// in HTML with Unicode (no MathML renderer or CDN needed), the numbers the caption rests on
// (relMSE at the largest count, the fitted slope, each region's relMSE), and a link to the
// figure's full study report (DIR/NAME/index.html).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "figures_catalog.h"
#include "figures_panel.h"

namespace lumis::cli {

struct FigureResult {
    const Figure* figure;
    std::vector<RegionError> regions;
};

// Writes DIR/index.html atomically; each figure's study.json is read from DIR/NAME/.
void write_figures_page(const std::filesystem::path& dir, const std::vector<FigureResult>& figures,
                        const std::string& command);

} // namespace lumis::cli
