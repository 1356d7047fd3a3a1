#pragma once

#include <chrono>
#include <functional>
#include <string>

#include "core/geometry/TriangleMesh.h"

namespace evograsp::io {

// Runs `read` in a forked child process and returns the mesh it built. A third-party reader
// that crashes, aborts on an internal assertion or hangs on a malformed file then ends in a
// LoadError naming `file` (and the signal, or the time limit) instead of taking the whole
// process, and a GUI session with it, down. A LoadError thrown by `read` comes back as it was.
TriangleMesh readInChildProcess(const std::string& file, const std::string& reader_name,
                                const std::function<TriangleMesh()>& read,
                                std::chrono::milliseconds time_limit);

}  // namespace evograsp::io
