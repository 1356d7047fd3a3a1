#pragma once

#include <memory>
#include <optional>

#include <vector>

#include "core/collision/HandCollisionModel.h"
#include "core/collision/LinkGapBound.h"
#include "core/geometry/MeshDistanceField.h"
#include "core/model/HandModel.h"
#include "core/model/ObjectModel.h"
#include "core/search/SearchSpace.h"

namespace evograsp {

struct GraspProblemOptions {
  MeshDistanceFieldOptions distance_field;
  HandCollisionOptions collision;
  std::optional<SearchSpace> space;  // the hand's default space when absent
};

// Everything immutable about planning one hand on one object: the models, the search space and
// the precomputed distance and collision data. Built once (it takes a fraction of a second),
// then shared read-only by every planner thread; per-thread state lives in EvaluationScratch.
class GraspProblem {
 public:
  GraspProblem(HandModel hand, ObjectModel object, GraspProblemOptions options = {});

  const HandModel& hand() const { return hand_; }
  const ObjectModel& object() const { return object_; }
  const SearchSpace& space() const { return space_; }
  const MeshDistanceField& distanceField() const { return *field_; }
  const HandCollisionModel& collision() const { return *collision_; }
  // Per link: gap bounds from exact field distances, for motions (approach, closing) that step
  // by how far a link is from the object.
  const LinkGapBound& linkGapBound(int link) const {
    return gap_bounds_[static_cast<std::size_t>(link)];
  }

 private:
  HandModel hand_;
  ObjectModel object_;
  SearchSpace space_;
  std::unique_ptr<const MeshDistanceField> field_;
  std::unique_ptr<const HandCollisionModel> collision_;
  std::vector<LinkGapBound> gap_bounds_;
};

}  // namespace evograsp
