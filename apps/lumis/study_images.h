// The pictures of one estimator in a study (its first seed at its largest count), written under
// DIR/images/<id>/ and described by the "images" entry of study.json (docs: the study schema):
// the render as EXR (with its variance and technique layers) and PNG at the study's exposure;
// false-colour maps (viridis, image/false_colour.h) of the relative error against the
// reference and of the per-pixel variance of the mean, each with its range; each technique's
// layer as PNG; and the screen-space error spectrum (render/error_spectrum.h) with its radial
// profile.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "lumis/image/image.h"
#include "lumis/render/film.h"

namespace lumis::cli {

// Per pixel, the relative error sqrt(mean over channels of (x − r)² / (r² + 0.01)): the square
// root of the pixel's share of relMSE (image/metrics.h), so the map's mean square is relMSE.
std::vector<float> relative_error(const Image& x, const Image& r);

// Writes the pictures and returns their "images" entry (paths relative to `dir`).
nlohmann::ordered_json write_estimator_images(const std::string& dir, const std::string& id,
                                              int spp, const Film& film, const Image& reference,
                                              float exposure);

} // namespace lumis::cli
