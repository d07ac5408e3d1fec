// stl.h: reading and writing STL triangle meshes (ASCII and binary).
//
// Design note. Format detection follows the only rule that is reliable in practice: a file is
// binary when its size is exactly 84 + 50 n bytes, n being the little-endian uint32 at byte 80
// (so a binary file whose 80-byte header happens to start with "solid" still reads as binary).
// Otherwise it must be ASCII, starting with "solid" (after optional white space). Keywords are
// case-insensitive, several solids in one file are accepted, the facet normals stored in the
// file are ignored (normals always come from the vertex order, right-hand rule). Coordinates are
// multiplied by `scale` (e.g. 1e-3 for a file in millimetres), identical vertices are welded
// exactly, and the mesh is validated. Every failure throws InputError whose message starts with
// the file path and says what is wrong and what is allowed; ASCII errors carry the line number.
//
// Writing goes to "<path>.tmp" first and is renamed over `path` only when complete, so a
// reader never sees a half-written file. Binary STL stores float32: coordinates round to about
// 7 significant digits; ASCII uses the shortest representation that reads back exactly.
#pragma once

#include <string>

#include "mesh/triangle_mesh.h"

namespace rheo {

// Reads an STL file; `scale` converts file units to metres and must be finite and > 0.
TriangleMesh read_stl(const std::string& path, double scale);

// Writes `mesh` with every coordinate multiplied by `scale_out` (1000 writes millimetres).
// Throws InputError (naming the path) if the file cannot be written or scale_out is not
// finite and > 0.
void write_stl(const std::string& path, const TriangleMesh& mesh, bool binary, double scale_out,
               const std::string& solid_name);

}  // namespace rheo
