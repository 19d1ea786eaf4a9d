// The C++ objects behind lumis.Bsdf, lumis.AreaLight, lumis.MeshLight and lumis.Sampler: each holds
// the lumis object and loops its calls over arrays. Declared here so that the test-only bindings
// (reference_binding.cpp) call the very same object one value at a time.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "arrays.h"
#include "lumis/bsdfs/bsdf.h"
#include "lumis/geometry/triangle_mesh.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/lights/light_sampler.h"
#include "lumis/samplers/sampler.h"

namespace lumis::python {

class PyBsdf {
  public:
    explicit PyBsdf(std::shared_ptr<const Bsdf> bsdf) : bsdf_(std::move(bsdf)) {}
    FloatArray eval(py::handle wo, py::handle wi) const;
    FloatArray pdf(py::handle wo, py::handle wi) const;
    // {wi, f, pdf, flags, eta, valid}; where sample() gives none, valid is False and the rest 0.
    py::dict sample(py::handle wo, py::handle u_lobe, py::handle u) const;
    const Bsdf& bsdf() const { return *bsdf_; }

  private:
    std::shared_ptr<const Bsdf> bsdf_;
};

class PyLight {
  public:
    PyLight(std::shared_ptr<const Shape> shape, std::array<float, 3> radiance,
            const std::string& sampling, bool two_sided, float scale);
    // {wi, li, pdf, point, normal, valid} from receivers at p with normals n (zero: a point in
    // space), for u in [0,1)²; where sample_li gives none, valid is False and the rest 0.
    py::dict sample_li(py::handle p, py::handle n, py::handle u) const;
    FloatArray pdf_li(py::handle p, py::handle n, py::handle wi) const;
    const DiffuseAreaLight& light() const { return light_; }

  private:
    DiffuseAreaLight light_;
};

// An emitting triangle mesh as a scene makes it (Scene::add_mesh): one light per triangle, a
// triangle chosen by its share of the mesh's area through the scene's uniform LightSampler.
class PyMeshLight {
  public:
    PyMeshLight(TriangleMesh mesh, std::array<float, 3> radiance, const std::string& sampling,
                bool two_sided, float scale);
    // {wi, li, pdf, point, normal, triangle, pmf, valid} for u in [0,1)³: u[:, 0] chooses the
    // triangle (with probability pmf), u[:, 1:] samples it; pdf is pmf times the triangle's
    // density, as the integrator weighs a light sample.
    py::dict sample_li(py::handle p, py::handle n, py::handle u) const;
    // The density of wi over the whole mesh: Σ_k pmf_k · pdf_k(wi), in triangle order.
    FloatArray pdf_li(py::handle p, py::handle n, py::handle wi) const;
    const std::vector<DiffuseAreaLight>& lights() const { return lights_; }
    const LightSampler& selection() const { return selection_; }

  private:
    std::shared_ptr<const TriangleMesh> mesh_;
    std::vector<DiffuseAreaLight> lights_;
    LightSampler selection_;
};

class PySampler {
  public:
    PySampler(const std::string& name, const std::string& randomize, uint64_t seed, int spp,
              std::array<int, 2> resolution);
    // values[p, i, d] for pixel p, sample first_index + i and the d-th request after
    // first_dimension: get1d() (shape (P, count, dimensions)) or get2d(), each request two
    // dimensions served as one pair (shape (P, count, dimensions, 2)).
    py::array values(py::handle pixels, uint32_t first_index, int count, int dimensions,
                     uint32_t first_dimension, const std::string& kind);
    Sampler& sampler() const { return *sampler_; }
    int spp() const { return spp_; }

  private:
    std::unique_ptr<Sampler> sampler_;
    int spp_;
};

} // namespace lumis::python
