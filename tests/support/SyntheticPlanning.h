#pragma once

// A synthetic planning problem whose answer is known and whose runs take milliseconds: the
// planners' tests use it instead of a hand and an object.
#include <atomic>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/planners/Objective.h"
#include "core/search/SearchSpace.h"

namespace evograsp::test {

// Two DOFs in [0, 1] and two eigengrasps along them with GraspIt!'s amplitude range [-4, 4], as
// from an eigengrasp file without Limits.
inline SearchSpace syntheticSpace() {
  EigenGraspBasis basis = EigenGraspBasis::identity(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  basis.amplitude_min = Eigen::Vector2d::Constant(-4.0);
  basis.amplitude_max = Eigen::Vector2d::Constant(4.0);
  return SearchSpace(Eigen::Isometry3d::Identity(), basis, Eigen::Vector2d(0, 0),
                     Eigen::Vector2d(1, 1));
}

// A bowl with its minimum (energy 0) at `target`, and a forbidden box around the origin in
// (Tx, Ty) that the minimum sits right next to, like a grasp next to the object.
class BowlObjective final : public Objective {
 public:
  explicit BowlObjective(const SearchSpace& space, double delay_us = 0)
      : space_(space), delay_us_(delay_us) {
    target_ = {60, 0, 40, 1.0, 0.5, 1.5, 0.2, -0.3};
  }
  const char* name() const override { return "bowl"; }
  void prepare(int) override {}
  Evaluation evaluate(const double* s, int) override {
    calls_.fetch_add(1, std::memory_order_relaxed);
    if (delay_us_ > 0) {
      const auto until =
          std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(delay_us_);
      while (std::chrono::steady_clock::now() < until) {
      }
    }
    if (std::abs(s[0]) < 50 && std::abs(s[1]) < 50) return {false, 0.0};
    double e = 0;
    for (int k = 0; k < space_.size(); ++k) {
      const double z = (s[k] - target_[static_cast<std::size_t>(k)]) / space_.range(k).width();
      e += 100 * z * z;
    }
    return {true, e};
  }
  bool legal(const double* s) const { return !(std::abs(s[0]) < 50 && std::abs(s[1]) < 50); }
  long calls() const { return calls_; }

 private:
  const SearchSpace& space_;
  double delay_us_;
  std::vector<double> target_;
  std::atomic<long> calls_{0};
};

// Every state collides: planners must say so instead of spinning.
class NeverLegalObjective final : public Objective {
 public:
  const char* name() const override { return "never"; }
  void prepare(int) override {}
  Evaluation evaluate(const double*, int) override { return {false, 0.0}; }
};

}  // namespace evograsp::test
