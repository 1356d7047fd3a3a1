#include "core/planners/PlanTypes.h"

#include <algorithm>
#include <cmath>

namespace evograsp {

void PerformanceCurves::record(long evaluations_so_far, double generation_best,
                               double best_so_far) {
  sum_generation_best_ += generation_best;
  sum_best_so_far_ += best_so_far;
  const double n = static_cast<double>(best.size() + 1);
  evaluations.push_back(evaluations_so_far);
  best.push_back(best_so_far);
  online.push_back(sum_generation_best_ / n);
  offline.push_back(sum_best_so_far_ / n);
}

void PerformanceCurves::append(const CurvePoint& p) {
  evaluations.push_back(p.evaluations);
  best.push_back(p.best);
  online.push_back(p.online);
  offline.push_back(p.offline);
}

BestList::BestList(const SearchSpace& space, double object_max_radius, std::size_t capacity,
                   double min_distance)
    : space_(space),
      max_radius_(object_max_radius),
      capacity_(std::max<std::size_t>(1, capacity)),
      min_distance_(min_distance) {}

// GraspIt!'s state distance (graspit-notes §6.3) on cached approach-frame poses.
double BestList::distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) const {
  const double radius = max_radius_ > 0 ? max_radius_ : 200.0;
  const double d_t = (a.translation() - b.translation()).norm() / radius;
  const Eigen::Matrix3d R = a.linear() * b.linear().transpose();
  const double cos_angle = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const double d_r = 0.5 * std::acos(cos_angle) / M_PI;
  return std::max(d_t, d_r);
}

bool BestList::offer(double energy, const double* state) {
  if (!(energy < std::numeric_limits<double>::infinity())) return false;
  if (entries_.size() >= capacity_ && !(energy < entries_.back().energy)) return false;
  const Eigen::Isometry3d pose = space_.approachPose(state);
  // Of states standing for the same place only the best stays: refuse the candidate if a
  // close one is at least as good, else it replaces every close, worse one.
  std::vector<std::size_t> replaced;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (distance(poses_[i], pose) >= min_distance_) continue;
    if (entries_[i].energy <= energy) return false;
    replaced.push_back(i);
  }
  for (auto it = replaced.rbegin(); it != replaced.rend(); ++it) {
    entries_.erase(entries_.begin() + static_cast<long>(*it));
    poses_.erase(poses_.begin() + static_cast<long>(*it));
  }
  const auto at = std::upper_bound(entries_.begin(), entries_.end(), energy,
                                   [](double e, const ScoredState& x) { return e < x.energy; });
  const auto index = at - entries_.begin();
  entries_.insert(at, ScoredState{energy, std::vector<double>(state, state + space_.size())});
  poses_.insert(poses_.begin() + index, pose);
  if (entries_.size() > capacity_) {
    entries_.resize(capacity_);
    poses_.resize(capacity_);
  }
  return true;
}

const char* toString(StopReason reason) {
  switch (reason) {
    case StopReason::Generations:
      return "generations";
    case StopReason::Steps:
      return "steps";
    case StopReason::Evaluations:
      return "evaluations";
    case StopReason::TimeLimit:
      return "time_limit";
    case StopReason::TargetEnergy:
      return "target_energy";
    case StopReason::StopRequested:
      return "stop_requested";
  }
  return "unknown";
}

}  // namespace evograsp
