// Reads a triangle mesh from a PLY file (Greg Turk's polygon file format), as pbrt-v4's
// `plymesh` shape names it: `Shape "plymesh" "string filename" "mesh.ply"`.
//
// What is read:
//   - formats ascii 1.0, binary_little_endian 1.0 and binary_big_endian 1.0; a path ending in
//     ".gz" is decompressed (zlib) first;
//   - `element vertex N` with x y z (required), nx ny nz (optional: all three or none) and uv
//     as any one of the pairs u v, s t, texture_u texture_v, texture_s texture_t;
//   - `element face M` with a list property `vertex_indices` (or `vertex_index`), of any integer
//     count and index type. Triangles are kept; a polygon of n > 3 vertices becomes the fan
//     (0, i, i + 1), i = 1 … n − 2, so a quad 0 1 2 3 becomes 0 1 2 and 0 2 3 (read_ply says
//     which triangles were quads, when asked);
//   - every other property and element (colours, pbrt's face_indices, edges, …) is skipped, in
//     every format; `comment` and `obj_info` lines are ignored.
//
// Errors: a missing file, a bad header, data that ends early or goes on after the last element,
// a face with fewer than 3 vertices or an index out of range throw lumis::Error naming the file
// and, for data, the element and record number (faces count from 0). Counts are checked against
// the size of the data before anything is allocated, so a header claiming 10¹² vertices is an
// error, not an allocation.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lumis/geometry/triangle_mesh.h"

namespace lumis {

// The mesh of the PLY file at `path`, in the file's own (object) space; positions and indices
// always, normals and uvs when the file has them (else empty). `quads`, when given, receives the
// first triangle of each quad's fan (t: the quad f0 f1 f2 f3 is triangles t = f0 f1 f2 and
// t + 1 = f0 f2 f3), which pbrt-v4 reads as a bilinear patch.
TriangleMesh read_ply(const std::string& path, std::vector<uint32_t>* quads = nullptr);
// The mesh of a PLY file already in memory (not gzipped); `name` stands for the file in errors.
// The fuzz target (fuzz/ply_reader_fuzz.cpp) reads this way, with no file in between.
TriangleMesh read_ply_from_memory(std::string_view bytes, const std::string& name,
                                  std::vector<uint32_t>* quads = nullptr);

} // namespace lumis
