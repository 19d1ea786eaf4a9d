// lumis.warp: the warps of sampling/warp.h and the spherical triangle and rectangle, each over
// an array of points u in [0,1)² (shape (N, 2), float32), with their pdfs and inverses.
// Where the C++ returns no sample (nullopt), the direction is 0 and the pdf 0; where an inverse
// has none, u is NaN.
#include <cmath>
#include <limits>

#include "arrays.h"
#include "bindings.h"
#include "lumis/sampling/spherical_rectangle.h"
#include "lumis/sampling/spherical_triangle.h"
#include "lumis/sampling/warp.h"

namespace lumis::python {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
using Vertex = std::array<float, 3>;

py::tuple spherical_triangle_samples(Vertex a, Vertex b, Vertex c, py::handle u_obj) {
    const FloatArray u = float_rows(u_obj, "u", 2);
    const py::ssize_t n = u.shape(0);
    FloatArray w = new_rows(n, 3), pdf = new_rows(n, 0);
    const float* in = u.data();
    float *w_out = w.mutable_data(), *pdf_out = pdf.mutable_data();
    {
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < n; ++i) {
            const auto s = sample_spherical_triangle(vec3(a), vec3(b), vec3(c), load2(in + 2 * i));
            store(w_out + 3 * i, s ? s->w : Vec3{});
            pdf_out[i] = s ? s->pdf : 0;
        }
    }
    return py::make_tuple(w, pdf);
}

py::tuple spherical_rectangle_samples(Vertex s, Vertex ex, Vertex ey, py::handle u_obj) {
    const FloatArray u = float_rows(u_obj, "u", 2);
    const py::ssize_t n = u.shape(0);
    FloatArray w = new_rows(n, 3), p = new_rows(n, 3), pdf = new_rows(n, 0);
    const float* in = u.data();
    float *w_out = w.mutable_data(), *p_out = p.mutable_data(), *pdf_out = pdf.mutable_data();
    {
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < n; ++i) {
            const auto r =
                sample_spherical_rectangle(vec3(s), vec3(ex), vec3(ey), load2(in + 2 * i));
            store(w_out + 3 * i, r ? r->w : Vec3{});
            store(p_out + 3 * i, r ? r->p : Vec3{});
            pdf_out[i] = r ? r->pdf : 0;
        }
    }
    return py::make_tuple(w, p, pdf);
}

void store_inverse(float* out, const std::optional<Vec2>& u) {
    store(out, u ? *u : Vec2{kNaN, kNaN});
}

} // namespace

