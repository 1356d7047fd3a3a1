#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/CompareOptions.h"
#include "app/cli/CompareRun.h"

namespace evograsp::cli {

// Per pair, two PNGs in the output folder: the mean best energy against evaluations
// (<hand>-<object>-evaluations.png) and against seconds (...-seconds.png), one line per planner,
// the mean over its finished runs taken step-wise on a common grid. Pairs without a finished run
// get none. Returns the files written; none when the CLI was built without Qt. Throws Error
// when a PNG cannot be written.
std::vector<std::filesystem::path> writeComparePlots(const std::vector<RunRow>& rows,
                                                     const std::vector<ModelPair>& pairs,
                                                     const CompareOptions& options,
                                                     const std::string& energy_label);

// The file-name stem of a pair's plots: "<hand>-<object>", with anything unsafe replaced.
std::string plotStem(const ModelPair& pair);

}  // namespace evograsp::cli
