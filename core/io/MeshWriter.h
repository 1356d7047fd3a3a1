#pragma once

#include <filesystem>
#include <string>

#include "core/geometry/TriangleMesh.h"

namespace evograsp::io {

// Binary STL bytes of `mesh` as it is (single precision, the format's).
std::string binaryStl(const TriangleMesh& mesh);

// Binary STL of `mesh` as it is (single precision, the format's). Throws Error naming the file.
void writeBinaryStl(const std::filesystem::path& file, const TriangleMesh& mesh);

// OFF text of `mesh` with every coordinate printed to round-trip exactly.
std::string offText(const TriangleMesh& mesh);

// `name` with every character but letters, digits, '-' and '_' made '_': a file name's stem.
std::string fileStem(const std::string& name);

// Writes `text` (any bytes) to `file`. Throws Error naming the file.
void writeTextFile(const std::filesystem::path& file, const std::string& text);

}  // namespace evograsp::io
