#pragma once

#include <functional>
#include <vector>

#include "core/planners/PlanTypes.h"

namespace evograsp::cli {

// A job that keeps `slots` cores busy while it runs (a plan's thread count).
struct SlotJob {
  int slots = 1;
  std::function<void()> run;  // must not throw
};

// Runs the jobs on at most `max_running` std::threads so that the slots of the running jobs
// never exceed `capacity` (a job wider than the capacity runs alone). Jobs start in list order,
// except that one too wide for the free slots lets later narrower ones start first, so no core
// idles while it waits. Once `stop` is requested no job starts; returns when the started ones
// have returned.
void runSlotJobs(const std::vector<SlotJob>& jobs, int max_running, int capacity,
                 const StopToken& stop);

}  // namespace evograsp::cli
