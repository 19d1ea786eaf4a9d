// The pbrt-v4 parser's speed on what dominates real scene files: a large ASCII triangle mesh
// (positions, normals and uv with the 6–7 digits exporters write, then the index list). The
// target does nothing, so the figure is the tokenizer and number parsing alone, in bytes/s.
#include <cstdio>
#include <string>

#include <benchmark/benchmark.h>

#include "lumis/sampling/rng.h"
#include "lumis/scene/pbrt/parser.h"

namespace {

using namespace lumis::pbrt;

class NullTarget : public ParserTarget {
  public:
    void identity(const FileLocation&) override {}
    void translate(double, double, double, const FileLocation&) override {}
    void scale(double, double, double, const FileLocation&) override {}
    void rotate(double, double, double, double, const FileLocation&) override {}
    void look_at(double, double, double, double, double, double, double, double, double,
                 const FileLocation&) override {}
    void concat_transform(const std::array<double, 16>&, const FileLocation&) override {}
    void transform(const std::array<double, 16>&, const FileLocation&) override {}
    void coordinate_system(const std::string&, const FileLocation&) override {}
    void coord_sys_transform(const std::string&, const FileLocation&) override {}
    void reverse_orientation(const FileLocation&) override {}
    void active_transform(const std::string&, const FileLocation&) override {}
    void transform_times(double, double, const FileLocation&) override {}
    void option(const std::string&, const std::string&, const FileLocation&) override {}
    void color_space(const std::string&, const FileLocation&) override {}
    void camera(const std::string&, const ParamList&, const FileLocation&) override {}
    void film(const std::string&, const ParamList&, const FileLocation&) override {}
    void sampler(const std::string&, const ParamList&, const FileLocation&) override {}
    void pixel_filter(const std::string&, const ParamList&, const FileLocation&) override {}
    void integrator(const std::string&, const ParamList&, const FileLocation&) override {}
    void accelerator(const std::string&, const ParamList&, const FileLocation&) override {}
    void make_named_medium(const std::string&, const ParamList&, const FileLocation&) override {}
    void medium_interface(const std::string&, const std::string&, const FileLocation&) override {}
    void world_begin(const FileLocation&) override {}
    void attribute_begin(const FileLocation&) override {}
    void attribute_end(const FileLocation&) override {}
    void attribute(const std::string&, const ParamList&, const FileLocation&) override {}
    void transform_begin(const FileLocation&) override {}
    void transform_end(const FileLocation&) override {}
    void texture(const std::string&, const std::string&, const std::string&, const ParamList&,
                 const FileLocation&) override {}
    void material(const std::string&, const ParamList&, const FileLocation&) override {}
    void make_named_material(const std::string&, const ParamList&, const FileLocation&) override {}
    void named_material(const std::string&, const FileLocation&) override {}
    void light_source(const std::string&, const ParamList&, const FileLocation&) override {}
    void area_light_source(const std::string&, const ParamList&, const FileLocation&) override {}
    void shape(const std::string&, const ParamList& p, const FileLocation&) override {
        benchmark::DoNotOptimize(p.params().data());
    }
    void object_begin(const std::string&, const FileLocation&) override {}
    void object_end(const FileLocation&) override {}
    void object_instance(const std::string&, const FileLocation&) override {}
    void end_of_files() override {}
};

// About 20 MB: `vertices` positions, normals and uv, two triangles per vertex.
std::string mesh_text(int vertices) {
    lumis::Pcg32 rng(7, 1);
    std::string text = "WorldBegin\nShape \"trianglemesh\"\n";
    char buf[32];
    const auto list = [&](const char* decl, int count, auto value) {
        text += decl;
        text += " [\n";
        for (int i = 0; i < count; ++i) {
            const int n = value(buf, i);
            text.append(buf, n);
            text += (i % 12 == 11) ? '\n' : ' ';
        }
        text += "]\n";
    };
    const auto real = [&](char* b, int) {
        return std::snprintf(b, 32, "%.6f", 200 * rng.next_float() - 100);
    };
    list("  \"point3 P\"", 3 * vertices, real);
    list("  \"normal N\"", 3 * vertices, real);
    list("  \"point2 uv\"", 2 * vertices, real);
    list("  \"integer indices\"", 6 * vertices,
         [&](char* b, int) { return std::snprintf(b, 32, "%u", rng.next_u32() % vertices); });
    return text;
}

void BM_PbrtParseTriangleMesh(benchmark::State& state) {
    static const std::string text = mesh_text(160000);
    NullTarget target;
    for (auto _ : state) parse_string(text, target, "mesh.pbrt");
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.size()));
    state.counters["MB"] = double(text.size()) / 1e6;
}
BENCHMARK(BM_PbrtParseTriangleMesh)->Unit(benchmark::kMillisecond);

} // namespace
