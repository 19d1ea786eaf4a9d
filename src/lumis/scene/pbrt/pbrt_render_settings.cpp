// The directives before WorldBegin: the camera and how to render (Film, Sampler, Integrator,
// PixelFilter), mapped to lumis' camera and SceneFileSettings with pbrt-v4's defaults.
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/white_balance.h"
#include "lumis/scene/pbrt/scene_builder.h"

namespace lumis::pbrt {

namespace {

Error error_at(const FileLocation& loc, const std::string& message) {
    return Error(loc.file, loc.line, loc.column, message);
}

// pbrt-v4's sampler names and their lumis counterparts.
std::optional<std::string> lumis_sampler(const std::string& pbrt_name) {
    if (pbrt_name == "halton" || pbrt_name == "independent" || pbrt_name == "sobol" ||
        pbrt_name == "stratified" || pbrt_name == "zsobol")
        return pbrt_name;
    if (pbrt_name == "paddedsobol") return "padded-sobol";
    if (pbrt_name == "pmj02bn") return "pmj02";
    return std::nullopt;
}

// pbrt-v4's randomization names (none, permutedigits, fastowen, owen) for a lumis sampler.
std::string lumis_randomization(const std::string& sampler, const std::string& r) {
    if (r == "none") return "none";
    if (r == "permutedigits") return sampler == "halton" ? "permute" : "xor";
    return "owen"; // fastowen and owen: lumis' Owen scrambling is the full (hashed) one
}

} // namespace

void SceneBuilder::build_camera(const FileLocation& loc) {
    const int w = film_params_.get_int("xresolution", 1280);
    const int h = film_params_.get_int("yresolution", 720);
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
        throw error_at(
            film_loc_.line ? film_loc_ : loc,
            fmt::format("Film resolution must be 1..16384 on each axis, got {}x{}", w, h));
    if (film_type_ != "rgb")
        warnings_.warn(film_loc_, fmt::format("Film \"{}\" is rendered as \"rgb\"", film_type_));
    const std::string filename = film_params_.get_string("filename", "");
    if (!filename.empty()) settings_.output = filename;
    const std::vector<double> crop = film_params_.get_floats("cropwindow");
    const std::vector<int> bounds = film_params_.get_ints("pixelbounds");
    if (!crop.empty()) {
        if (crop.size() != 4 || !(crop[0] < crop[1]) || !(crop[2] < crop[3]) || crop[0] < 0 ||
            crop[1] > 1 || crop[2] < 0 || crop[3] > 1)
            throw error_at(film_params_.find("cropwindow")->location,
                           "cropwindow expects x0 x1 y0 y1 with 0 <= x0 < x1 <= 1 and "
                           "0 <= y0 < y1 <= 1");
        settings_.crop_window = {float(crop[0]), float(crop[1]), float(crop[2]), float(crop[3])};
    } else if (!bounds.empty()) {
        if (bounds.size() != 4 || bounds[0] < 0 || bounds[1] > w || bounds[2] < 0 ||
            bounds[3] > h || bounds[0] >= bounds[1] || bounds[2] >= bounds[3])
            throw error_at(
                film_params_.find("pixelbounds")->location,
                fmt::format("pixelbounds expects x0 x1 y0 y1 inside the {}x{} image", w, h));
        settings_.crop_window = {float(bounds[0]) / float(w), float(bounds[1]) / float(w),
                                 float(bounds[2]) / float(h), float(bounds[3]) / float(h)};
    }
    for (const char* ignored : {"exposuretime", "diagonal", "savefp16", "maxcomponentvalue"})
        if (const Param* p = film_params_.find(ignored))
            warnings_.warn(p->location, fmt::format("Film \"{}\" is ignored (lumis writes "
                                                    "linear radiance)",
                                                    ignored));
    const PixelSensor sensor = pixel_sensor(); // reads the Film's and the Camera's parameters
    warnings_.report_unused(film_params_, "Film");

    const bool perspective = camera_type_ == "perspective";
    if (!perspective && camera_type_ != "orthographic")
        throw error_at(camera_loc_, fmt::format("Camera \"{}\" is not supported (lumis has the "
                                                "\"perspective\" and \"orthographic\" cameras)",
                                                camera_type_));
    // The orthographic camera has no field of view: a "fov" given to it is reported unused.
    const double fov = perspective ? camera_params_.get_float("fov", 90) : 0;
    CameraOptions options;
    options.lens_radius = float(camera_params_.get_float("lensradius", 0));
    options.focal_distance = float(camera_params_.get_float("focaldistance", 1e6));
    // pbrt-v4's screen window: from "frameaspectratio" (by default the image's aspect), the
    // field of view on the frame's shorter axis; "screenwindow" overrides it.
    if (const Param* p = camera_params_.find("frameaspectratio")) {
        const float frame = float(camera_params_.get_float("frameaspectratio", 1));
        if (!(frame > 0) || !std::isfinite(frame))
            throw error_at(p->location,
                           fmt::format("frameaspectratio must be positive, got {}", frame));
        options.screen_window = frame > 1 ? std::array<float, 4>{-frame, frame, -1, 1}
                                          : std::array<float, 4>{-1, 1, -1 / frame, 1 / frame};
    }
    const std::vector<double> window = camera_params_.get_floats("screenwindow");
    if (!window.empty()) {
        if (window.size() != 4)
            throw error_at(camera_params_.find("screenwindow")->location,
                           "screenwindow expects 4 values: x0 x1 y0 y1");
        options.screen_window = {float(window[0]), float(window[1]), float(window[2]),
                                 float(window[3])};
    }
    warnings_.report_unused(camera_params_, fmt::format("Camera \"{}\"", camera_type_));
    const Transform camera_to_world = camera_from_world_.inverse();
    try {
        scene_ = perspective
                     ? std::make_unique<Scene>(
                           PerspectiveCamera(camera_to_world, float(fov), w, h, options))
                     : std::make_unique<Scene>(OrthographicCamera(camera_to_world, w, h, options));
    } catch (const Error& e) {
        throw error_at(camera_loc_.line ? camera_loc_ : loc, e.what());
    }
    scene_->set_sensor(sensor);
}

// pbrt-v4's PixelSensor::Create for its "cie1931" sensor: the imaging ratio is the exposure
// time (the camera's shutter interval) × ISO / 100, and a white balance is applied only when
// asked for. The cameras' measured sensors ("canon_eos_5d_mkiv", ...) need response curves
// lumis does not have: they warn and record as cie1931.
PixelSensor SceneBuilder::pixel_sensor() {
    const double open = camera_params_.get_float("shutteropen", 0);
    const double close = camera_params_.get_float("shutterclose", 1);
    if (!(close - open > 0)) {
        const Param* p = camera_params_.find("shutterclose");
        if (!p) p = camera_params_.find("shutteropen");
        throw error_at(p ? p->location : camera_loc_,
                       fmt::format("the shutter never opens: shutterclose {} is not after "
                                   "shutteropen {}",
                                   close, open));
    }
    const double iso = film_params_.get_float("iso", 100);
    if (!(iso > 0))
        throw error_at(film_params_.find("iso")->location,
                       fmt::format("Film \"iso\" must be positive, got {}", iso));
    const std::string sensor = film_params_.get_string("sensor", "cie1931");
    if (sensor != "cie1931")
        warnings_.warn(film_params_.find("sensor")->location,
                       fmt::format("Film sensor \"{}\" is not supported: the film records as "
                                   "\"cie1931\" (the CIE 1931 observer)",
                                   sensor));
    PixelSensor s;
    s.imaging_ratio = float((close - open) * iso / 100);
    if (const Param* p = film_params_.find("whitebalance")) {
        const double kelvin = film_params_.get_float("whitebalance", 0);
        if (kelvin < 0)
            throw error_at(p->location,
                           fmt::format("Film \"whitebalance\" must be a temperature in kelvin "
                                       "(0: none), got {}",
                                       kelvin));
        if (kelvin > 0) s.white_balance = srgb_white_balance(kelvin);
    }
    return s;
}

void SceneBuilder::apply_render_settings() {
    // Sampler.
    const std::optional<std::string> sampler = lumis_sampler(sampler_type_);
    if (!sampler)
        warnings_.warn(sampler_loc_,
                       fmt::format("Sampler \"{}\" is unknown; using \"zsobol\"", sampler_type_));
    settings_.sampler = sampler ? *sampler : "zsobol";
    if (sampler_type_ == "stratified") {
        const int x = sampler_params_.get_int("xsamples", 4),
                  y = sampler_params_.get_int("ysamples", 4);
        sampler_params_.get_bool("jitter", true);
        settings_.spp = x * y;
    } else {
        settings_.spp = sampler_params_.get_int("pixelsamples", 16);
    }
    if (sampler_params_.has("randomization"))
        settings_.randomize = lumis_randomization(*settings_.sampler,
                                                  sampler_params_.get_string("randomization", ""));
    if (const Param* p = sampler_params_.find("seed"))
        warnings_.warn(p->location, "Sampler \"seed\" is ignored: use lumis' --seed");
    warnings_.report_unused(sampler_params_, fmt::format("Sampler \"{}\"", sampler_type_));

    // Integrator: pbrt-v4's default is volpath at depth 5.
    settings_.integrator = "path";
    const std::string& t = integrator_type_;
    if (t == "simplepath") {
        const bool lights = integrator_params_.get_bool("samplelights", true);
        const bool bsdf = integrator_params_.get_bool("samplebsdf", true);
        // simplepath sums light samples for direct light and follows BSDF (or uniform)
        // directions without MIS: lumis' light strategy, or bsdf/uniform without light samples.
        settings_.strategy = lights ? "light" : bsdf ? "bsdf" : "uniform";
        if (lights && !bsdf)
            warnings_.warn(integrator_loc_, "simplepath with samplebsdf false: lumis continues "
                                            "paths by BSDF sampling");
    } else if (t != "path" && t != "volpath") {
        warnings_.warn(integrator_loc_, fmt::format("Integrator \"{}\" is not supported; "
                                                    "rendering with \"path\" (the same image, "
                                                    "other noise)",
                                                    t));
    } else if (t == "volpath") {
        // Without media volpath is path; say nothing unless the file asked for it.
    }
    settings_.max_depth = integrator_params_.get_int("maxdepth", 5);
    if (*settings_.max_depth < 0)
        throw error_at(integrator_params_.find("maxdepth")->location,
                       fmt::format("maxdepth must be >= 0, got {}", *settings_.max_depth));
    if (integrator_params_.has("lightsampler")) {
        const std::string ls = integrator_params_.get_string("lightsampler", "bvh");
        if (ls == "uniform" || ls == "power" || ls == "bvh")
            settings_.light_selection = ls;
        else
            warnings_.warn(integrator_params_.find("lightsampler")->location,
                           fmt::format("lightsampler \"{}\" is unknown; using lumis' default", ls));
    }
    if (integrator_params_.get_bool("regularize", false))
        warnings_.warn(integrator_params_.find("regularize")->location,
                       "regularize is ignored (lumis renders without path regularization)");
    warnings_.report_unused(integrator_params_, fmt::format("Integrator \"{}\"", t));

    // PixelFilter: pbrt-v4's default is a Gaussian of radius 1.5, sigma 0.5.
    std::string filter = filter_type_;
    if (filter == "sinc") {
        warnings_.warn(filter_loc_, "PixelFilter \"sinc\" is not supported; using \"gaussian\"");
        filter = "gaussian";
    } else if (filter != "box" && filter != "gaussian" && filter != "mitchell" &&
               filter != "triangle") {
        throw error_at(filter_loc_, fmt::format("unknown PixelFilter \"{}\" (expected box, "
                                                "gaussian, mitchell, sinc or triangle)",
                                                filter));
    }
    settings_.filter = filter;
    // pbrt-v4's default radii (the triangle's is 2, not lumis' 1).
    const double default_radius = filter == "box"        ? 0.5
                                  : filter == "gaussian" ? 1.5
                                  : filter == "mitchell" ? 2
                                                         : 2;
    const double rx = filter_params_.get_float("xradius", default_radius);
    const double ry = filter_params_.get_float("yradius", default_radius);
    if (rx != ry)
        warnings_.warn(filter_loc_, fmt::format("PixelFilter radii differ ({} and {}); lumis "
                                                "uses {} for both",
                                                rx, ry, rx));
    settings_.filter_radius = float(rx);
    if (filter == "gaussian" && filter_params_.get_float("sigma", 0.5) != 0.5)
        warnings_.warn(filter_params_.find("sigma")->location,
                       "gaussian sigma other than 0.5 is not supported yet; using 0.5");
    if (filter == "mitchell" && (filter_params_.get_float("B", 1.0 / 3) != 1.0 / 3 ||
                                 filter_params_.get_float("C", 1.0 / 3) != 1.0 / 3))
        warnings_.warn(filter_loc_, "mitchell B and C other than 1/3 are not supported yet");
    warnings_.report_unused(filter_params_, fmt::format("PixelFilter \"{}\"", filter_type_));
}

} // namespace lumis::pbrt
