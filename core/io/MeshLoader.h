#pragma once

#include <filesystem>
#include <string>

#include "core/geometry/TriangleMesh.h"

namespace evograsp::io {

// Reads a triangle mesh. OFF and PLY go through the project's own parsers (OffReader,
// PlyReader), which check every count and index. Inventor (.iv) and VRML (.wrl) go through
// Coin, with every shape's model matrix applied, and everything else (OBJ, STL, glTF, DAE, ...)
// through assimp; both run in a child process (IsolatedMeshRead), so that a reader crashing or
// hanging on a malformed file ends in an error. Throws LoadError naming the file when it is
// missing, unreadable, malformed or has no triangles.
TriangleMesh loadMesh(const std::filesystem::path& file);

// Throws LoadError naming `file` when a coordinate of the mesh, in millimetres, lies beyond
// kMaxCoordinateMm: such a body is no graspable object, and later stages (distance fields,
// welding) size grids and integer keys from its extent.
constexpr double kMaxCoordinateMm = 1e6;
void checkMeshExtent(const TriangleMesh& mesh, const std::string& file);

// True when the extension is one Coin reads rather than assimp.
bool isInventorFile(const std::filesystem::path& file);

}  // namespace evograsp::io
