// lumis.bsdf(name, **parameters): a BSDF of the registry (bsdfs/bsdf_registry.h: pbrt-v4's
// material names and parameters), with eval, pdf and sample over arrays of directions in the
// shading frame (+z the normal; wo toward the viewer, wi toward the light; bsdfs/bsdf.h).
#include "bindings.h"
#include "lumis/bsdfs/bsdf_registry.h"
#include "objects.h"

namespace lumis::python {

namespace {

// A parameter's value as the registry reads it from `lumis check-bsdf NAME key=value`: numbers
// as Python prints them (the shortest text that reads back to the same double), sequences as
// comma-separated values (r,g,b), booleans as true/false.
std::string parameter_text(py::handle value) {
    if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::str>(value)) return value.cast<std::string>();
    if (py::isinstance<py::sequence>(value)) {
        std::string text;
        for (py::handle item : value.cast<py::sequence>())
            text += (text.empty() ? "" : ",") + parameter_text(item);
        return text;
    }
    return py::str(value);
}

} // namespace

FloatArray PyBsdf::eval(py::handle wo_obj, py::handle wi_obj) const {
    return map_row_pairs<3, 3, 3>(wo_obj, "wo", wi_obj, "wi",
                                  [&](const float* wo, const float* wi, float* out) {
                                      const Spectrum s = bsdf_->eval(load3(wo), load3(wi));
                                      store(out, Vec3{s.r, s.g, s.b});
                                  });
}

FloatArray PyBsdf::pdf(py::handle wo_obj, py::handle wi_obj) const {
    return map_row_pairs<3, 3, 1>(wo_obj, "wo", wi_obj, "wi",
                                  [&](const float* wo, const float* wi, float* out) {
                                      *out = bsdf_->pdf(load3(wo), load3(wi));
                                  });
}

py::dict PyBsdf::sample(py::handle wo_obj, py::handle u_lobe_obj, py::handle u_obj) const {
    const FloatArray wo = float_rows(wo_obj, "wo", 3);
    const py::ssize_t n = wo.shape(0);
    const FloatArray u_lobe = float_rows(u_lobe_obj, "u_lobe", 0, n);
    const FloatArray u = float_rows(u_obj, "u", 2, n);
    FloatArray wi = new_rows(n, 3), f = new_rows(n, 3), pdf = new_rows(n, 0), eta = new_rows(n, 0);
    py::array_t<uint8_t> flags(n);
    py::array_t<bool> valid(n);
    {
        const float *o = wo.data(), *ul = u_lobe.data(), *uu = u.data();
        float *wi_out = wi.mutable_data(), *f_out = f.mutable_data();
        float *pdf_out = pdf.mutable_data(), *eta_out = eta.mutable_data();
        uint8_t* flags_out = flags.mutable_data();
        bool* valid_out = valid.mutable_data();
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < n; ++i) {
            const auto s = bsdf_->sample(load3(o + 3 * i), ul[i], load2(uu + 2 * i));
            valid_out[i] = s.has_value();
            const BsdfSample b = s.value_or(BsdfSample{{}, {}, 0, 0, 0});
            store(wi_out + 3 * i, b.wi);
            store(f_out + 3 * i, Vec3{b.f.r, b.f.g, b.f.b});
            pdf_out[i] = b.pdf;
            flags_out[i] = b.flags;
            eta_out[i] = b.eta;
        }
    }
    py::dict out;
    out["wi"] = wi, out["f"] = f, out["pdf"] = pdf, out["flags"] = flags, out["eta"] = eta;
    out["valid"] = valid;
    return out;
}

void bind_bsdfs(py::module_& m) {
    py::class_<PyBsdf>(m, "Bsdf", "a BSDF of the registry; make one with lumis.bsdf(name, ...)")
        .def("eval", &PyBsdf::eval, py::arg("wo"), py::arg("wi"),
             "f(wo, wi) without the cosine, shape (N, 3)")
        .def("pdf", &PyBsdf::pdf, py::arg("wo"), py::arg("wi"),
             "the density sample() draws wi with, per unit solid angle, shape (N,)")
        .def("sample", &PyBsdf::sample, py::arg("wo"), py::arg("u_lobe"), py::arg("u"),
             "dict of wi (N, 3), f (N, 3), pdf (N,), flags (N,) uint8, eta (N,), valid (N,)")
        .def_property_readonly("flags", [](const PyBsdf& b) { return b.bsdf().flags(); })
        .def("albedo_estimate", [](const PyBsdf& b) { return b.bsdf().albedo_estimate(); })
        .def("__repr__", [](const PyBsdf& b) { return b.bsdf().describe(); });
    m.def(
        "bsdf",
        [](const std::string& name, const py::kwargs& parameters) {
            std::vector<BsdfParameter> list;
            for (auto [key, value] : parameters)
                list.push_back({py::str(key), parameter_text(value)});
            return PyBsdf(make_bsdf(name, list));
        },
        py::arg("name"),
        "a BSDF by pbrt-v4's material name and parameters, e.g. bsdf('conductor', "
        "roughness=0.2); see lumis.bsdf_names()");
    m.def("bsdf_names", &bsdf_names);
    m.attr("BSDF_REFLECTION") = int(kBsdfReflection);
    m.attr("BSDF_TRANSMISSION") = int(kBsdfTransmission);
    m.attr("BSDF_DIFFUSE") = int(kBsdfDiffuse);
    m.attr("BSDF_GLOSSY") = int(kBsdfGlossy);
    m.attr("BSDF_SPECULAR") = int(kBsdfSpecular);
}

} // namespace lumis::python
