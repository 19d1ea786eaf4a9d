#include "arrays.h"

#include <fmt/format.h>

#include <string>

namespace lumis::python {

namespace {

std::string expected_shape(py::ssize_t n, int columns) {
    const std::string rows = n < 0 ? "N" : std::to_string(n);
    return columns == 0 ? fmt::format("({},)", rows) : fmt::format("({}, {})", rows, columns);
}

std::string shape_of(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

// Checks the type, dtype and shape of an array argument; throws ValueError naming what is wrong.
template <class T>
py::array_t<T, py::array::c_style> checked_rows(py::handle obj, const char* name, int columns,
                                                py::ssize_t n, const char* dtype) {
    const std::string want = fmt::format("{} {} array of shape {}", dtype[0] == 'i' ? "an" : "a",
                                         dtype, expected_shape(n, columns));
    if (!py::isinstance<py::array>(obj))
        throw py::value_error(
            fmt::format("{}: expected {}, got {}", name, want,
                        std::string(py::str(py::type::of(obj).attr("__name__")))));
    const auto a = py::reinterpret_borrow<py::array>(obj);
    if (!a.dtype().is(py::dtype::of<T>()))
        throw py::value_error(fmt::format("{}: expected {}, got dtype {}", name, want,
                                          std::string(py::str(a.dtype()))));
    const bool shape_ok = (columns == 0 ? a.ndim() == 1 : a.ndim() == 2 && a.shape(1) == columns) &&
                          (n < 0 || a.shape(0) == n);
    if (!shape_ok)
        throw py::value_error(
            fmt::format("{}: expected {}, got shape {}", name, want, shape_of(a)));
    return py::array_t<T, py::array::c_style>::ensure(a);
}

} // namespace

FloatArray float_rows(py::handle obj, const char* name, int columns, py::ssize_t n) {
    return checked_rows<float>(obj, name, columns, n, "float32");
}

py::array_t<int32_t, py::array::c_style> int_rows(py::handle obj, const char* name, int columns) {
    return checked_rows<int32_t>(obj, name, columns, -1, "int32");
}

FloatArray new_rows(py::ssize_t n, int columns) {
    if (columns == 0) return FloatArray(n);
    return FloatArray({n, py::ssize_t(columns)});
}

py::array image_array(Image image) {
    static_assert(sizeof(Rgb) == 3 * sizeof(float), "an Rgb pixel is three packed floats");
    auto* owner = new Image(std::move(image));
    const py::capsule base(owner, [](void* p) { delete static_cast<Image*>(p); });
    const py::ssize_t h = owner->height(), w = owner->width();
    return py::array_t<float>(
        {h, w, py::ssize_t(3)},
        {w * py::ssize_t(sizeof(Rgb)), py::ssize_t(sizeof(Rgb)), py::ssize_t(sizeof(float))},
        &owner->pixels().data()->r, base);
}

Image image_from_array(py::handle obj, const char* name) {
    const std::string want = fmt::format("a float32 array of shape (H, W, 3)");
    if (!py::isinstance<py::array>(obj))
        throw py::value_error(fmt::format("{}: expected {}", name, want));
    const auto a = py::reinterpret_borrow<py::array>(obj);
    if (!a.dtype().is(py::dtype::of<float>()) || a.ndim() != 3 || a.shape(2) != 3 ||
        a.shape(0) == 0 || a.shape(1) == 0)
        throw py::value_error(fmt::format("{}: expected {}, got dtype {} and shape {}", name, want,
                                          std::string(py::str(a.dtype())), shape_of(a)));
    const auto c = py::array_t<float, py::array::c_style>::ensure(a);
    Image image(int(a.shape(1)), int(a.shape(0)));
    const float* src = c.data();
    for (Rgb& p : image.pixels()) {
        p = {src[0], src[1], src[2]};
        src += 3;
    }
    return image;
}

} // namespace lumis::python
