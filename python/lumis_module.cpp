// The Python module `lumis`: the renderer and its building blocks over NumPy arrays, for the
// lecture's notebooks (notebooks/, README "Python"). Each loop over an array runs in C++; the
// bindings only check the arrays and move the numbers.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "lumis/math/error.h"

namespace py = pybind11;

PYBIND11_MODULE(lumis, m) {
    m.doc() = "lumis: Monte Carlo illumination, its estimators and their building blocks";
    // Bad input to lumis (a typo in a name, an option out of range) is a ValueError, like a
    // wrong array shape.
    py::register_exception<lumis::Error>(m, "Error", PyExc_ValueError);
    lumis::python::bind_render(m);
    py::module_ warp = m.def_submodule("warp", "warps of the unit square (sampling/warp.h)");
    lumis::python::bind_warps(warp);
    lumis::python::bind_bsdfs(m);
    lumis::python::bind_lights(m);
    lumis::python::bind_samplers(m);
    lumis::python::bind_estimators(m);
    lumis::python::bind_study(m);
    py::module_ reference =
        m.def_submodule("_reference", "the C++ calls one value at a time, for the tests");
    lumis::python::bind_reference(reference);
}
