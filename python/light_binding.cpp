// Area lights (lights/diffuse_area_light.h) on a sphere, a disk or a rectangle, with sample_li
// and pdf_li from arrays of receiving points: the light sampling of the lecture's "area light
// by area and by solid angle" (sampling = "area" | "solid-angle" | "projected").
#include "bindings.h"
#include "lumis/geometry/disk.h"
#include "lumis/geometry/rectangle.h"
#include "lumis/geometry/sphere.h"
#include "objects.h"

namespace lumis::python {

using Triple = std::array<float, 3>;

PyLight::PyLight(std::shared_ptr<const Shape> shape, Triple radiance, const std::string& sampling,
                 bool two_sided, float scale)
    : light_(std::move(shape), Rgb(radiance[0], radiance[1], radiance[2]),
             area_sampling_from_name(sampling), two_sided, scale) {}

py::dict PyLight::sample_li(py::handle p_obj, py::handle n_obj, py::handle u_obj) const {
    const FloatArray p = float_rows(p_obj, "p", 3);
    const py::ssize_t n = p.shape(0);
    const FloatArray nrm = float_rows(n_obj, "n", 3, n);
    const FloatArray u = float_rows(u_obj, "u", 2, n);
    FloatArray wi = new_rows(n, 3), li = new_rows(n, 3), pdf = new_rows(n, 0),
               point = new_rows(n, 3), normal = new_rows(n, 3);
    py::array_t<bool> valid(n);
    {
        const float *pp = p.data(), *nn = nrm.data(), *uu = u.data();
        float *wi_out = wi.mutable_data(), *li_out = li.mutable_data();
        float *pdf_out = pdf.mutable_data(), *point_out = point.mutable_data();
        float* normal_out = normal.mutable_data();
        bool* valid_out = valid.mutable_data();
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < n; ++i) {
            const Receiver ref{load3(pp + 3 * i), load3(nn + 3 * i), {}};
            const auto s = light_.sample_li(ref, load2(uu + 2 * i), SampledWavelengths::rgb());
            valid_out[i] = s.has_value();
            const LightSample l = s.value_or(LightSample{});
            store(wi_out + 3 * i, l.wi);
            store(li_out + 3 * i, Vec3{l.li.r, l.li.g, l.li.b});
            pdf_out[i] = l.pdf;
            store(point_out + 3 * i, l.p);
            store(normal_out + 3 * i, l.n);
        }
    }
    py::dict out;
    out["wi"] = wi, out["li"] = li, out["pdf"] = pdf, out["point"] = point;
    out["normal"] = normal, out["valid"] = valid;
    return out;
}

FloatArray PyLight::pdf_li(py::handle p_obj, py::handle n_obj, py::handle wi_obj) const {
    const FloatArray p = float_rows(p_obj, "p", 3);
    const py::ssize_t n = p.shape(0);
    const FloatArray nrm = float_rows(n_obj, "n", 3, n);
    const FloatArray wi = float_rows(wi_obj, "wi", 3, n);
    FloatArray pdf = new_rows(n, 0);
    const float *pp = p.data(), *nn = nrm.data(), *ww = wi.data();
    float* out = pdf.mutable_data();
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i)
        out[i] = light_.pdf_li({load3(pp + 3 * i), load3(nn + 3 * i), {}}, load3(ww + 3 * i));
    return pdf;
}

void bind_lights(py::module_& m) {
    py::class_<PyLight>(m, "AreaLight",
                        "a diffuse area light; make one with sphere_light, disk_light or "
                        "rectangle_light")
        .def("sample_li", &PyLight::sample_li, py::arg("p"), py::arg("n"), py::arg("u"),
             "dict of wi, li, pdf (per unit solid angle at p), point, normal, valid")
        .def("pdf_li", &PyLight::pdf_li, py::arg("p"), py::arg("n"), py::arg("wi"),
             "the density sample_li draws wi with at p, per unit solid angle")
        .def_property_readonly("power", [](const PyLight& l) { return l.light().power(); })
        .def("__repr__", [](const PyLight& l) { return l.light().describe(); });
    m.def(
        "sphere_light",
        [](Triple center, float radius, Triple radiance, const std::string& sampling,
           bool two_sided, float scale) {
            return PyLight(std::make_shared<Sphere>(vec3(center), radius), radiance, sampling,
                           two_sided, scale);
        },
        py::arg("center"), py::arg("radius"), py::arg("radiance") = Triple{1, 1, 1},
        py::arg("sampling") = "solid-angle", py::arg("two_sided") = false, py::arg("scale") = 1.0f,
        "a sphere light (solid-angle sampling: by its cone)");
    m.def(
        "disk_light",
        [](Triple center, Triple normal, Triple x_axis, float radius, Triple radiance,
           const std::string& sampling, bool two_sided, float scale) {
            return PyLight(std::make_shared<Disk>(vec3(center), vec3(normal), vec3(x_axis), radius),
                           radiance, sampling, two_sided, scale);
        },
        py::arg("center"), py::arg("normal"), py::arg("x_axis"), py::arg("radius"),
        py::arg("radiance") = Triple{1, 1, 1}, py::arg("sampling") = "solid-angle",
        py::arg("two_sided") = false, py::arg("scale") = 1.0f,
        "a disk light emitting toward `normal` (solid-angle sampling: the spherical ellipse)");
    m.def(
        "rectangle_light",
        [](Triple corner, Triple ex, Triple ey, Triple radiance, const std::string& sampling,
           bool two_sided, float scale) {
            return PyLight(std::make_shared<Rectangle>(vec3(corner), vec3(ex), vec3(ey)), radiance,
                           sampling, two_sided, scale);
        },
        py::arg("corner"), py::arg("ex"), py::arg("ey"), py::arg("radiance") = Triple{1, 1, 1},
        py::arg("sampling") = "solid-angle", py::arg("two_sided") = false, py::arg("scale") = 1.0f,
        "a rectangle light emitting toward ex x ey (solid-angle sampling: the spherical "
        "rectangle)");
}

} // namespace lumis::python
