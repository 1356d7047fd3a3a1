#pragma once

#include <nlohmann/json.hpp>

#include "core/planners/PlanTypes.h"

namespace evograsp {

// A plan result's counters under the field names of `evograsp-cli plan`'s output, which
// sessions saved by the GUI share: one list of fields, so a counter added to PlanResult reaches
// the CLI and saved sessions alike.
inline void writePlanCounters(const PlanResult& r, nlohmann::json& out) {
  out["evaluations"] = r.evaluations;
  out["illegal_repeats"] = r.illegal_repeats;
  out["capped_repeats"] = r.capped_repeats;
  out["parent_copies"] = r.parent_copies;
  out["generations"] = r.generations;
  out["seconds"] = r.seconds;
  out["stop_reason"] = toString(r.stop_reason);
}

// The counters back from such a document; absent ones (older sessions) read as 0. The stop
// reason is only written: nothing that loads a session reads it.
inline void readPlanCounters(const nlohmann::json& j, PlanResult& r) {
  r.evaluations = j.value("evaluations", 0L);
  r.illegal_repeats = j.value("illegal_repeats", 0L);
  r.capped_repeats = j.value("capped_repeats", 0L);
  r.parent_copies = j.value("parent_copies", 0L);
  r.generations = j.value("generations", 0L);
  r.seconds = j.value("seconds", 0.0);
}

}  // namespace evograsp
