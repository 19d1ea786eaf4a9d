// The checks every indexed mesh (triangles, bilinear patches) makes of its arrays: whole faces of
// `per_face` indices, every index a vertex, and per-vertex normals and uvs, if given, one per
// vertex. Throws lumis::Error naming the mesh (`what`).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace lumis {

void check_mesh_arrays(std::string_view what, const std::vector<uint32_t>& indices, int per_face,
                       size_t positions, size_t normals, size_t uvs);

} // namespace lumis
