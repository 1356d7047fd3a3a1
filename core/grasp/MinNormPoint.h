#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

namespace evograsp {

// The point of a polytope conv{p_1..p_m} ⊂ R^D nearest the origin, by Wolfe's algorithm
// (P. Wolfe, "Finding the nearest point in a polytope", Mathematical Programming 11 (1976)
// 128–149). Wolfe's method is an active-set method on the vertices: it keeps a "corral", an
// affinely independent subset whose hull contains the current point, moves to the nearest point
// of the corral's affine hull when that stays inside the simplex and otherwise backs off to the
// simplex boundary and drops a vertex. In exact arithmetic it terminates after finitely many
// steps with the exact answer; here the affine step is a rank-revealing least-squares solve, so
// nearly dependent corrals lose a vertex instead of producing huge weights, and an iteration cap
// turns any remaining numerical cycling into a reported status rather than a hang.
//
// Everything lives in fixed-size storage (a corral never has more than D + 2 members), so a call
// never allocates. Instantiated for D = 2, 3 and 6.

enum class MinNormStatus {
  Optimal,         // Wolfe's optimality test passed: distance is exact to the tolerance
  OriginInside,    // the origin is in the polytope (to the tolerance): distance 0
  Separated,       // stopped early: a hyperplane separates origin and points by the requested gap
  Stalled,         // roundoff stopped progress; the bounds are valid but may be further apart
  IterationLimit,  // the iteration cap was reached; the bounds are valid
  EmptyInput,      // no points
  NonFiniteInput,  // a coordinate is NaN or infinite
};

const char* toString(MinNormStatus status);

struct MinNormOptions {
  // Relative to the largest point norm R: the optimality gap |x| − (min_i x·p_i)/|x| must drop
  // below tolerance·R, and |x| ≤ tolerance·R counts as the origin itself.
  double tolerance = 1e-12;
  // Major plus minor cycles; 0 picks 50·(m + D + 1), far above what Wolfe's method needs.
  int max_iterations = 0;
  // Stop as soon as every point lies farther than this from the origin along the current
  // direction x/|x|: the origin is then certainly outside with at least that gap (lower_bound),
  // which is all a feasibility test needs. +∞ disables the early exit.
  double stop_when_separated_by = std::numeric_limits<double>::infinity();
};

template <int D>
struct MinNormResult {
  using Vector = Eigen::Matrix<double, D, 1>;
  static constexpr int kCapacity = D + 2;

  MinNormStatus status = MinNormStatus::EmptyInput;
  Vector point = Vector::Zero();  // Σ weights[k]·p[active[k]]; exactly zero for OriginInside
  double distance = 0;            // |point|: an upper bound on the true distance
  // min_i (point/|point|)·p_i: a lower bound on the true distance, certified by the hyperplane
  // through the origin with that normal (every input point is at least this far along it).
  // 0 for OriginInside and invalid inputs.
  double lower_bound = 0;
  int active_size = 0;
  std::array<int, kCapacity> active{};  // indices into the input
  std::array<double, kCapacity> weights{};
  int major_cycles = 0;
  int minor_cycles = 0;

  bool converged() const {
    return status == MinNormStatus::Optimal || status == MinNormStatus::OriginInside;
  }
};

// points: one point per column (a Map over contiguous storage binds without a copy).
template <int D>
MinNormResult<D> minNormPoint(
    const Eigen::Ref<const Eigen::Matrix<double, D, Eigen::Dynamic>>& points,
    const MinNormOptions& options = {});

template <int D>
MinNormResult<D> minNormPoint(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                              const MinNormOptions& options = {});

extern template MinNormResult<2> minNormPoint<2>(
    const Eigen::Ref<const Eigen::Matrix<double, 2, Eigen::Dynamic>>&, const MinNormOptions&);
extern template MinNormResult<3> minNormPoint<3>(
    const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>&, const MinNormOptions&);
extern template MinNormResult<6> minNormPoint<6>(
    const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>&, const MinNormOptions&);
extern template MinNormResult<2> minNormPoint<2>(const std::vector<Eigen::Matrix<double, 2, 1>>&,
                                                 const MinNormOptions&);
extern template MinNormResult<3> minNormPoint<3>(const std::vector<Eigen::Matrix<double, 3, 1>>&,
                                                 const MinNormOptions&);
extern template MinNormResult<6> minNormPoint<6>(const std::vector<Eigen::Matrix<double, 6, 1>>&,
                                                 const MinNormOptions&);

}  // namespace evograsp
