// lumis.render(scene, **options): `lumis render` from Python. The options are the command
// line's (--max-depth is max_depth=…) and go through the same set-up (apps/lumis/render_setup.h:
// the same checks, the same scene-file defaults for the options not given, the same objects),
// so the image equals the command line's bit for bit (python/tests/test_render.py).
//
// The render runs with the GIL released (interruptible.h); after a KeyboardInterrupt (Ctrl-C)
// render() returns the samples finished so far, marked interrupted.
#include <fmt/format.h>

#include <algorithm>
#include <variant>

#include "arrays.h"
#include "bindings.h"
#include "interruptible.h"
#include "lumis/image/exr_io.h"
#include "lumis/image/image_io.h"
#include "lumis/math/error.h"
#include "lumis/scene/builtin_scenes.h"
#include "render_setup.h"

namespace lumis::python {

namespace {

using cli::RenderSetup;
using Field = std::variant<int RenderSetup::*, uint64_t RenderSetup::*, float RenderSetup::*,
                           std::string RenderSetup::*, bool RenderSetup::*>;

// The render options by their Python names: the long option names with '_' for '-'.
struct Option {
    const char* name;
    Field field;
};
const Option kOptions[] = {
    {"spp", &RenderSetup::spp},
    {"seed", &RenderSetup::seed},
    {"sampler", &RenderSetup::sampler},
    {"randomize", &RenderSetup::randomize},
    {"threads", &RenderSetup::threads},
    {"resolution", &RenderSetup::resolution},
    {"integrator", &RenderSetup::integrator},
    {"max_depth", &RenderSetup::max_depth},
    {"rr_depth", &RenderSetup::rr_depth},
    {"strategy", &RenderSetup::strategy},
    {"heuristic", &RenderSetup::heuristic},
    {"light_samples", &RenderSetup::light_samples},
    {"bsdf_samples", &RenderSetup::bsdf_samples},
    {"light_sampling", &RenderSetup::light_sampling},
    {"light_selection", &RenderSetup::light_selection},
    {"env_constant", &RenderSetup::env_constant},
    {"env", &RenderSetup::env},
    {"env_scale", &RenderSetup::env_scale},
    {"env_rotate", &RenderSetup::env_rotate},
    {"env_layout", &RenderSetup::env_layout},
    {"env_sampling", &RenderSetup::env_sampling},
    {"plates", &RenderSetup::plates},
    {"vndf", &RenderSetup::vndf},
    {"layered_exit_weight", &RenderSetup::layered_exit_weight},
    {"clamp", &RenderSetup::clamp},
    {"filter", &RenderSetup::filter},
    {"filter_radius", &RenderSetup::filter_radius},
    {"crop", &RenderSetup::crop},
    {"aov", &RenderSetup::aov},
    {"quiet", &RenderSetup::quiet},
};

std::string option_names() {
    std::string names;
    for (const Option& o : kOptions) names += (names.empty() ? "" : ", ") + std::string(o.name);
    return names + ", technique_layers";
}

// A text option given as a sequence: resolution=(W, H) is "WxH", crop=(x0, x1, y0, y1) and
// env_constant=(r, g, b) are comma-separated, aov=["albedo", "normal"] too.
std::string option_text(const std::string& name, py::handle value) {
    if (py::isinstance<py::str>(value) || !py::isinstance<py::sequence>(value))
        return py::str(value);
    std::string text;
    for (py::handle item : value.cast<py::sequence>())
        text += (text.empty() ? "" : name == "resolution" ? "x" : ",") + std::string(py::str(item));
    return text;
}

// Whether a Python value may set an option of type T: a bool is no number here, and a float no
// integer (no silent conversion); NumPy's integers and floats count as Python's.
template <class T>
bool fits(py::handle v) {
    if (py::isinstance<py::bool_>(v)) return std::is_same_v<T, bool>;
    if constexpr (std::is_same_v<T, bool>)
        return false;
    else if constexpr (std::is_integral_v<T>)
        return PyIndex_Check(v.ptr());
    else
        return PyIndex_Check(v.ptr()) || PyFloat_Check(v.ptr()) || py::hasattr(v, "__float__");
}

template <class T>
void assign(T& field, const std::string& name, py::handle value) {
    if constexpr (std::is_same_v<T, std::string>) {
        field = option_text(name, value);
    } else {
        if (!fits<T>(value))
            throw py::type_error(
                fmt::format("render: {} expects {}, got {}", name,
                            std::is_same_v<T, bool> ? "a bool"
                            : std::is_integral_v<T> ? "an int"
                                                    : "a number",
                            std::string(py::str(py::type::of(value).attr("__name__")))));
        try {
            field = value.cast<T>();
        } catch (const py::cast_error&) { // out of the type's range (a negative seed, 2**70)
            PyErr_Clear();
            throw py::value_error(
                fmt::format("render: {} = {} is out of range", name, std::string(py::str(value))));
        }
    }
}

void set_option(RenderSetup& s, const std::string& name, py::handle value) {
    for (const Option& o : kOptions) {
        if (name != o.name) continue;
        std::visit([&](auto field) { assign(s.*field, name, value); }, o.field);
        std::string option = "--" + name;
        std::replace(option.begin(), option.end(), '_', '-');
        s.given.insert(option);
        return;
    }
    throw py::type_error(
        fmt::format("render: unknown option '{}' (options: {})", name, option_names()));
}

py::dict render_scene(const std::string& scene, const py::kwargs& kwargs) {
    RenderSetup s;
    s.scene = scene_name(scene);
    s.quiet = true; // no progress bar under Python unless quiet=False is given
    bool technique_layers = true;
    for (auto [key, value] : kwargs) {
        const std::string name = py::str(key);
        if (name == "technique_layers")
            technique_layers = value.cast<bool>();
        else
            set_option(s, name, value);
    }
    // As `lumis render` does it (apps/lumis/render_command.cpp, run_render).
    const auto loaded = cli::load_scene(s);
    const auto integrator = cli::make_integrator(s);
    const RenderOptions options = cli::render_options(s);
    const std::vector<Aov> aovs = cli::aov_list(s);
    const auto sampler = cli::make_sampler(s);
    sampler->prepare(options.spp, loaded->camera().width(), loaded->camera().height());
    Film film(loaded->camera().width(), loaded->camera().height(),
              technique_layers ? integrator->technique_names() : std::vector<std::string>{}, aovs);
    RenderStats stats;
    run_interruptibly([&] { stats = render(*loaded, *integrator, *sampler, film, options); });

    cli::FilmImages images = cli::film_images(film, options.crop);
    py::dict out, layers;
    out["image"] = image_array(std::move(images.mean));
    for (NamedLayer& l : images.layers) {
        if (l.name == "variance")
            out["variance"] = image_array(std::move(l.image));
        else
            layers[py::str(l.name)] = image_array(std::move(l.image));
    }
    out["layers"] = layers;
    out["interrupted"] = stats.interrupted;
    out["seconds"] = stats.seconds;
    out["rays"] = stats.rays;
    out["camera_samples"] = stats.camera_samples;
    out["integrator"] = integrator->describe();
    out["sampler"] = sampler->describe();
    return out;
}

// An image file as arrays: {"image": …} and, for an EXR, each further layer by its name.
py::dict read_image_file(const std::string& path) {
    py::dict out;
    out["image"] = image_array(read_image(path));
    if (path.size() > 4 && path.substr(path.size() - 4) == ".exr")
        for (NamedLayer& l : read_exr_layers(path))
            if (!l.name.empty()) out[py::str(l.name)] = image_array(std::move(l.image));
    return out;
}

// Writes an H×W×3 float32 array (and, to an EXR, named layers of its size) as `lumis render`
// writes its film.
void write_image_file(const std::string& path, py::handle image, const py::dict& layers) {
    std::vector<NamedLayer> named;
    for (auto [name, layer] : layers)
        named.push_back({py::str(name), image_from_array(layer, "layers")});
    write_image(path, image_from_array(image, "image"), named);
}

} // namespace

void bind_render(py::module_& m) {
    m.def("render", &render_scene, py::arg("scene"),
          ("render(scene, **options): `lumis render` from Python. scene: a built-in name "
           "(e.g. 'cornell-box' or 'builtin:cornell-box') or a .pbrt file. options: the "
           "command line's, with '_' for '-': " +
           option_names() +
           " (technique_layers=True by default). Returns a dict: image and variance (H x W x 3 "
           "float32 arrays), layers (the technique and AOV layers), interrupted, seconds, rays, "
           "camera_samples, integrator, sampler. Ctrl-C stops the render and returns the "
           "samples finished so far (interrupted=True).")
              .c_str());
    m.def("read_image", &read_image_file, py::arg("path"),
          "an image file (EXR, PFM, PNG, ...) as {'image': array, layer name: array, ...}");
    m.def("write_image", &write_image_file, py::arg("path"), py::arg("image"),
          py::arg("layers") = py::dict(),
          "writes an H x W x 3 float32 array to .exr (with named layers), .pfm or .png");
    m.def("builtin_scenes", [] {
        std::vector<std::string> names;
        for (const BuiltinScene& b : builtin_scenes()) names.push_back(b.name);
        return names;
    });
}

} // namespace lumis::python
