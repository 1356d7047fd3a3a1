#include "core/planners/Objective.h"

namespace evograsp {

void ContactEnergyObjective::prepare(int workers) {
  if (static_cast<int>(scratch_.size()) < workers) scratch_ = makeScratch(problem_, workers);
}

}  // namespace evograsp
