#include "core/evaluation/GraspProblem.h"

#include <algorithm>
#include <future>

#include "core/Errors.h"
#include "core/cache/CachedDistanceField.h"
#include "core/energy/AutoVirtualContacts.h"

namespace evograsp {

GraspProblem::GraspProblem(HandModel hand, ObjectModel object, GraspProblemOptions options)
    : hand_(std::move(hand)),
      object_(std::move(object)),
      space_(options.space ? *options.space : SearchSpace::forHand(hand_)),
      contact_mode_(resolveContactMode(options.contacts, hand_)),
      preset_contacts_(hand_.virtual_contacts),
      object_inverted_(signedVolume(object_.mesh) < 0) {
  if (contact_mode_ == ContactMode::Preset && hand_.virtual_contacts.empty())
    throw InvalidArgument(hand_.source_file + ": hand '" + hand_.name +
                          "' has no virtual contacts for the preset contact mode; choose the "
                          "live or auto contact mode");
  if (contact_mode_ == ContactMode::Auto) hand_.virtual_contacts = generateVirtualContacts(hand_);
  // The collision model does not need the field, so the two load side by side, each from the
  // cache when it holds them. The future waits in its destructor, also when the field throws.
  auto collision = std::async(std::launch::async, [this, &options] {
    return std::make_unique<const HandCollisionModel>(hand_, object_.mesh, options.collision,
                                                      options.cache);
  });
  field_ = cachedDistanceField(object_.mesh, options.distance_field, options.cache, options.pool,
                               options.field_fill);
  collision_ = collision.get();
  gap_bounds_.reserve(hand_.links.size());
  for (const Link& link : hand_.links) gap_bounds_.emplace_back(link.mesh);
  const int max_amplitudes =
      std::min(options.self_cells_max_amplitudes, SelfCollisionCells::kMaxAmplitudes);
  if (space_.amplitudeCount() <= max_amplitudes && !collision_->selfPairs().empty())
    self_cells_ =
        std::make_unique<SelfCollisionCells>(hand_, space_, *collision_, options.self_cells);
}

std::unique_ptr<GraspProblem> withContactMode(const GraspProblem& problem,
                                              std::optional<ContactMode> mode,
                                              const BuildCache* cache) {
  HandModel hand = problem.hand();
  hand.virtual_contacts = problem.presetContacts();
  GraspProblemOptions options;
  options.space = problem.space();
  options.cache = cache;
  options.contacts = mode;
  return std::make_unique<GraspProblem>(std::move(hand), problem.object(), options);
}

}  // namespace evograsp
