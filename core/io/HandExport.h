#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/model/HandModel.h"

namespace evograsp::io {

enum class HandFormat { Urdf, Mjcf, GraspIt };

// "urdf", "mjcf" or "graspit"; throws InvalidArgument otherwise.
HandFormat parseHandFormat(const std::string& name);

struct HandExportResult {
  std::filesystem::path file;         // the hand's main file in the folder
  std::vector<std::string> warnings;  // what the format cannot hold and was left out
};

// Writes `hand` as a new folder `dir` (absent, or empty) in `format`: its main file, one mesh
// file per link, and for URDF and MJCF the sidecar (HandSidecar.h) with what those formats do not
// hold, with the eigengrasp and virtual-contact files. Loading the main file back gives the same
// DOFs and link geometry. Everything is written to a staging folder beside `dir` and loaded back
// before it takes `dir`'s name, so a failure leaves nothing behind. Throws Error naming the
// folder, or the loader's LoadError when the written hand does not load.
HandExportResult exportHand(const HandModel& hand, HandFormat format,
                            const std::filesystem::path& dir);

}  // namespace evograsp::io
