// MIS weights (sampling/mis.h) over arrays of densities, and the image metrics of
// `lumis compare` (image/metrics.h).
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "lumis/image/metrics.h"
#include "lumis/sampling/mis.h"

namespace lumis::python {

void bind_estimators(py::module_& m) {
    m.def(
        "mis_weight",
        [](const std::string& heuristic, py::handle p_self_obj, py::handle p_other_obj) {
            const mis::Heuristic h = mis::heuristic_from_name(heuristic);
            return map_row_pairs<1, 1, 1>(
                p_self_obj, "p_self", p_other_obj, "p_other",
                [h](const float* a, const float* b, float* out) { *out = mis::weight(h, *a, *b); });
        },
        py::arg("heuristic"), py::arg("p_self"), py::arg("p_other"),
        "the MIS weight of a sample of the technique with density n_self p_self against "
        "n_other p_other: balance | power | max | cutoff");
    m.def(
        "compare_images",
        [](py::handle test, py::handle reference) {
            const ImageMetrics metrics = compare_images(image_from_array(test, "test"),
                                                        image_from_array(reference, "reference"));
            return py::module_::import("json").attr("loads")(metrics_json(metrics).dump());
        },
        py::arg("test"), py::arg("reference"),
        "the metrics of `lumis compare` (MSE, relative MSE, ..., mean ratio, within 5%) as a dict");
    m.def(
        "box_downsample",
        [](py::handle image, int factor) {
            return image_array(box_downsample(image_from_array(image, "image"), factor));
        },
        py::arg("image"), py::arg("factor"));
}

} // namespace lumis::python
