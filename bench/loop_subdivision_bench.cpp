// Loop subdivision (geometry/loop_subdivision.h): milliseconds per loop_subdivide of pbrt's
// killeroo (8316 triangles) at levels 1 to 3, and of a 100k-triangle grid at level 1.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "lumis/geometry/loop_subdivision.h"

namespace {

using namespace lumis;

struct Input {
    std::vector<Vec3> positions;
    std::vector<uint32_t> indices;
};

// Crudely reads the numbers of `"type name" [ … ]` from a pbrt file.
std::vector<double> pbrt_array(const std::string& text, const std::string& name) {
    const size_t open = text.find('[', text.find("\"" + name + "\""));
    std::istringstream in(text.substr(open + 1, text.find(']', open) - open - 1));
    std::vector<double> values;
    for (double x; in >> x;) values.push_back(x);
    return values;
}

Input killeroo() {
    std::ifstream file(std::string(LUMIS_SHARED_DIR) +
                       "/scenes/killeroo-simple/geometry/killeroo.pbrt");
    const std::string text((std::istreambuf_iterator<char>(file)), {});
    Input k;
    for (double i : pbrt_array(text, "integer indices")) k.indices.push_back(uint32_t(i));
    const std::vector<double> p = pbrt_array(text, "point3 P");
    for (size_t i = 0; i + 2 < p.size(); i += 3)
        k.positions.push_back({float(p[i]), float(p[i + 1]), float(p[i + 2])});
    return k;
}

// A bumpy n × n grid of squares, each split in two.
Input grid(int n) {
    Input m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            m.positions.push_back({float(i), float(j), std::sin(0.3f * float(i * j))});
    const auto at = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                               at(i + 1, j + 1), at(i, j + 1)});
    return m;
}

void run(benchmark::State& state, const Input& m, int levels) {
    size_t triangles = 0;
    for (auto _ : state) {
        const TriangleMesh s = loop_subdivide(m.positions, m.indices, levels);
        triangles = s.triangle_count();
        benchmark::DoNotOptimize(s.positions.data());
    }
    state.counters["out_triangles"] = double(triangles);
}

void BM_LoopSubdivideKilleroo(benchmark::State& state) {
    static const Input k = killeroo();
    run(state, k, int(state.range(0)));
}
BENCHMARK(BM_LoopSubdivideKilleroo)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);

void BM_LoopSubdivideGrid100k(benchmark::State& state) {
    static const Input g = grid(224); // 2 · 224² ≈ 100k triangles
    run(state, g, 1);
}
BENCHMARK(BM_LoopSubdivideGrid100k)->Unit(benchmark::kMillisecond);

} // namespace
