// lumis._reference: the C++ calls behind the vectorised bindings, one value at a time with
// Python numbers in and out, and the plain C++ loops of the benchmark. The tests
// (python/tests/) evaluate the same inputs both ways and require equal bits: what they check is
// the array plumbing (dtype, strides, rows, the missing-sample conventions), so this module
// calls the lumis API directly and shares no code with the array bindings but the objects.
#include <chrono>

#include "bindings.h"
#include "lumis/image/image_io.h"
#include "lumis/image/metrics.h"
#include "lumis/sampling/mis.h"
#include "lumis/sampling/spherical_rectangle.h"
#include "lumis/sampling/spherical_triangle.h"
#include "lumis/sampling/warp.h"
#include "objects.h"

namespace lumis::python {

namespace {

using V2 = std::array<float, 2>;
using V3 = std::array<float, 3>;
V2 arr(Vec2 v) { return {v.x, v.y}; }
V3 arr(Vec3 v) { return {v.x, v.y, v.z}; }
V3 arr(Spectrum s) { return {s.r, s.g, s.b}; }
Vec2 vec2(V2 v) { return {v[0], v[1]}; }

// Seconds a loop takes, with its output allocated inside, as a binding allocates its array.
template <class F>
double seconds(F loop) {
    const auto start = std::chrono::steady_clock::now();
    loop();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void bind_warp_reference(py::module_& m) {
    m.def("sample_concentric_disk", [](V2 u) { return arr(sample_concentric_disk(vec2(u))); });
    m.def("sample_uniform_hemisphere",
          [](V2 u) { return arr(sample_uniform_hemisphere(vec2(u))); });
    m.def("sample_uniform_sphere", [](V2 u) { return arr(sample_uniform_sphere(vec2(u))); });
    m.def("sample_cosine_hemisphere", [](V2 u) { return arr(sample_cosine_hemisphere(vec2(u))); });
    m.def("cosine_hemisphere_pdf", &cosine_hemisphere_pdf);
    m.def("sample_uniform_cone",
          [](V2 u, float h) { return arr(sample_uniform_cone(vec2(u), h)); });
    m.def("sample_power_cosine",
          [](V2 u, float n) { return arr(sample_power_cosine(vec2(u), n)); });
    m.def("power_cosine_pdf", [](V3 w, float n) { return power_cosine_pdf(vec3(w), n); });
    m.def("sample_uniform_triangle", [](V2 u) { return arr(sample_uniform_triangle(vec2(u))); });
    m.def("invert_uniform_triangle", [](V3 b) { return arr(invert_uniform_triangle(vec3(b))); });
    m.def("sample_spherical_triangle", [](V3 a, V3 b, V3 c, V2 u) -> std::optional<py::tuple> {
        const auto s = sample_spherical_triangle(vec3(a), vec3(b), vec3(c), vec2(u));
        if (!s) return std::nullopt;
        return py::make_tuple(arr(s->w), s->pdf);
    });
    m.def("spherical_triangle_pdf", [](V3 a, V3 b, V3 c, V3 w) {
        return spherical_triangle_pdf(vec3(a), vec3(b), vec3(c), vec3(w));
    });
    m.def("invert_spherical_triangle", [](V3 a, V3 b, V3 c, V3 w) -> std::optional<V2> {
        const auto u = invert_spherical_triangle(vec3(a), vec3(b), vec3(c), vec3(w));
        if (!u) return std::nullopt;
        return arr(*u);
    });
    m.def("sample_spherical_rectangle", [](V3 s, V3 ex, V3 ey, V2 u) -> std::optional<py::tuple> {
        const auto r = sample_spherical_rectangle(vec3(s), vec3(ex), vec3(ey), vec2(u));
        if (!r) return std::nullopt;
        return py::make_tuple(arr(r->w), arr(r->p), r->pdf);
    });
    m.def("spherical_rectangle_pdf", [](V3 s, V3 ex, V3 ey, V3 w) {
        return spherical_rectangle_pdf(vec3(s), vec3(ex), vec3(ey), vec3(w));
    });
    m.def("invert_spherical_rectangle", [](V3 s, V3 ex, V3 ey, V3 w) -> std::optional<V2> {
        const auto u = invert_spherical_rectangle(vec3(s), vec3(ex), vec3(ey), vec3(w));
        if (!u) return std::nullopt;
        return arr(*u);
    });
}

void bind_object_reference(py::module_& m) {
    m.def("bsdf_eval",
          [](const PyBsdf& b, V3 wo, V3 wi) { return arr(b.bsdf().eval(vec3(wo), vec3(wi))); });
    m.def("bsdf_pdf",
          [](const PyBsdf& b, V3 wo, V3 wi) { return b.bsdf().pdf(vec3(wo), vec3(wi)); });
    m.def("bsdf_sample",
          [](const PyBsdf& b, V3 wo, float u_lobe, V2 u) -> std::optional<py::tuple> {
              const auto s = b.bsdf().sample(vec3(wo), u_lobe, vec2(u));
              if (!s) return std::nullopt;
              return py::make_tuple(arr(s->wi), arr(s->f), s->pdf, s->flags, s->eta);
          });
    m.def("light_sample_li", [](const PyLight& l, V3 p, V3 n, V2 u) -> std::optional<py::tuple> {
        const auto s =
            l.light().sample_li({vec3(p), vec3(n), {}}, vec2(u), SampledWavelengths::rgb());
        if (!s) return std::nullopt;
        return py::make_tuple(arr(s->wi), arr(s->li), s->pdf, arr(s->p), arr(s->n));
    });
    m.def("light_pdf_li", [](const PyLight& l, V3 p, V3 n, V3 wi) {
        return l.light().pdf_li({vec3(p), vec3(n), {}}, vec3(wi));
    });
    // A mesh: the triangle the scene's light sampler chooses, then its own sample.
    m.def("mesh_light_sample_li",
          [](const PyMeshLight& l, V3 p, V3 n, V3 u) -> std::optional<py::tuple> {
              const Receiver ref{vec3(p), vec3(n), {}};
              const auto c = l.selection().sample(ref, u[0]);
              if (!c) return std::nullopt;
              const auto s =
                  l.lights()[c->index].sample_li(ref, {u[1], u[2]}, SampledWavelengths::rgb());
              if (!s) return std::nullopt;
              return py::make_tuple(arr(s->wi), arr(s->li), c->pmf * s->pdf, arr(s->p), arr(s->n),
                                    c->index, c->pmf);
          });
    m.def("mesh_light_pdf_li", [](const PyMeshLight& l, V3 p, V3 n, V3 wi) {
        const Receiver ref{vec3(p), vec3(n), {}};
        float pdf = 0;
        for (uint32_t k = 0; k < l.lights().size(); ++k)
            pdf += l.selection().pmf(ref, k) * l.lights()[k].pdf_li(ref, vec3(wi));
        return pdf;
    });
    // One sample's values: started at (pixel, index, first_dimension), then `requests` calls.
    m.def("sampler_values", [](const PySampler& s, int x, int y, uint32_t index,
                               uint32_t first_dimension, int requests, bool pairs) {
        Sampler& sampler = s.sampler();
        sampler.start_pixel_sample({x, y}, index, first_dimension);
        std::vector<float> out;
        for (int d = 0; d < requests; ++d) {
            if (pairs) {
                const Vec2 v = sampler.get2d();
                out.insert(out.end(), {v.x, v.y});
            } else {
                out.push_back(sampler.get1d());
            }
        }
        return out;
    });
    m.def("mis_weight", [](const std::string& h, float a, float b) {
        return mis::weight(mis::heuristic_from_name(h), a, b);
    });
    m.def("compare_image_files", [](const std::string& test, const std::string& reference) {
        const ImageMetrics metrics = compare_images(read_image(test), read_image(reference));
        return py::module_::import("json").attr("loads")(metrics_json(metrics).dump());
    });
}

void bind_bench_loops(py::module_& m) {
    m.def("time_cosine_hemisphere", [](py::handle u_obj) {
        const FloatArray u = float_rows(u_obj, "u", 2);
        const float* in = u.data();
        const size_t n = size_t(u.shape(0));
        py::gil_scoped_release release;
        return seconds([&] {
            std::vector<Vec3> w(n);
            for (size_t i = 0; i < n; ++i) w[i] = sample_cosine_hemisphere(load2(in + 2 * i));
            if (w[n / 2].z < 0) throw std::logic_error("unreachable: keeps the loop");
        });
    });
    m.def("time_bsdf_sample",
          [](const PyBsdf& b, py::handle wo_obj, py::handle ul_obj, py::handle u_obj) {
              const FloatArray wo = float_rows(wo_obj, "wo", 3);
              const FloatArray ul = float_rows(ul_obj, "u_lobe", 0, wo.shape(0));
              const FloatArray u = float_rows(u_obj, "u", 2, wo.shape(0));
              const float *o = wo.data(), *l = ul.data(), *uu = u.data();
              const size_t n = size_t(wo.shape(0));
              py::gil_scoped_release release;
              // The outputs of PyBsdf::sample, in std::vectors.
              return seconds([&] {
                  std::vector<Vec3> wi(n), f(n);
                  std::vector<float> pdf(n), eta(n);
                  std::vector<uint8_t> flags(n), valid(n);
                  for (size_t i = 0; i < n; ++i) {
                      const auto s = b.bsdf().sample(load3(o + 3 * i), l[i], load2(uu + 2 * i));
                      valid[i] = s.has_value();
                      const BsdfSample r = s.value_or(BsdfSample{{}, {}, 0, 0, 0});
                      wi[i] = r.wi, f[i] = {r.f.r, r.f.g, r.f.b}, pdf[i] = r.pdf;
                      flags[i] = r.flags, eta[i] = r.eta;
                  }
                  if (!(pdf[n / 2] >= 0)) throw std::logic_error("unreachable: keeps the loop");
              });
          });
}

} // namespace

void bind_reference(py::module_& m) {
    bind_warp_reference(m);
    bind_object_reference(m);
    bind_bench_loops(m);
}

} // namespace lumis::python
