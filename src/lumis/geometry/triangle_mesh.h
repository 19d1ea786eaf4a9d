// A triangle mesh: shared vertex positions and three indices per triangle, in world space.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/math/vec.h"

namespace lumis {

struct TriangleMesh {
    std::vector<Vec3> positions;
    std::vector<uint32_t> indices; // 3 per triangle

    size_t triangle_count() const { return indices.size() / 3; }

    // The quad p0 p1 p2 p3 (in order around its boundary) as two triangles.
    static TriangleMesh quad(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3) {
        return {{p0, p1, p2, p3}, {0, 1, 2, 0, 2, 3}};
    }
};

} // namespace lumis
