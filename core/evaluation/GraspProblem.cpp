#include "core/evaluation/GraspProblem.h"

#include <algorithm>

namespace evograsp {

GraspProblem::GraspProblem(HandModel hand, ObjectModel object, GraspProblemOptions options)
    : hand_(std::move(hand)),
      object_(std::move(object)),
      space_(options.space ? *options.space : SearchSpace::forHand(hand_)),
      field_(std::make_unique<MeshDistanceField>(object_.mesh, options.distance_field)),
      collision_(std::make_unique<HandCollisionModel>(hand_, object_.mesh, options.collision)),
      object_inverted_(signedVolume(object_.mesh) < 0) {
  gap_bounds_.reserve(hand_.links.size());
  for (const Link& link : hand_.links) gap_bounds_.emplace_back(link.mesh);
  const int max_amplitudes =
      std::min(options.self_cells_max_amplitudes, SelfCollisionCells::kMaxAmplitudes);
  if (space_.amplitudeCount() <= max_amplitudes && !collision_->selfPairs().empty())
    self_cells_ =
        std::make_unique<SelfCollisionCells>(hand_, space_, *collision_, options.self_cells);
}

}  // namespace evograsp
