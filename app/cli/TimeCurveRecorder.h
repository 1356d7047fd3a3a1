#pragma once

#include <cmath>
#include <vector>

#include "core/planners/PlanTypes.h"

namespace evograsp::cli {

struct TimePoint {
  double seconds = 0.0;
  double best = 0.0;
};

// The best energy so far against the planner's wall time, one point per snapshot: the planner's
// own curves count evaluations only, and `compare` also plots against seconds.
class TimeCurveRecorder final : public PlanObserver {
 public:
  void onSnapshot(const PlanSnapshot& s) override {
    if (std::isfinite(s.best_energy)) points_.push_back({s.elapsed_s, s.best_energy});
  }
  const std::vector<TimePoint>& points() const { return points_; }
  std::vector<TimePoint> take() { return std::move(points_); }

 private:
  std::vector<TimePoint> points_;
};

}  // namespace evograsp::cli
