// lumis.study(scene, ...): `lumis study` from Python. The keywords are the command's options and
// build the same StudySpec, which the same plan (study_plan.h: the same checks and messages, a
// ValueError here) and the same runner (study_runner.h) turn into DIR/study.json and its images;
// study() returns that file as a dict (python/tests/test_study.py compares it with the command
// line's), with the reference and each estimator's picture as arrays under "arrays".
//
// Ctrl-C (KeyboardInterrupt, seen while the study runs on a worker thread: interruptible.h)
// stops the runner as it stops `lumis study`, leaving a valid study.json marked partial (a rerun
// renders only what is missing); Python's own handler stays, so a second Ctrl-C is Python's.
#include <pybind11/pybind11.h>

#include <filesystem>

#include "arrays.h"
#include "bindings.h"
#include "interruptible.h"
#include "lumis/image/image_io.h"
#include "study_plan.h"
#include "study_runner.h"

namespace lumis::python {

namespace {

namespace fs = std::filesystem;

// A path or a string (pathlib.Path included).
std::string text(py::handle v) { return py::str(py::module_::import("os").attr("fspath")(v)); }

// "A..B" from (A, B), "N" from N, a string as it is.
std::string spp_text(py::handle v) {
    if (py::isinstance<py::tuple>(v) || py::isinstance<py::list>(v)) {
        const auto range = v.cast<py::sequence>();
        if (range.size() != 2) throw py::value_error("study: spp expects N, \"A..B\" or (A, B)");
        return std::string(py::str(range[0])) + ".." + std::string(py::str(range[1]));
    }
    return py::str(v);
}

// "WxH" from (W, H).
std::string resolution_text(py::handle v) {
    if (py::isinstance<py::str>(v)) return py::str(v);
    const auto size = v.cast<py::sequence>();
    if (size.size() != 2) throw py::value_error("study: resolution expects \"WxH\" or (W, H)");
    return std::string(py::str(size[0])) + "x" + std::string(py::str(size[1]));
}

// ["NAME: options", …], or {NAME: options} in order.
std::vector<std::string> variant_texts(py::handle v) {
    std::vector<std::string> out;
    if (py::isinstance<py::dict>(v)) {
        for (auto [name, options] : v.cast<py::dict>())
            out.push_back(std::string(py::str(name)) + ": " + std::string(py::str(options)));
        return out;
    }
    for (py::handle item : v.cast<py::sequence>()) out.push_back(py::str(item));
    return out;
}

// ["OPTION=v1,v2", …], or {OPTION: [v1, v2]} (or {OPTION: "v1,v2"}).
std::vector<std::string> vary_texts(py::handle v) {
    std::vector<std::string> out;
    if (!py::isinstance<py::dict>(v)) {
        for (py::handle item : v.cast<py::sequence>()) out.push_back(py::str(item));
        return out;
    }
    for (auto [option, values] : v.cast<py::dict>()) {
        std::string list;
        if (py::isinstance<py::str>(values))
            list = py::str(values);
        else
            for (py::handle value : values.cast<py::sequence>())
                list += (list.empty() ? "" : ",") + std::string(py::str(value));
        out.push_back(std::string(py::str(option)) + "=" + list);
    }
    return out;
}

// The reference and each estimator's picture (its first seed at its largest count) as arrays.
py::dict study_arrays(const fs::path& dir, const py::dict& study) {
    py::dict arrays;
    if (!study["reference"].is_none())
        arrays["reference"] =
            image_array(read_image((dir / text(study["reference"]["exr"])).string()));
    for (py::handle e : study["estimators"]) {
        const py::object images = e["images"];
        if (!images.is_none())
            arrays[e["id"]] = image_array(read_image((dir / text(images["exr"])).string()));
    }
    return arrays;
}

py::dict run(const std::string& scene, py::object variants, py::object vary, py::object spp,
             int seeds, py::object reference, int reference_spp, double equal_time,
             py::object resolution, py::object output, int threads, float exposure, bool quiet) {
    cli::StudySpec spec;
    spec.scene = scene_name(scene);
    if (!variants.is_none()) spec.variants = variant_texts(variants);
    if (!vary.is_none()) spec.vary = vary_texts(vary);
    spec.spp = spp_text(spp);
    spec.seeds = seeds;
    if (!reference.is_none()) spec.reference = text(reference);
    spec.reference_spp = reference_spp;
    spec.equal_time = equal_time;
    if (!resolution.is_none()) spec.resolution = resolution_text(resolution);
    spec.output = text(output);
    spec.threads = threads;
    spec.exposure = exposure;
    spec.quiet = quiet;
    const cli::StudyPlan plan = cli::make_study_plan(spec);
    run_interruptibly([&] { cli::run_study(plan); });
    py::dict study = py::module_::import("json").attr("loads")(py::module_::import("pathlib")
                                                                   .attr("Path")(spec.output)
                                                                   .attr("joinpath")("study.json")
                                                                   .attr("read_text")());
    study["arrays"] = study_arrays(spec.output, study);
    return study;
}

} // namespace

void bind_study(py::module_& m) {
    m.def("study", &run, py::arg("scene"), py::kw_only(), py::arg("variants") = py::none(),
          py::arg("vary") = py::none(), py::arg("spp") = "1..256", py::arg("seeds") = 4,
          py::arg("reference") = py::none(), py::arg("reference_spp") = 0,
          py::arg("equal_time") = 0.0, py::arg("resolution") = py::none(),
          py::arg("output") = "out/study", py::arg("threads") = 0, py::arg("exposure") = 0.0f,
          py::arg("quiet") = true,
          "study(scene, *, variants, vary, spp, seeds, reference, reference_spp, equal_time, "
          "resolution, output, threads, exposure, quiet): `lumis study` from Python, with its "
          "options (variants: [\"NAME: render options\", ...] or {NAME: options}; vary: "
          "{OPTION: [v1, v2]} or [\"OPTION=v1,v2\"]; spp: N, \"A..B\" or (A, B); resolution: "
          "\"WxH\" or (W, H)). Writes the study into `output` as the command does and returns "
          "its study.json as a dict, with 'arrays': the reference and each estimator's "
          "picture (H x W x 3 float32). Ctrl-C stops it and leaves a valid study marked "
          "partial; the same call resumes it.");
}

} // namespace lumis::python
