#pragma once

#include <QString>

#include "core/planners/PlanTypes.h"
#include "ui/PlannerSettings.h"

namespace evograsp::ui {

// What a run counts and where it ends, in the planner's own unit: GA and evo generations, SA
// steps (after K0), random-search evaluations. A zero limit is no limit.
struct RunLimits {
  QString unit = QStringLiteral("generation");
  bool counts_evaluations = false;  // the counter is the evaluation count (random search)
  long total = 0;
  long max_evaluations = 0;
  double time_limit_s = 0.0;
};
RunLimits runLimits(const PlannerSettings& settings);

// One progress reading, the same for the planner dialog and the 3D view's label.
struct ProgressReadout {
  QString counter;        // "generation 1,071 / 5,000", or "generation 1,071" without a limit
  double fraction = -1;   // of the run by its nearest limit, in [0, 1]; -1 with none
  QString eta;            // "ETA 12 s"; empty until there is a fraction to go by
  QString rate;           // "34,120 evaluations/s"
};
// `elapsed_s` is the running time without pauses.
ProgressReadout progressReadout(const RunLimits& limits, const PlanSnapshot& snapshot);

// "Finished: 5,000 generations in 8.9 s", "Stopped after 44.6 s; results kept", ...
QString finishMessage(const RunLimits& limits, const PlanResult& result);

// 1234567 → "1,234,567": counts a user reads at a glance.
QString groupedNumber(long value);

}  // namespace evograsp::ui
