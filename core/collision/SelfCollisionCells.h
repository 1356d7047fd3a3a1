#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/collision/HandCollisionModel.h"
#include "core/collision/MeshCollision.h"
#include "core/kinematics/HandState.h"
#include "core/model/HandModel.h"
#include "core/search/SearchSpace.h"

namespace evograsp {

struct SelfCollisionCellsOptions {
  // Splits along one path at most; each halves one amplitude range of the cell.
  int max_depth = 24;
  // Cells kept at most (16 bytes each, allocated up front); once they are used up, cells stop
  // splitting, which only costs speed.
  std::size_t max_cells = std::size_t{1} << 17;
  // A cell splits only after visits_before_split lookups: filling one costs a few evaluations,
  // and a fine cell pays that back only in a region the search keeps coming back to. Cells
  // shallower than eager_depth split on first use instead (fewer than 2^eager_depth of them
  // ever do). That pays for uniformly drawn states, which a GA population soon stops being:
  // there the eager cells cost more than they save, hence 0.
  int visits_before_split = 16;
  int eager_depth = 0;
  // A pair counts as clear of the other link only with this much room beyond the motion bound,
  // far above the rounding of the poses and of the distance walk.
  double slack_mm = 1e-3;
};

// One thread's buffers for filling cells; no allocation once built.
struct SelfCollisionCellsScratch {
  explicit SelfCollisionCellsScratch(const HandModel& hand);

  HandState posture;
  std::vector<double> state;  // a search state holding a cell's centre amplitudes
  Eigen::VectorXd dof_lo, dof_hi;
  std::vector<double> motion;  // per link, the bound of linkMotionBounds
  CollisionScratch walk;
  // Per self pair, the triangles that last kept it from being proven apart: a pair that touches
  // in a region fails again in every smaller cell there, mostly on the same triangles.
  std::vector<TrianglePair> witness;
};

// Which self-collision pairs are proven apart for every posture of a region of the eigengrasp
// amplitude box, so that legality checks can skip them. Planning postures are
// clamp(origin + scale ⊙ Eᵀa), a function of the b amplitudes alone, so for small b the box can
// be cut into cells: a binary tree whose children halve one amplitude range, the one whose DOFs
// move the links most (DOFs clamped over the cell do not move at all, so cells inside a clamped
// region stay long in the amplitudes that drive only clamped DOFs).
//
// A cell proves a pair apart when, in the posture of its centre, the two links are farther apart
// than the sum of their motion bounds over the cell (linkMotionBounds) plus a slack:
// meshesWithin says no point pair comes that close. The pair then keeps a positive distance for
// every amplitude vector of the cell, so the exact test would say "apart" too, and skipping it
// cannot change a legality answer. A child inherits its parent's proofs and tries only the rest.
//
// Cells are filled lazily, on first use, from any thread: every cell word is an atomic written
// once with a value that depends only on the cell, so two threads filling the same cell store the
// same word. Which cells exist depends on the order of lookups (a cell splits after enough of
// them; the store may run out), so the pairs skipped for a state may differ between runs and
// thread counts; legality never does, as only proven pairs are skipped. Refers to the hand, the
// space and the collision model, which must outlive it (GraspProblem owns all four).
class SelfCollisionCells {
 public:
  // Cells hold up to this many pairs (bits of a word that also keeps the split axis); further
  // pairs are never skipped.
  static constexpr int kMaxPairs = 61;
  // The split axis needs two bits.
  static constexpr int kMaxAmplitudes = 3;

  // Throws InvalidArgument for more than kMaxAmplitudes amplitudes or a space of another hand.
  SelfCollisionCells(const HandModel& hand, const SearchSpace& space,
                     const HandCollisionModel& collision, SelfCollisionCellsOptions options = {});
  SelfCollisionCells(const SelfCollisionCells&) = delete;
  SelfCollisionCells& operator=(const SelfCollisionCells&) = delete;

  // Bit p set: collision.selfPairs()[p] is proven apart for every amplitude vector of the cell
  // holding `amplitudes` (space.amplitudeCount() values). 0 outside the amplitude box (or NaN).
  std::uint64_t clearPairs(const double* amplitudes, SelfCollisionCellsScratch& scratch) const;

  // The cells holding `amplitudes`, from the whole box down to the deepest one, reached and
  // filled as clearPairs does (its answer is the last cell's `clear`); for tests and reports.
  // Empty outside the box.
  struct Cell {
    Eigen::VectorXd lo, hi;  // amplitude box
    std::uint64_t clear = 0;
  };
  std::vector<Cell> cellPath(const double* amplitudes, SelfCollisionCellsScratch& scratch) const;

  // Cells allocated so far (both children of every split), of at most max_cells.
  std::size_t cellsUsed() const;
  // Cells filled so far; a cell two threads raced to fill counts twice, as its work was done
  // twice. For reports of what filling costs.
  std::size_t fills() const { return fills_.load(std::memory_order_relaxed); }
  std::size_t bytes() const;

 private:
  struct Node {
    std::atomic<std::uint64_t> word{0};      // 0 until filled; see SelfCollisionCells.cpp
    std::atomic<std::uint32_t> children{0};  // index of the lower child, 0 until split
    std::atomic<std::uint32_t> visits{0};    // lookups that ended here while it was unsplit
  };

  // Descends to the deepest cell holding `amplitudes`, filling cells on the way, and returns its
  // word (0 outside the box). `visit(lo, hi, word)` sees every cell on the way.
  template <typename Visit>
  std::uint64_t descend(const double* amplitudes, SelfCollisionCellsScratch& scratch,
                        Visit&& visit) const;
  std::uint64_t fill(const double* lo, const double* hi, std::uint64_t inherited,
                     SelfCollisionCellsScratch& scratch) const;
  std::uint32_t children(Node& node) const;

  const HandModel& hand_;
  const SearchSpace& space_;
  const HandCollisionModel& collision_;
  SelfCollisionCellsOptions options_;
  std::vector<Sphere> link_bounds_;
  std::vector<double> dof_lever_;  // mm per DOF unit, for choosing split axes
  std::uint64_t all_pairs_ = 0;
  std::size_t capacity_ = 0;
  std::unique_ptr<Node[]> nodes_;
  mutable std::atomic<std::size_t> used_{1};  // node 0 is the whole box
  mutable std::atomic<std::size_t> fills_{0};
};

}  // namespace evograsp
