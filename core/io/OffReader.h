#pragma once

#include <string>
#include <string_view>

#include "core/geometry/TriangleMesh.h"

namespace evograsp::io {

// Parses an OFF mesh from the file's bytes: the "OFF" keyword with its optional prefixes (ST,
// C, N: texture coordinates, colours, normals after the position, ignored), the vertex and
// face counts, one vertex per line and one face per line ("n i0 ... in-1", colours after it
// ignored). The counts are checked against the file size before anything is allocated, every
// index against the vertex count. Throws LoadError naming `file`, the line and the value.
TriangleMesh readOff(std::string_view bytes, const std::string& file);

}  // namespace evograsp::io
