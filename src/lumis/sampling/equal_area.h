// The equal-area octahedral map between the unit square and the sphere of directions
// (Clarberg, "Fast Equal-Area Mapping of the (Hemi)Sphere using SIMD", JGT 2008), the layout of
// pbrt-v4's environment maps. Area-preserving: a uniform point of the square is a uniform
// direction, so a map's texel pdf p(u, v) becomes p(u, v) / (4π) per unit solid angle.
//
// The square's centre is +z, its corners −z; the four triangles of the octahedron's upper half
// fill the diamond |2u − 1| + |2v − 1| ≤ 1, the lower half the four corners. The signs of x and y
// follow those of 2u − 1 and 2v − 1.
#pragma once

#include "lumis/math/vec.h"

namespace lumis {

Vec3 equal_area_square_to_sphere(Vec2 p);
// The inverse: a unit direction to its point in [0, 1]².
Vec2 equal_area_sphere_to_square(Vec3 d);

} // namespace lumis
