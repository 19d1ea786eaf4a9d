// The binding groups of the module `lumis`, one file each (lumis_module.cpp puts them together).
#pragma once

#include <pybind11/pybind11.h>

namespace lumis::python {

void bind_render(pybind11::module_& m);     // render, read_image
void bind_warps(pybind11::module_& m);      // lumis.warp: sampling/warp.h, spherical polygons
void bind_bsdfs(pybind11::module_& m);      // lumis.bsdf(name, **parameters)
void bind_lights(pybind11::module_& m);     // area lights on spheres, disks and rectangles
void bind_samplers(pybind11::module_& m);   // lumis.sampler(name, ...).values(...)
void bind_estimators(pybind11::module_& m); // MIS weights, image metrics
void bind_study(pybind11::module_& m);      // lumis.study: `lumis study` (study_runner.h)
void bind_reference(pybind11::module_& m);  // lumis._reference: the scalar C++ calls, for tests

} // namespace lumis::python