void bind_warps(py::module_& m) {
    m.def(
        "sample_concentric_disk",
        [](py::handle u) {
            return map_rows<2, 2>(u, "u", [](const float* in, float* out) {
                store(out, sample_concentric_disk(load2(in)));
            });
        },
        py::arg("u"), "uniform points on the unit disk (Shirley & Chiu), shape (N, 2)");
    m.def("concentric_disk_pdf", &concentric_disk_pdf, "1/pi per unit area");
    m.def(
        "sample_uniform_hemisphere",
        [](py::handle u) {
            return map_rows<2, 3>(u, "u", [](const float* in, float* out) {
                store(out, sample_uniform_hemisphere(load2(in)));
            });
        },
        py::arg("u"), "uniform directions on the hemisphere z > 0, shape (N, 3)");
    m.def("uniform_hemisphere_pdf", &uniform_hemisphere_pdf, "1/(2 pi) per steradian");
    m.def(
        "sample_uniform_sphere",
        [](py::handle u) {
            return map_rows<2, 3>(u, "u", [](const float* in, float* out) {
                store(out, sample_uniform_sphere(load2(in)));
            });
        },
        py::arg("u"), "uniform directions on the sphere, shape (N, 3)");
    m.def("uniform_sphere_pdf", &uniform_sphere_pdf, "1/(4 pi) per steradian");
    m.def(
        "sample_cosine_hemisphere",
        [](py::handle u) {
            return map_rows<2, 3>(u, "u", [](const float* in, float* out) {
                store(out, sample_cosine_hemisphere(load2(in)));
            });
        },
        py::arg("u"), "cosine-weighted directions about +z (Malley), shape (N, 3)");
    m.def(
        "cosine_hemisphere_pdf",
        [](py::handle cos_theta) {
            return map_rows<1, 1>(cos_theta, "cos_theta", [](const float* in, float* out) {
                *out = cosine_hemisphere_pdf(*in);
            });
        },
        py::arg("cos_theta"), "cos(theta)/pi where cos(theta) > 0, else 0; shape (N,)");
    m.def(
        "sample_uniform_cone",
        [](py::handle u, float one_minus_cos_max) {
            return map_rows<2, 3>(u, "u", [=](const float* in, float* out) {
                store(out, sample_uniform_cone(load2(in), one_minus_cos_max));
            });
        },
        py::arg("u"), py::arg("one_minus_cos_max"),
        "uniform directions in the cone 1 - cos(theta) <= one_minus_cos_max about +z");
    m.def("uniform_cone_pdf", &uniform_cone_pdf, py::arg("one_minus_cos_max"));
    m.def(
        "sample_power_cosine",
        [](py::handle u, float exponent) {
            return map_rows<2, 3>(u, "u", [=](const float* in, float* out) {
                store(out, sample_power_cosine(load2(in), exponent));
            });
        },
        py::arg("u"), py::arg("exponent"), "directions with p proportional to cos^n(theta)");
    m.def(
        "power_cosine_pdf",
        [](py::handle w, float exponent) {
            return map_rows<3, 1>(w, "w", [=](const float* in, float* out) {
                *out = power_cosine_pdf(load3(in), exponent);
            });
        },
        py::arg("w"), py::arg("exponent"));
    m.def(
        "sample_uniform_triangle",
        [](py::handle u) {
            return map_rows<2, 3>(u, "u", [](const float* in, float* out) {
                store(out, sample_uniform_triangle(load2(in)));
            });
        },
        py::arg("u"), "uniform barycentrics (b0, b1, b2) by Heitz's map, shape (N, 3)");
    m.def(
        "invert_uniform_triangle",
        [](py::handle b) {
            return map_rows<3, 2>(b, "b", [](const float* in, float* out) {
                store(out, invert_uniform_triangle(load3(in)));
            });
        },
        py::arg("b"), "the u that sample_uniform_triangle maps to the barycentrics b");

    m.def(
        "spherical_triangle_solid_angle",
        [](Vertex a, Vertex b, Vertex c) {
            return spherical_triangle_solid_angle(vec3(a), vec3(b), vec3(c));
        },
        py::arg("a"), py::arg("b"), py::arg("c"));
    m.def("sample_spherical_triangle", &spherical_triangle_samples, py::arg("a"), py::arg("b"),
          py::arg("c"), py::arg("u"),
          "directions uniform in the solid angle of the triangle a, b, c seen from the origin "
          "(Arvo): (w (N, 3), pdf (N,)), pdf 0 where there is no sample");
    m.def(
        "spherical_triangle_pdf",
        [](Vertex a, Vertex b, Vertex c, py::handle w) {
            return map_rows<3, 1>(w, "w", [&](const float* in, float* out) {
                *out = spherical_triangle_pdf(vec3(a), vec3(b), vec3(c), load3(in));
            });
        },
        py::arg("a"), py::arg("b"), py::arg("c"), py::arg("w"));
    m.def(
        "invert_spherical_triangle",
        [](Vertex a, Vertex b, Vertex c, py::handle w) {
            return map_rows<3, 2>(w, "w", [&](const float* in, float* out) {
                store_inverse(out, invert_spherical_triangle(vec3(a), vec3(b), vec3(c), load3(in)));
            });
        },
        py::arg("a"), py::arg("b"), py::arg("c"), py::arg("w"), "u (N, 2); NaN where none");

    m.def(
        "spherical_rectangle_solid_angle",
        [](Vertex s, Vertex ex, Vertex ey) {
            return spherical_rectangle_solid_angle(vec3(s), vec3(ex), vec3(ey));
        },
        py::arg("s"), py::arg("ex"), py::arg("ey"));
    m.def("sample_spherical_rectangle", &spherical_rectangle_samples, py::arg("s"), py::arg("ex"),
          py::arg("ey"), py::arg("u"),
          "directions uniform in the solid angle of the rectangle s + [0,1] ex + [0,1] ey seen "
          "from the origin (Urena et al.): (w (N, 3), p (N, 3), pdf (N,))");
    m.def(
        "spherical_rectangle_pdf",
        [](Vertex s, Vertex ex, Vertex ey, py::handle w) {
            return map_rows<3, 1>(w, "w", [&](const float* in, float* out) {
                *out = spherical_rectangle_pdf(vec3(s), vec3(ex), vec3(ey), load3(in));
            });
        },
        py::arg("s"), py::arg("ex"), py::arg("ey"), py::arg("w"));
    m.def(
        "invert_spherical_rectangle",
        [](Vertex s, Vertex ex, Vertex ey, py::handle w) {
            return map_rows<3, 2>(w, "w", [&](const float* in, float* out) {
                store_inverse(out,
                              invert_spherical_rectangle(vec3(s), vec3(ex), vec3(ey), load3(in)));
            });
        },
        py::arg("s"), py::arg("ex"), py::arg("ey"), py::arg("w"), "u (N, 2); NaN where none");
}

} // namespace lumis::python
