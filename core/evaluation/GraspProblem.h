#pragma once

#include <memory>
#include <optional>

#include <vector>

#include "core/collision/HandCollisionModel.h"
#include "core/collision/LinkGapBound.h"
#include "core/collision/SelfCollisionCells.h"
#include "core/energy/ContactMode.h"
#include "core/geometry/MeshDistanceField.h"
#include "core/model/HandModel.h"
#include "core/model/ObjectModel.h"
#include "core/search/SearchSpace.h"

namespace evograsp {

class BuildCache;
class ThreadPool;

struct GraspProblemOptions {
  MeshDistanceFieldOptions distance_field;
  HandCollisionOptions collision;
  std::optional<SearchSpace> space;  // the hand's default space when absent
  // Self-collision cells over the amplitude box are built for spaces with at most this many
  // amplitudes (never more than SelfCollisionCells::kMaxAmplitudes); 0 turns them off. Three
  // amplitudes need so many cells that uniformly drawn states get slower (Barrett with three
  // made-up amplitudes: +44% per state after 150k states), though GA runs still gain; hence 2.
  int self_cells_max_amplitudes = 2;
  SelfCollisionCellsOptions self_cells;
  // Where the object's distance field is kept between runs (null: built afresh every time).
  const BuildCache* cache = nullptr;
  // Where parallel builds run (null: a pool of the hardware's threads for the build).
  ThreadPool* pool = nullptr;
  // When the object's distance field is filled: at once for planning (and then stored in the
  // cache), or on demand for a few evaluations, which read a small part of it.
  FieldFill field_fill = FieldFill::Now;
  // The contact energy's contacts (defaultContactMode when absent). Auto replaces the hand's
  // virtual contacts with ones generated from its links; preset needs the file's.
  std::optional<ContactMode> contacts;
};

// Everything immutable about planning one hand on one object: the models, the search space and
// the precomputed distance and collision data. Built once (it takes a fraction of a second),
// then shared read-only by every planner thread; per-thread state lives in EvaluationScratch.
class GraspProblem {
 public:
  // Throws InvalidArgument, naming the hand file, for the preset contact mode on a hand without
  // virtual contacts (and for auto when none can be generated): never a silent energy of 0.
  GraspProblem(HandModel hand, ObjectModel object, GraspProblemOptions options = {});
  // The self-collision cells refer to the hand and the space held here, so the problem stays put.
  GraspProblem(const GraspProblem&) = delete;
  GraspProblem& operator=(const GraspProblem&) = delete;

  // With the auto contact mode, its virtual contacts are the generated ones.
  const HandModel& hand() const { return hand_; }
  ContactMode contactMode() const { return contact_mode_; }
  // The hand file's own virtual contacts, whatever the mode.
  const std::vector<VirtualContact>& presetContacts() const { return preset_contacts_; }
  const ObjectModel& object() const { return object_; }
  const SearchSpace& space() const { return space_; }
  const MeshDistanceField& distanceField() const { return *field_; }
  const HandCollisionModel& collision() const { return *collision_; }
  // Per link: gap bounds from exact field distances, for motions (approach, closing) that step
  // by how far a link is from the object.
  const LinkGapBound& linkGapBound(int link) const {
    return gap_bounds_[static_cast<std::size_t>(link)];
  }
  // The self pairs proven apart per cell of the amplitude box, for postures made by the space
  // (evaluateState); null when the space has too many amplitudes or the hand no self pairs.
  const SelfCollisionCells* selfCollisionCells() const { return self_cells_.get(); }
  // True when the object's triangles face inward (negative signed volume): contact normals taken
  // from its faces must be flipped, or ε would change sign. Found once here: the contact search
  // asks for every final grasp, and the sum over a large mesh is not free.
  bool objectInverted() const { return object_inverted_; }

 private:
  HandModel hand_;
  ObjectModel object_;
  SearchSpace space_;
  ContactMode contact_mode_;
  std::vector<VirtualContact> preset_contacts_;
  std::unique_ptr<const MeshDistanceField> field_;
  std::unique_ptr<const HandCollisionModel> collision_;
  std::vector<LinkGapBound> gap_bounds_;
  std::unique_ptr<const SelfCollisionCells> self_cells_;
  bool object_inverted_ = false;
};

// The same hand (with its file's contacts), object and search space in another contact mode
// (absent: the hand's default), for a choice made after loading. The distance field comes from
// `cache` when it holds it. Throws as the constructor does.
std::unique_ptr<GraspProblem> withContactMode(const GraspProblem& problem,
                                              std::optional<ContactMode> mode,
                                              const BuildCache* cache = nullptr);

}  // namespace evograsp
