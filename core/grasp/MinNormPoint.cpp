#include "core/grasp/MinNormPoint.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace evograsp {

const char* toString(MinNormStatus status) {
  switch (status) {
    case MinNormStatus::Optimal:
      return "optimal";
    case MinNormStatus::OriginInside:
      return "origin inside";
    case MinNormStatus::Separated:
      return "separated";
    case MinNormStatus::Stalled:
      return "stalled";
    case MinNormStatus::IterationLimit:
      return "iteration limit";
    case MinNormStatus::EmptyInput:
      return "empty input";
    case MinNormStatus::NonFiniteInput:
      return "non-finite input";
  }
  return "?";
}

namespace {

template <int D>
struct Corral {
  static constexpr int kCapacity = D + 2;
  using Vector = Eigen::Matrix<double, D, 1>;
  // Compile-time maximum sizes keep Eigen's QR storage on the stack.
  using Edges = Eigen::Matrix<double, D, Eigen::Dynamic, Eigen::ColMajor, D, kCapacity - 1>;
  using Coefficients = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kCapacity - 1, 1>;

  int size = 0;
  std::array<int, kCapacity> index{};
  Eigen::Matrix<double, D, kCapacity> points;
  std::array<double, kCapacity> weight{};

  void add(int i, const Vector& p, double w) {
    index[size] = i;
    points.col(size) = p;
    weight[size] = w;
    ++size;
  }

  void remove(int k) {
    --size;
    index[k] = index[size];
    points.col(k) = points.col(size);
    weight[k] = weight[size];
  }

  Vector combination(const std::array<double, kCapacity>& w) const {
    Vector x = Vector::Zero();
    for (int k = 0; k < size; ++k) x += w[k] * points.col(k);
    return x;
  }

  // Nearest point of the corral's affine hull and its affine coordinates (summing to 1). Least
  // squares on the edge vectors from the first member, with a rank-revealing QR: a member that
  // is (numerically) an affine combination of the others gets the coordinate 0 of the basic
  // solution, so the caller drops it instead of inverting a singular Gram matrix. Returns true
  // when the affine hull is all of R^D, in which case the origin itself is the answer.
  bool affineMinimizer(double rank_threshold, Vector& y, std::array<double, kCapacity>& v) const {
    if (size == 1) {
      y = points.col(0);
      v[0] = 1;
      return false;
    }
    const int n = size - 1;
    Edges edges(D, n);
    for (int k = 0; k < n; ++k) edges.col(k) = points.col(k + 1) - points.col(0);
    Eigen::ColPivHouseholderQR<Edges> qr(D, n);
    qr.setThreshold(rank_threshold);
    qr.compute(edges);
    const Vector rhs = -points.col(0);
    const Coefficients a = qr.solve(rhs);
    double sum = 0;
    for (int k = 0; k < n; ++k) {
      v[k + 1] = a[k];
      sum += a[k];
    }
    v[0] = 1 - sum;
    const bool full = qr.rank() == D;
    if (full)
      y.setZero();
    else
      y = points.col(0) + edges * a;
    return full;
  }
};

}  // namespace

