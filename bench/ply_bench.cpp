// Loading a PLY mesh of 1M triangles (500k vertices with normals, 1M faces of `uchar` count and
// `int` indices), the size of a detailed pbrt-v4 scene's plymesh: binary little-endian (the
// reader's fast paths), big-endian (its general loops, with byte swapping), gzipped and ASCII.
// The target: the little-endian file in under 0.5 s. Files are written once, to the temp dir.
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <zlib.h>

#include "lumis/geometry/ply_reader.h"

namespace {

constexpr int kVertices = 500'000;
constexpr int kFaces = 1'000'000;

enum class Kind { little, big, gzip, ascii };

// Appends v in the file's byte order.
template <class T>
void put(T v, bool big, std::string& out) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big == (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
    out.append(b, sizeof(T));
}

// A wavy sheet; face f joins vertices f/2, f/2 + 1 and f/2 + 2 (mod N): the reader's work does
// not depend on which vertices a face uses.
std::string mesh_bytes(Kind kind) {
    const bool ascii = kind == Kind::ascii, big = kind == Kind::big;
    std::string out = std::string("ply\nformat ") +
                      (ascii ? "ascii"
                       : big ? "binary_big_endian"
                             : "binary_little_endian") +
                      " 1.0\nelement vertex " + std::to_string(kVertices) +
                      "\nproperty float x\nproperty float y\nproperty float z\n"
                      "property float nx\nproperty float ny\nproperty float nz\n"
                      "element face " +
                      std::to_string(kFaces) +
                      "\nproperty list uchar int vertex_indices\nend_header\n";
    char text[128];
    for (int i = 0; i < kVertices; ++i) {
        const float v[6] = {float(i % 1000), float(i / 1000), 0.01f * float(i % 7), 0, 0, 1};
        if (ascii) {
            std::snprintf(text, sizeof text, "%g %g %g %g %g %g\n", v[0], v[1], v[2], v[3], v[4],
                          v[5]);
            out += text;
        } else {
            for (float x : v) put(x, big, out);
        }
    }
    for (int f = 0; f < kFaces; ++f) {
        const int a = f / 2, b = (a + 1) % kVertices, c = (a + 2) % kVertices;
        if (ascii) {
            std::snprintf(text, sizeof text, "3 %d %d %d\n", a, b, c);
            out += text;
        } else {
            out += char(3);
            for (int i : {a, b, c}) put(int32_t(i), big, out);
        }
    }
    return out;
}

// The file of `kind`, written on first use and removed at exit.
const std::string& mesh_file(Kind kind) {
    struct File {
        std::string path;
        explicit File(Kind kind) {
            const char* names[] = {"le.ply", "be.ply", "le.ply.gz", "ascii.ply"};
            path = (std::filesystem::temp_directory_path() /
                    ("lumis-ply-bench-" + std::to_string(getpid()) + "-" + names[int(kind)]))
                       .string();
            const std::string bytes = mesh_bytes(kind == Kind::gzip ? Kind::little : kind);
            if (kind == Kind::gzip) {
                gzFile f = gzopen(path.c_str(), "wb6");
                gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size()));
                gzclose(f);
            } else {
                std::FILE* f = std::fopen(path.c_str(), "wb");
                std::fwrite(bytes.data(), 1, bytes.size(), f);
                std::fclose(f);
            }
        }
        ~File() { std::filesystem::remove(path); }
    };
    static std::unique_ptr<File> files[4];
    if (!files[int(kind)]) files[int(kind)] = std::make_unique<File>(kind);
    return files[int(kind)]->path;
}

void BM_ReadPly(benchmark::State& state, Kind kind) {
    const std::string& path = mesh_file(kind);
    size_t triangles = 0;
    for (auto _ : state) {
        const lumis::TriangleMesh mesh = lumis::read_ply(path);
        triangles = mesh.triangle_count();
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    if (triangles != size_t(kFaces)) state.SkipWithError("wrong triangle count");
    state.counters["triangles/s"] = benchmark::Counter(
        double(triangles) * double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["MB"] = double(std::filesystem::file_size(path)) / 1e6;
}

// Wall-clock time: the 0.5 s target is what a user waits for.
BENCHMARK_CAPTURE(BM_ReadPly, binary_little_endian, Kind::little)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ReadPly, binary_big_endian, Kind::big)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ReadPly, binary_little_endian_gz, Kind::gzip)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ReadPly, ascii, Kind::ascii)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
