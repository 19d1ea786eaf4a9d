// Area lights (lights/diffuse_area_light.h) on a sphere, a disk, a rectangle, a triangle or a
// triangle mesh, with sample_li and pdf_li from arrays of receiving points: the light sampling
// of the lecture's "area light by area and by solid angle" (sampling = "area" | "solid-angle" |
// "projected").
#include "bindings.h"
#include "lumis/geometry/disk.h"
#include "lumis/geometry/rectangle.h"
#include "lumis/geometry/sphere.h"
#include "lumis/geometry/triangle.h"
#include "lumis/math/error.h"
#include "objects.h"

namespace lumis::python {

using Triple = std::array<float, 3>;

namespace {

// sample_li's output arrays, one row per receiver: filled without the GIL, then a dict.
struct SampleRows {
    FloatArray wi, li, pdf, point, normal;
    py::array_t<bool> valid;
    float *wi_out, *li_out, *pdf_out, *point_out, *normal_out;
    bool* valid_out;

    explicit SampleRows(py::ssize_t n)
        : wi(new_rows(n, 3)), li(new_rows(n, 3)), pdf(new_rows(n, 0)), point(new_rows(n, 3)),
          normal(new_rows(n, 3)), valid(n), wi_out(wi.mutable_data()), li_out(li.mutable_data()),
          pdf_out(pdf.mutable_data()), point_out(point.mutable_data()),
          normal_out(normal.mutable_data()), valid_out(valid.mutable_data()) {}
    // Row i: the sample (zeros where there is none) with the density `density`.
    void set(py::ssize_t i, const std::optional<LightSample>& s, float density) {
        valid_out[i] = s.has_value();
        const LightSample l = s.value_or(LightSample{});
        store(wi_out + 3 * i, l.wi);
        store(li_out + 3 * i, Vec3{l.li.r, l.li.g, l.li.b});
        pdf_out[i] = density;
        store(point_out + 3 * i, l.p);
        store(normal_out + 3 * i, l.n);
    }
    py::dict dict() const {
        py::dict out;
        out["wi"] = wi, out["li"] = li, out["pdf"] = pdf, out["point"] = point;
        out["normal"] = normal, out["valid"] = valid;
        return out;
    }
};

// pdf_li over rows of receivers (p, n) and directions wi: density(receiver, wi) per row.
template <class Density>
FloatArray pdf_rows(py::handle p_obj, py::handle n_obj, py::handle wi_obj, Density density) {
    const FloatArray p = float_rows(p_obj, "p", 3);
    const py::ssize_t n = p.shape(0);
    const FloatArray nrm = float_rows(n_obj, "n", 3, n);
    const FloatArray wi = float_rows(wi_obj, "wi", 3, n);
    FloatArray pdf = new_rows(n, 0);
    const float *pp = p.data(), *nn = nrm.data(), *ww = wi.data();
    float* out = pdf.mutable_data();
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i)
        out[i] = density(Receiver{load3(pp + 3 * i), load3(nn + 3 * i), {}}, load3(ww + 3 * i));
    return pdf;
}

} // namespace

PyLight::PyLight(std::shared_ptr<const Shape> shape, Triple radiance, const std::string& sampling,
                 bool two_sided, float scale)
    : light_(std::move(shape), Rgb(radiance[0], radiance[1], radiance[2]),
             area_sampling_from_name(sampling), two_sided, scale) {}

py::dict PyLight::sample_li(py::handle p_obj, py::handle n_obj, py::handle u_obj) const {
    const FloatArray p = float_rows(p_obj, "p", 3);
    const py::ssize_t n = p.shape(0);
    const FloatArray nrm = float_rows(n_obj, "n", 3, n);
    const FloatArray u = float_rows(u_obj, "u", 2, n);
    SampleRows rows(n);
    {
        const float *pp = p.data(), *nn = nrm.data(), *uu = u.data();
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < n; ++i) {
            const Receiver ref{load3(pp + 3 * i), load3(nn + 3 * i), {}};
            const auto s = light_.sample_li(ref, load2(uu + 2 * i), SampledWavelengths::rgb());
            rows.set(i, s, s ? s->pdf : 0.0f);
        }
    }
    return rows.dict();
}

FloatArray PyLight::pdf_li(py::handle p_obj, py::handle n_obj, py::handle wi_obj) const {
    return pdf_rows(p_obj, n_obj, wi_obj,
                    [&](const Receiver& ref, Vec3 wi) { return light_.pdf_li(ref, wi); });
}

namespace {

// Each triangle's part of the mesh's area, as Scene::add_mesh gives it (equal parts for a mesh
// of no area).
std::vector<float> area_shares(const TriangleMesh& mesh) {
    double total = 0;
    for (uint32_t i = 0; i < mesh.triangle_count(); ++i) total += mesh.triangle_area(i);
    std::vector<float> shares;
    for (uint32_t i = 0; i < mesh.triangle_count(); ++i)
        shares.push_back(total > 0 ? float(mesh.triangle_area(i) / total)
                                   : 1.0f / float(mesh.triangle_count()));
    return shares;
}

std::shared_ptr<const TriangleMesh> checked_mesh(TriangleMesh mesh) {
    mesh.validate();
    if (mesh.triangle_count() == 0) throw Error("mesh_light: the mesh has no triangles");
    mesh.compute_face_normals();
    return std::make_shared<const TriangleMesh>(std::move(mesh));
}

// positions (V, 3) float32 and indices (T, 3) int32 as a mesh (checked by the constructor).
TriangleMesh mesh_from_arrays(py::handle positions, py::handle indices) {
    const FloatArray p = float_rows(positions, "positions", 3);
    const auto t = int_rows(indices, "indices", 3);
    TriangleMesh mesh;
    for (py::ssize_t i = 0; i < p.shape(0); ++i) mesh.positions.push_back(load3(p.data() + 3 * i));
    for (py::ssize_t i = 0; i < 3 * t.shape(0); ++i) {
        if (t.data()[i] < 0) throw py::value_error("indices: expected indices >= 0");
        mesh.indices.push_back(uint32_t(t.data()[i]));
    }
    return mesh;
}

} // namespace

