// libFuzzer target of the PLY reader (geometry/ply_reader.h): any bytes either read as a mesh
// whose indices all lie within its vertices, or throw lumis::Error. Any other exception, a
// crash, a leak or a sanitizer report is a finding. Seeds: fuzz/corpus/ply_reader/ (each also
// runs as a regular test, tests/geometry/ply_corpus_test.cpp). Gzip is zlib's and is not fuzzed.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "lumis/geometry/ply_reader.h"
#include "lumis/math/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const lumis::TriangleMesh mesh =
            lumis::read_ply_from_memory({reinterpret_cast<const char*>(data), size}, "fuzz.ply");
        if (mesh.indices.size() % 3 != 0) std::abort();
        for (const uint32_t i : mesh.indices)
            if (i >= mesh.positions.size()) std::abort();
        if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) std::abort();
        if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size()) std::abort();
    } catch (const lumis::Error&) {
    }
    return 0;
}
