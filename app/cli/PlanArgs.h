#pragma once

#include <set>
#include <string>

#include "app/cli/CommandLine.h"
#include "core/planners/PlanRequest.h"

namespace evograsp::cli {

// The options that shape a plan, shared by `plan` and `compare`.
std::set<std::string> planOptionNames();

// Planner, energy, parameters, limits, seed and threads from the command line; the planner
// defaults to evo. Throws UsageError for an unknown planner, energy or generator, and
// InvalidArgument for impossible values.
PlanRequest planRequestFromArgs(const CommandLine& args);

// "--range Tz=-250:500,Tx=-100:100": per-variable search ranges.
void applyRanges(const std::string& spec, SearchSpace& space);

}  // namespace evograsp::cli