PyMeshLight::PyMeshLight(TriangleMesh mesh, Triple radiance, const std::string& sampling,
                         bool two_sided, float scale)
    : mesh_(checked_mesh(std::move(mesh))) {
    const AreaSampling mode = area_sampling_from_name(sampling);
    for (uint32_t i = 0; i < mesh_->triangle_count(); ++i)
        lights_.emplace_back(std::make_shared<Triangle>(mesh_, i),
                             Rgb(radiance[0], radiance[1], radiance[2]), mode, two_sided, scale);
    std::vector<const Light*> pointers;
    for (const DiffuseAreaLight& l : lights_) pointers.push_back(&l);
    const std::vector<float> shares = area_shares(*mesh_);
    selection_ = LightSampler(pointers, LightSelection::uniform, shares);
}

py::dict PyMeshLight::sample_li(py::handle p_obj, py::handle n_obj, py::handle u_obj) const {
    const FloatArray p = float_rows(p_obj, "p", 3);
    const py::ssize_t n = p.shape(0);
    const FloatArray nrm = float_rows(n_obj, "n", 3, n);
    const FloatArray u = float_rows(u_obj, "u", 3, n);
    SampleRows rows(n);
    FloatArray pmf = new_rows(n, 0);
    py::array_t<int32_t> triangle(n);
    {
        const float *pp = p.data(), *nn = nrm.data(), *uu = u.data();
        float* pmf_out = pmf.mutable_data();
        int32_t* triangle_out = triangle.mutable_data();
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < n; ++i) {
            const Receiver ref{load3(pp + 3 * i), load3(nn + 3 * i), {}};
            const std::optional<LightChoice> c = selection_.sample(ref, uu[3 * i]);
            const auto s = c ? lights_[c->index].sample_li(ref, load2(uu + 3 * i + 1),
                                                           SampledWavelengths::rgb())
                             : std::nullopt;
            rows.set(i, s, s ? c->pmf * s->pdf : 0.0f);
            triangle_out[i] = c ? int32_t(c->index) : -1;
            pmf_out[i] = c ? c->pmf : 0.0f;
        }
    }
    py::dict out = rows.dict();
    out["triangle"] = triangle, out["pmf"] = pmf;
    return out;
}

FloatArray PyMeshLight::pdf_li(py::handle p_obj, py::handle n_obj, py::handle wi_obj) const {
    return pdf_rows(p_obj, n_obj, wi_obj, [&](const Receiver& ref, Vec3 wi) {
        float sum = 0;
        for (uint32_t k = 0; k < lights_.size(); ++k)
            sum += selection_.pmf(ref, k) * lights_[k].pdf_li(ref, wi);
        return sum;
    });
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
    m.def(
        "triangle_light",
        [](Triple p0, Triple p1, Triple p2, Triple radiance, const std::string& sampling,
           bool two_sided, float scale) {
            TriangleMesh mesh{{vec3(p0), vec3(p1), vec3(p2)}, {0, 1, 2}, {}, {}, false, {}};
            return PyLight(std::make_shared<Triangle>(checked_mesh(std::move(mesh)), 0), radiance,
                           sampling, two_sided, scale);
        },
        py::arg("p0"), py::arg("p1"), py::arg("p2"), py::arg("radiance") = Triple{1, 1, 1},
        py::arg("sampling") = "solid-angle", py::arg("two_sided") = false, py::arg("scale") = 1.0f,
        "a triangle light emitting toward (p1 - p0) x (p2 - p0) (solid-angle sampling: Arvo's "
        "spherical triangle; projected: Hart et al.'s bilinear warp)");
    py::class_<PyMeshLight>(m, "MeshLight",
                            "an emitting triangle mesh, one light per triangle as in a scene; "
                            "make one with mesh_light")
        .def("sample_li", &PyMeshLight::sample_li, py::arg("p"), py::arg("n"), py::arg("u"),
             "u (N, 3): u[:, 0] chooses a triangle by its share of the area, u[:, 1:] samples "
             "it. dict of wi, li, pdf (pmf x the triangle's density per unit solid angle), "
             "point, normal, triangle, pmf, valid")
        .def("pdf_li", &PyMeshLight::pdf_li, py::arg("p"), py::arg("n"), py::arg("wi"),
             "the density sample_li draws wi with at p, per unit solid angle, summed over "
             "the triangles")
        .def_property_readonly("triangles", [](const PyMeshLight& l) { return l.lights().size(); })
        .def_property_readonly("power", [](const PyMeshLight& l) {
            float power = 0;
            for (const DiffuseAreaLight& t : l.lights()) power += t.power();
            return power;
        });
    m.def(
        "mesh_light",
        [](py::handle positions, py::handle indices, Triple radiance, const std::string& sampling,
           bool two_sided, float scale) {
            return PyMeshLight(mesh_from_arrays(positions, indices), radiance, sampling, two_sided,
                               scale);
        },
        py::arg("positions"), py::arg("indices"), py::arg("radiance") = Triple{1, 1, 1},
        py::arg("sampling") = "solid-angle", py::arg("two_sided") = false, py::arg("scale") = 1.0f,
        "an emitting mesh: positions (V, 3) float32, indices (T, 3) int32, each triangle "
        "emitting toward its winding's normal");
}

} // namespace lumis::python