template <int D>
MinNormResult<D> minNormPoint(const Eigen::Ref<const Eigen::Matrix<double, D, Eigen::Dynamic>>& p,
                              const MinNormOptions& options) {
  using Vector = Eigen::Matrix<double, D, 1>;
  MinNormResult<D> r;
  const int m = static_cast<int>(p.cols());
  if (m == 0) {
    r.status = MinNormStatus::EmptyInput;
    return r;
  }
  if (!p.allFinite()) {
    r.status = MinNormStatus::NonFiniteInput;
    return r;
  }

  // Wolfe's step 0: start from the input point of least norm.
  int start = 0;
  double min_sq = std::numeric_limits<double>::infinity(), max_sq = 0;
  for (int i = 0; i < m; ++i) {
    const double s = p.col(i).squaredNorm();
    if (s < min_sq) min_sq = s, start = i;
    max_sq = std::max(max_sq, s);
  }
  const double scale = std::sqrt(max_sq);
  // Below a few ulps the tests would only measure roundoff.
  const double tol = std::max(options.tolerance, 8 * std::numeric_limits<double>::epsilon());
  const double zero_distance = tol * scale;
  const double gap_tolerance = tol * scale;
  // A point is added only when it lies more than gap_tolerance beyond the corral's affine hull,
  // so its QR pivot (relative to edges of length ≤ 2·scale) exceeds tol/2; a smaller threshold
  // keeps every such point, a much smaller one would keep roundoff-sized directions.
  const double rank_threshold = tol / 8;
  const int max_iterations = options.max_iterations > 0 ? options.max_iterations : 50 * (m + D + 1);

  Corral<D> corral;
  corral.add(start, p.col(start), 1.0);
  Vector x = p.col(start);
  double best_lower = -std::numeric_limits<double>::infinity();
  double previous_sq = std::numeric_limits<double>::infinity();
  int iterations = 0;

  auto finish = [&](MinNormStatus status) {
    r.status = status;
    r.active_size = corral.size;
    for (int k = 0; k < corral.size; ++k) {
      r.active[k] = corral.index[k];
      r.weights[k] = corral.weight[k];
    }
    if (status == MinNormStatus::OriginInside) {
      r.point.setZero();
      r.distance = 0;
      r.lower_bound = 0;
    } else {
      r.point = x;
      r.distance = x.norm();
      // A certificate is only a bound when it is positive; otherwise 0 is the honest one.
      r.lower_bound = std::clamp(best_lower, 0.0, r.distance);
    }
    return r;
  };

  if (scale == 0) return finish(MinNormStatus::OriginInside);

  std::array<double, Corral<D>::kCapacity> v{};
  for (;;) {
    const double x_sq = x.squaredNorm();
    const double x_norm = std::sqrt(x_sq);
    if (x_norm <= zero_distance) return finish(MinNormStatus::OriginInside);

    // Wolfe's step 1: the point reaching farthest below the hyperplane through x normal to x.
    // Its value also certifies a lower bound: every point lies at least g/|x| along x/|x|.
    int j = 0;
    double g = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) {
      const double d = p.col(i).dot(x);
      if (d < g) g = d, j = i;
    }
    const double lower = g / x_norm;
    best_lower = std::max(best_lower, lower);
    if (lower > options.stop_when_separated_by) return finish(MinNormStatus::Separated);
    if (x_norm - best_lower <= gap_tolerance) return finish(MinNormStatus::Optimal);
    // Exact arithmetic decreases |x| strictly in every major cycle and never re-adds a corral
    // member; either failing means roundoff has taken over.
    if (!(x_sq < previous_sq)) return finish(MinNormStatus::Stalled);
    for (int k = 0; k < corral.size; ++k)
      if (corral.index[k] == j || corral.points.col(k) == p.col(j))
        return finish(MinNormStatus::Stalled);
    if (corral.size == Corral<D>::kCapacity) return finish(MinNormStatus::Stalled);
    if (++iterations > max_iterations) return finish(MinNormStatus::IterationLimit);
    previous_sq = x_sq;
    corral.add(j, p.col(j), 0.0);
    ++r.major_cycles;

    // Minor cycles (Wolfe's steps 2–3): move towards the affine minimiser of the corral, but
    // only as far as the weights stay non-negative; each blocked step drops a member, so this
    // ends within corral.size − 1 rounds.
    for (;;) {
      Vector y;
      const bool whole_space = corral.affineMinimizer(rank_threshold, y, v);
      bool inside = true;
      for (int k = 0; k < corral.size; ++k) inside = inside && v[k] > 0;
      if (inside) {
        for (int k = 0; k < corral.size; ++k) corral.weight[k] = v[k];
        x = whole_space ? Vector::Zero() : corral.combination(corral.weight);
        break;
      }
      double theta = 1;
      int blocking = -1;
      for (int k = 0; k < corral.size; ++k) {
        if (v[k] > 0) continue;
        const double w = corral.weight[k];
        const double t = w > v[k] ? w / (w - v[k]) : 0.0;
        if (blocking < 0 || t < theta) theta = t, blocking = k;
      }
      theta = std::clamp(theta, 0.0, 1.0);
      std::array<double, Corral<D>::kCapacity> w{};
      double sum = 0;
      for (int k = 0; k < corral.size; ++k) {
        w[k] = k == blocking ? 0.0 : (1 - theta) * corral.weight[k] + theta * v[k];
        if (w[k] > 0) sum += w[k];
      }
      // The weights still sum to one, so some stay positive unless roundoff ate them all.
      if (!(sum > 0)) return finish(MinNormStatus::Stalled);
      for (int k = 0; k < corral.size; ++k) corral.weight[k] = w[k] / sum;
      for (int k = corral.size - 1; k >= 0; --k)
        if (!(corral.weight[k] > 0)) corral.remove(k);
      x = corral.combination(corral.weight);
      ++r.minor_cycles;
      if (++iterations > max_iterations) return finish(MinNormStatus::IterationLimit);
    }
  }
}

template <int D>
MinNormResult<D> minNormPoint(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                              const MinNormOptions& options) {
  static_assert(sizeof(Eigen::Matrix<double, D, 1>) == D * sizeof(double),
                "vectors must be packed for the column view");
  const Eigen::Map<const Eigen::Matrix<double, D, Eigen::Dynamic>> view(
      points.empty() ? nullptr : points.front().data(), D,
      static_cast<Eigen::Index>(points.size()));
  return minNormPoint<D>(view, options);
}

template MinNormResult<2> minNormPoint<2>(
    const Eigen::Ref<const Eigen::Matrix<double, 2, Eigen::Dynamic>>&, const MinNormOptions&);
template MinNormResult<3> minNormPoint<3>(
    const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>&, const MinNormOptions&);
template MinNormResult<6> minNormPoint<6>(
    const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>&, const MinNormOptions&);
template MinNormResult<2> minNormPoint<2>(const std::vector<Eigen::Matrix<double, 2, 1>>&,
                                          const MinNormOptions&);
template MinNormResult<3> minNormPoint<3>(const std::vector<Eigen::Matrix<double, 3, 1>>&,
                                          const MinNormOptions&);
template MinNormResult<6> minNormPoint<6>(const std::vector<Eigen::Matrix<double, 6, 1>>&,
                                          const MinNormOptions&);

}  // namespace evograsp
