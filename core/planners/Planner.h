#pragma once

#include <cstdint>

#include "core/planners/PlanTypes.h"

namespace evograsp {

// What every search planner is to its callers (the CLI, the GUI's runner, `compare`, tests):
// run once for a seed, report snapshots to an observer, and return early when the stop token
// says so, keeping everything found so far.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlanResult run(std::uint64_t seed, PlanObserver* observer = nullptr,
                         const StopToken* stop = nullptr) = 0;
};

}  // namespace evograsp
