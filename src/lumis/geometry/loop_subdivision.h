// Loop subdivision surfaces (Charles Loop, "Smooth Subdivision Surfaces Based on Triangles",
// M.S. thesis, University of Utah, 1987), as pbrt-v4's `loopsubdiv` shape defines them (PBRT 3rd
// ed., sec. 3.8 "Subdivision Surfaces"; PBRT 4th ed. keeps the same code): the control mesh is
// refined `levels` times, every vertex is then moved to its limit position, and each gets the
// normal of the limit surface there.
//
// One refinement step splits every triangle into four at its edge midpoints and places
//   even (old) vertices, interior:  (1 − nβ) v + β Σ neighbours, β = 3/16 (n = 3), 3/(8n) else
//                                   (Warren's simplification of Loop's β, used by pbrt)
//                       boundary:  3/4 v + 1/8 (its two boundary neighbours)
//   odd (edge) vertices, interior:  3/8 (a + b) + 1/8 (c + d)   (c, d opposite the edge ab)
//                        boundary:  1/2 (a + b)
// and the limit masks are, with γ = 1/(n + 3/(8β)),
//   interior:  (1 − nγ) v + γ Σ neighbours;     boundary:  3/5 v + 1/5 (two boundary neighbours).
// A vertex is on the boundary when one of its edges has a single triangle; n is its valence (its
// number of neighbours).
//
// Output, as pbrt's: the old vertices first (in their order), then one per edge in the order the
// edges first appear in the triangle list; each triangle (v0, v1, v2) becomes the corner triangles
// at v0, v1, v2, then the middle one, all wound as it was. levels = 0 gives the limit surface of
// the input mesh itself (pbrt also pushes to the limit at 0 levels).
//
// Normals are unit and agree with the winding: on each triangle, dot(n, (p1 − p0) × (p2 − p0)) > 0
// (outward on a closed mesh whose triangles turn counter-clockwise seen from outside). pbrt-v4's
// Cross(S, T) is exactly this vector negated (its interior ring runs clockwise), and unnormalised.
// Like pbrt, the tangent masks are applied to the limit positions of the ring, not to the control
// points.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/geometry/triangle_mesh.h"
#include "lumis/math/vec.h"

namespace lumis {

// The limit surface after `levels` refinements, with per-vertex limit normals. Throws
// lumis::Error on negative levels, an index count that is not a multiple of 3, an index out of
// range, a triangle that repeats a vertex, a vertex no triangle uses, an edge of more than two
// triangles or two triangles that traverse their edge the same way, and a vertex whose triangles
// form more than one fan.
TriangleMesh loop_subdivide(const std::vector<Vec3>& positions,
                            const std::vector<uint32_t>& indices, int levels);

// The two halves of loop_subdivide, one step each, for those who want to see them (and for the
// tests): one refinement step (control points, no normals), and the limit positions and normals
// of a control mesh (its own indices).
TriangleMesh loop_refine(const std::vector<Vec3>& positions, const std::vector<uint32_t>& indices);
TriangleMesh loop_limit(const std::vector<Vec3>& positions, const std::vector<uint32_t>& indices);

} // namespace lumis
