#pragma once

#include <string>
#include <string_view>

#include "core/geometry/TriangleMesh.h"

namespace evograsp::io {

// Parses a PLY mesh from the file's bytes, text or binary (either byte order): the vertex
// element's x, y, z and the face element's vertex_indices (or vertex_index) list; every other
// element and property is skipped. The header's counts are checked against the bytes that
// follow it before anything is allocated, every list length against the bytes left and every
// index against the vertex count. Throws LoadError naming `file` and the line (text) or the
// element and record (binary).
TriangleMesh readPly(std::string_view bytes, const std::string& file);

}  // namespace evograsp::io
