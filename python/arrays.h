// NumPy arrays in and out of the bindings: every array argument is checked for its dtype and
// shape before a loop reads it (a ValueError naming the argument, the shape expected and the one
// given, never a crash), and images go out as views of an Image the array itself keeps alive.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <optional>

#include "lumis/image/image.h"
#include "lumis/math/vec.h"

namespace lumis::python {

namespace py = pybind11;

using FloatArray = py::array_t<float, py::array::c_style>;

// `obj` as a C-contiguous float32 array of shape (n, columns), or (n,) for columns == 0; n is
// any length when given as -1. A float64 array is refused, not converted: the bindings promise
// the C++ results bit for bit, and a silent rounding of the inputs would break that.
FloatArray float_rows(py::handle obj, const char* name, int columns, py::ssize_t n = -1);
// The same for int32 rows (pixel coordinates).
py::array_t<int32_t, py::array::c_style> int_rows(py::handle obj, const char* name, int columns);

// A new float32 array of shape (n, columns), or (n,) for columns == 0.
FloatArray new_rows(py::ssize_t n, int columns);

// An H×W×3 float32 array viewing `image`'s pixels; the array owns the image (its base).
py::array image_array(Image image);
// An H×W×3 float32 array copied into an Image.
Image image_from_array(py::handle obj, const char* name);

inline Vec3 vec3(const std::array<float, 3>& v) { return {v[0], v[1], v[2]}; }

// One row of an array of vectors.
inline Vec2 load2(const float* p) { return {p[0], p[1]}; }
inline Vec3 load3(const float* p) { return {p[0], p[1], p[2]}; }
inline void store(float* p, Vec2 v) { p[0] = v.x, p[1] = v.y; }
inline void store(float* p, Vec3 v) { p[0] = v.x, p[1] = v.y, p[2] = v.z; }

// out row i = f(in row i) over an (N, In) array (In == 1: shape (N,)), into an (N, Out) array,
// with the GIL released: f(const float* in, float* out) is the loop body, one C++ call.
template <int In, int Out, class F>
FloatArray map_rows(py::handle in_obj, const char* name, F f) {
    const FloatArray in = float_rows(in_obj, name, In == 1 ? 0 : In);
    const py::ssize_t n = in.shape(0);
    FloatArray out = new_rows(n, Out == 1 ? 0 : Out);
    const float* src = in.data();
    float* dst = out.mutable_data();
    {
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < n; ++i) f(src + In * i, dst + Out * i);
    }
    return out;
}

// The same over two arrays of N rows each (the second's row count checked against the first's):
// out row i = f(a row i, b row i), as f(const float* a, const float* b, float* out).
template <int InA, int InB, int Out, class F>
FloatArray map_row_pairs(py::handle a_obj, const char* a_name, py::handle b_obj, const char* b_name,
                         F f) {
    const FloatArray a = float_rows(a_obj, a_name, InA == 1 ? 0 : InA);
    const py::ssize_t n = a.shape(0);
    const FloatArray b = float_rows(b_obj, b_name, InB == 1 ? 0 : InB, n);
    FloatArray out = new_rows(n, Out == 1 ? 0 : Out);
    const float *pa = a.data(), *pb = b.data();
    float* dst = out.mutable_data();
    {
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < n; ++i) f(pa + InA * i, pb + InB * i, dst + Out * i);
    }
    return out;
}

} // namespace lumis::python
