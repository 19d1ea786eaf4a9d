#include "lumis/geometry/mesh_arrays.h"

#include <fmt/format.h>

#include "lumis/math/error.h"

namespace lumis {

void check_mesh_arrays(std::string_view what, const std::vector<uint32_t>& indices, int per_face,
                       size_t positions, size_t normals, size_t uvs) {
    if (indices.size() % size_t(per_face) != 0)
        throw Error(
            fmt::format("{}: {} indices is not a multiple of {}", what, indices.size(), per_face));
    for (uint32_t i : indices)
        if (i >= positions)
            throw Error(
                fmt::format("{}: index {} out of range (it has {} vertices)", what, i, positions));
    if (normals != 0 && normals != positions)
        throw Error(fmt::format("{}: {} normals for {} vertices", what, normals, positions));
    if (uvs != 0 && uvs != positions)
        throw Error(fmt::format("{}: {} uvs for {} vertices", what, uvs, positions));
}

} // namespace lumis
