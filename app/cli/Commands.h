#pragma once

#include <nlohmann/json.hpp>

#include "app/cli/CommandLine.h"

namespace evograsp::cli {

// Each command returns its JSON result; main prints it. Errors are thrown (evograsp::Error for
// bad input, UsageError for bad arguments) and main reports them on stderr.
nlohmann::json runInfo(const CommandLine& args);
nlohmann::json runEnergy(const CommandLine& args);
nlohmann::json runPlan(const CommandLine& args);
nlohmann::json runQuality(const CommandLine& args);
nlohmann::json runRender(const CommandLine& args);
nlohmann::json runCompare(const CommandLine& args);
nlohmann::json runExportHand(const CommandLine& args);
nlohmann::json runSimulate(const CommandLine& args);
nlohmann::json runBatch(const CommandLine& args);
nlohmann::json runDb(const CommandLine& args);

}  // namespace evograsp::cli
