#include "core/collision/SelfCollisionCells.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/Errors.h"
#include "core/collision/LinkMotionBound.h"

namespace evograsp {

namespace {
// A cell word: bit 63 says it is filled (so a filled word is never 0), bits 61-62 hold the axis
// its children split (kNoSplit: splitting cannot help, nothing moves), bits 0-60 the clear pairs.
constexpr std::uint64_t kFilled = std::uint64_t{1} << 63;
constexpr int kAxisShift = 61;
constexpr unsigned kNoSplit = 3;
constexpr std::uint64_t kClearBits = (std::uint64_t{1} << SelfCollisionCells::kMaxPairs) - 1;
}  // namespace

SelfCollisionCellsScratch::SelfCollisionCellsScratch(const HandModel& hand)
    : posture(hand),
      state(SearchSpace::kFirstAmplitude + SelfCollisionCells::kMaxAmplitudes, 0.0),
      dof_lo(hand.dofCount()),
      dof_hi(hand.dofCount()),
      motion(hand.links.size(), 0.0),
      witness(static_cast<std::size_t>(SelfCollisionCells::kMaxPairs)) {}

SelfCollisionCells::SelfCollisionCells(const HandModel& hand, const SearchSpace& space,
                                       const HandCollisionModel& collision,
                                       SelfCollisionCellsOptions options)
    : hand_(hand), space_(space), collision_(collision), options_(options) {
  if (space.amplitudeCount() > kMaxAmplitudes)
    throw InvalidArgument("self-collision cells: " + std::to_string(space.amplitudeCount()) +
                          " amplitudes, at most " + std::to_string(kMaxAmplitudes) + " supported");
  if (space.dofCount() != hand.dofCount())
    throw InvalidArgument("self-collision cells: the search space has " +
                          std::to_string(space.dofCount()) + " DOFs, the hand " +
                          std::to_string(hand.dofCount()));
  for (int l = 0; l < hand.linkCount(); ++l) link_bounds_.push_back(collision.linkBound(l));

  // How many mm a unit of each DOF can move a link, roughly: what the split rule weighs.
  dof_lever_.assign(static_cast<std::size_t>(hand.dofCount()), 0.0);
  for (const Chain& chain : hand.chains) {
    double extent = 0.0;
    for (int l : chain.links) {
      const Sphere& s = link_bounds_[static_cast<std::size_t>(l)];
      extent = std::max(extent, s.center.norm() + s.radius);
    }
    for (int i = 0; i < chain.joint_count; ++i) {
      const Joint& joint = hand.joints[static_cast<std::size_t>(chain.first_joint + i)];
      double arm = extent;
      for (int k = i; k < chain.joint_count; ++k) {
        const Joint& next = hand.joints[static_cast<std::size_t>(chain.first_joint + k)];
        arm += std::hypot(next.a, next.d) + next.X_pre.translation().norm();
      }
      const double per_unit = joint.type == JointType::Prismatic ? 1.0 : arm;
      dof_lever_[static_cast<std::size_t>(joint.dof)] += std::abs(joint.ratio) * per_unit;
    }
  }

  const std::size_t pairs =
      std::min(collision.selfPairs().size(), static_cast<std::size_t>(kMaxPairs));
  all_pairs_ = pairs == 0 ? 0 : (kClearBits >> (kMaxPairs - static_cast<int>(pairs)));
  capacity_ = std::max<std::size_t>(1, std::min<std::size_t>(options.max_cells, UINT32_MAX));
  nodes_ = std::make_unique<Node[]>(capacity_);
}

template <typename Visit>
std::uint64_t SelfCollisionCells::descend(const double* amplitudes,
                                          SelfCollisionCellsScratch& scratch, Visit&& visit) const {
  const int b = space_.amplitudeCount();
  double lo[kMaxAmplitudes], hi[kMaxAmplitudes];
  for (int k = 0; k < b; ++k) {
    const VariableRange& r = space_.range(SearchSpace::kFirstAmplitude + k);
    lo[k] = r.min;
    hi[k] = r.max;
    if (!(amplitudes[k] >= lo[k] && amplitudes[k] <= hi[k])) return 0;  // NaN too
  }
  std::uint32_t index = 0;
  std::uint64_t inherited = 0;
  for (int depth = 0;; ++depth) {
    Node& node = nodes_[index];
    std::uint64_t word = node.word.load(std::memory_order_acquire);
    if (word == 0) {
      word = fill(lo, hi, inherited, scratch);
      node.word.store(word, std::memory_order_release);
      fills_.fetch_add(1, std::memory_order_relaxed);
    }
    visit(lo, hi, word);
    const std::uint64_t clear = word & kClearBits;
    const auto axis = static_cast<unsigned>(word >> kAxisShift) & 3u;
    if (clear == all_pairs_ || axis == kNoSplit || depth >= options_.max_depth) return word;
    std::uint32_t first = node.children.load(std::memory_order_acquire);
    if (first == 0) {
      // Counted only until the cell may split, so that lookups of a cell that cannot split (the
      // store is full) stay read-only.
      const auto wanted = static_cast<std::uint32_t>(
          depth < options_.eager_depth ? 0 : std::max(0, options_.visits_before_split));
      if (node.visits.load(std::memory_order_relaxed) < wanted &&
          node.visits.fetch_add(1, std::memory_order_relaxed) + 1 < wanted)
        return word;
      first = children(node);
      if (first == 0) return word;
    }
    // The same midpoint as the child's fill sees, so the child's box holds `amplitudes`.
    const double mid = 0.5 * (lo[axis] + hi[axis]);
    const bool upper = amplitudes[axis] >= mid;
    (upper ? lo : hi)[axis] = mid;
    index = first + (upper ? 1u : 0u);
    inherited = clear;
  }
}

std::uint64_t SelfCollisionCells::clearPairs(const double* amplitudes,
                                             SelfCollisionCellsScratch& scratch) const {
  return descend(amplitudes, scratch, [](const double*, const double*, std::uint64_t) {}) &
         kClearBits;
}

std::vector<SelfCollisionCells::Cell> SelfCollisionCells::cellPath(
    const double* amplitudes, SelfCollisionCellsScratch& scratch) const {
  const int b = space_.amplitudeCount();
  std::vector<Cell> path;
  descend(amplitudes, scratch, [&](const double* lo, const double* hi, std::uint64_t word) {
    path.push_back({Eigen::Map<const Eigen::VectorXd>(lo, b),
                    Eigen::Map<const Eigen::VectorXd>(hi, b), word & kClearBits});
  });
  return path;
}

std::size_t SelfCollisionCells::cellsUsed() const {
  return std::min(used_.load(std::memory_order_relaxed), capacity_);
}

std::size_t SelfCollisionCells::bytes() const {
  return sizeof(*this) + capacity_ * sizeof(Node);
}

std::uint32_t SelfCollisionCells::children(Node& node) const {
  std::uint32_t first = node.children.load(std::memory_order_acquire);
  if (first != 0) return first;
  if (used_.load(std::memory_order_relaxed) + 2 > capacity_) return 0;
  const std::size_t taken = used_.fetch_add(2, std::memory_order_relaxed);
  if (taken + 2 > capacity_) return 0;
  std::uint32_t expected = 0;
  // A thread that loses this race leaves its two cells unused; they stay unfilled and unread.
  if (node.children.compare_exchange_strong(expected, static_cast<std::uint32_t>(taken),
                                            std::memory_order_acq_rel))
    return static_cast<std::uint32_t>(taken);
  return expected;
}

std::uint64_t SelfCollisionCells::fill(const double* lo, const double* hi, std::uint64_t inherited,
                                       SelfCollisionCellsScratch& scratch) const {
  const int b = space_.amplitudeCount();
  for (int k = 0; k < b; ++k)
    scratch.state[static_cast<std::size_t>(SearchSpace::kFirstAmplitude + k)] =
        0.5 * (lo[k] + hi[k]);
  space_.dofBounds(lo, hi, scratch.dof_lo, scratch.dof_hi);
  HandState& posture = scratch.posture;
  space_.dofValues(scratch.state.data(), posture.dof_values);
  computeJointValues(hand_, posture.dof_values, posture.joint_values);
  forwardKinematics(hand_, posture);
  linkMotionBounds(hand_, posture, link_bounds_, scratch.dof_lo, scratch.dof_hi, scratch.motion);

  std::uint64_t clear = inherited;
  const auto& pairs = collision_.selfPairs();
  for (std::size_t p = 0; p < pairs.size() && p < static_cast<std::size_t>(kMaxPairs); ++p) {
    const std::uint64_t bit = std::uint64_t{1} << p;
    if (clear & bit) continue;
    const auto [a, c] = pairs[p];
    const auto ia = static_cast<std::size_t>(a), ic = static_cast<std::size_t>(c);
    const double room = scratch.motion[ia] + scratch.motion[ic] + options_.slack_mm;
    if (!std::isfinite(room)) continue;
    const Eigen::Isometry3d& Xa = posture.X_HL[ia];
    const Eigen::Isometry3d& Xc = posture.X_HL[ic];
    // Bounding spheres apart by more than the room settle most far pairs without a walk.
    const double sphere_gap = (Xa * link_bounds_[ia].center - Xc * link_bounds_[ic].center).norm() -
                              link_bounds_[ia].radius - link_bounds_[ic].radius;
    if (sphere_gap > room || !meshesWithin(collision_.linkMesh(a), Xa, collision_.linkMesh(c), Xc,
                                           room, scratch.walk, &scratch.witness[p]))
      clear |= bit;
  }

  // Split the amplitude whose share of the DOF ranges, weighted by how far those DOFs move the
  // links, is largest. A DOF clamped over the whole cell has an empty range and weighs nothing.
  unsigned axis = kNoSplit;
  double best = 0.0;
  for (int k = 0; k < b; ++k) {
    double score = 0.0;
    for (int d = 0; d < space_.dofCount(); ++d) {
      double total = 0.0;
      for (int j = 0; j < b; ++j)
        total += std::abs(space_.basis().scale[d] * space_.basis().vectors(j, d)) * (hi[j] - lo[j]);
      if (!(total > 0.0)) continue;
      const double share = std::abs(space_.basis().scale[d] * space_.basis().vectors(k, d)) *
                           (hi[k] - lo[k]) / total;
      score +=
          dof_lever_[static_cast<std::size_t>(d)] * (scratch.dof_hi[d] - scratch.dof_lo[d]) * share;
    }
    if (score > best) {
      best = score;
      axis = static_cast<unsigned>(k);
    }
  }
  return kFilled | (std::uint64_t{axis} << kAxisShift) | clear;
}

}  // namespace evograsp
