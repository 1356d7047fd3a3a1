#pragma once

#include <filesystem>

#include "core/geometry/TriangleMesh.h"

namespace evograsp::io {

// Reads a triangle mesh. Inventor (.iv) and VRML (.wrl) go through Coin, with every shape's
// model matrix applied; everything else (OBJ, STL, PLY, OFF, glTF, DAE, ...) through assimp.
// Throws LoadError naming the file when it is missing, unreadable or has no triangles.
TriangleMesh loadMesh(const std::filesystem::path& file);

// True when the extension is one Coin reads rather than assimp.
bool isInventorFile(const std::filesystem::path& file);

}  // namespace evograsp::io
