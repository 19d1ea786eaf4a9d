// lumis.sampler(name, randomize, seed, spp, resolution): a sampler of the registry
// (samplers/samplers.h), prepared for an image as the renderer prepares it, and its values over
// ranges of (pixel, sample index, dimension): the point sets of the lecture.
#include <fmt/format.h>

#include "bindings.h"
#include "lumis/samplers/samplers.h"
#include "objects.h"

namespace lumis::python {

PySampler::PySampler(const std::string& name, const std::string& randomize, uint64_t seed, int spp,
                     std::array<int, 2> resolution)
    : sampler_(make_sampler(name, randomize, seed)), spp_(spp) {
    if (spp <= 0 || resolution[0] <= 0 || resolution[1] <= 0)
        throw py::value_error(
            fmt::format("sampler: spp and resolution must be positive, got spp={} and {}x{}", spp,
                        resolution[0], resolution[1]));
    sampler_->prepare(spp, resolution[0], resolution[1]);
}

py::array PySampler::values(py::handle pixels_obj, uint32_t first_index, int count, int dimensions,
                            uint32_t first_dimension, const std::string& kind) {
    const auto pixels = int_rows(pixels_obj, "pixels", 2);
    if (kind != "1d" && kind != "2d")
        throw py::value_error("values: kind must be '1d' or '2d', got '" + kind + "'");
    if (count < 0 || dimensions < 0)
        throw py::value_error("values: count and dimensions must be >= 0");
    const bool pairs = kind == "2d";
    const py::ssize_t n_pixels = pixels.shape(0);
    std::vector<py::ssize_t> shape = {n_pixels, count, dimensions};
    if (pairs) shape.push_back(2);
    py::array_t<float> out(shape);
    float* dst = out.mutable_data();
    const int32_t* px = pixels.data();
    py::gil_scoped_release release;
    for (py::ssize_t p = 0; p < n_pixels; ++p)
        for (int i = 0; i < count; ++i) {
            sampler_->start_pixel_sample({px[2 * p], px[2 * p + 1]}, first_index + uint32_t(i),
                                         first_dimension);
            for (int d = 0; d < dimensions; ++d) {
                if (pairs) {
                    store(dst, sampler_->get2d());
                    dst += 2;
                } else {
                    *dst++ = sampler_->get1d();
                }
            }
        }
    return out;
}

void bind_samplers(py::module_& m) {
    py::class_<PySampler>(m, "Sampler", "a sampler of the registry; make one with lumis.sampler")
        .def("values", &PySampler::values, py::arg("pixels"), py::arg("first_index") = 0,
             py::arg("count") = 1, py::arg("dimensions") = 1, py::arg("first_dimension") = 0,
             py::arg("kind") = "1d",
             "values[p, i, d] of pixel pixels[p] (int32, shape (P, 2)), sample first_index + "
             "i, request d after first_dimension: get1d (kind '1d') or get2d ('2d', a last axis "
             "of 2)")
        .def_property_readonly("spp_warning",
                               [](const PySampler& s) { return s.sampler().spp_warning(s.spp()); })
        .def("__repr__", [](const PySampler& s) { return s.sampler().describe(); });
    m.def(
        "sampler",
        [](const std::string& name, const std::string& randomize, uint64_t seed, int spp,
           std::array<int, 2> resolution) {
            return PySampler(name, randomize, seed, spp, resolution);
        },
        py::arg("name") = "independent", py::arg("randomize") = "", py::arg("seed") = 0,
        py::arg("spp") = 16, py::arg("resolution") = std::array<int, 2>{1, 1},
        "a sampler by name (see sampler_names()), prepared for spp samples of a WxH image");
    m.def("sampler_names", &sampler_names);
    m.def("sampler_randomizations", &sampler_randomizations, py::arg("name"));
}

} // namespace lumis::python
