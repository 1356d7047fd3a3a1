#pragma once

#include <vector>

#include "core/evaluation/PreGraspEvaluator.h"

namespace evograsp {

// What a planner minimises. Each worker thread w calls evaluate(state, w) with its own index;
// implementations keep per-worker scratch, so calls for different workers may run at once.
class Objective {
 public:
  virtual ~Objective() = default;
  virtual const char* name() const = 0;
  // Allocates scratch for `workers` threads; call before evaluating.
  virtual void prepare(int workers) = 0;
  virtual Evaluation evaluate(const double* state, int worker) = 0;
};

// Q_pre: the pre-grasp contact energy of a state (illegal states are reported as such).
class ContactEnergyObjective final : public Objective {
 public:
  explicit ContactEnergyObjective(const GraspProblem& problem) : problem_(problem) {}
  const char* name() const override { return "contact"; }
  void prepare(int workers) override;
  Evaluation evaluate(const double* state, int worker) override {
    return evaluateState(problem_, state, scratch_[static_cast<std::size_t>(worker)]);
  }

 private:
  const GraspProblem& problem_;
  std::vector<EvaluationScratch> scratch_;
};

}  // namespace evograsp
