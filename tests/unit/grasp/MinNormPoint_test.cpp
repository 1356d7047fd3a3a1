#include "core/grasp/MinNormPoint.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <random>
#include <vector>

// Every heap allocation in this executable (operator new and Eigen's aligned_malloc both end in
// malloc) is counted while a test asks for it, so "never allocates" is checked, not assumed.
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
// Not under AddressSanitizer, which owns malloc (the hook would hand it glibc's blocks).
#if !defined(__SANITIZE_ADDRESS__)
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(size);
}
#endif

namespace evograsp {
namespace {

constexpr double kPi = 3.14159265358979323846;

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// ---- Reference 1: every face by brute force ----------------------------------------------------
//
// The nearest point lies in the relative interior of a face spanned by at most D + 1 affinely
// independent points, where it is the nearest point of that subset's affine hull. So the answer
// is the least norm over all subsets whose affine minimiser has non-negative weights; each is a
// small equality-constrained QP solved through its KKT system.
template <int D>
double bruteDistance(const std::vector<Vec<D>>& p) {
  const int n = static_cast<int>(p.size());
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> cur;
  std::function<void(int)> rec = [&](int start) {
    if (!cur.empty()) {
      const int k = static_cast<int>(cur.size());
      Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(k + 1, k + 1);
      for (int a = 0; a < k; ++a) {
        for (int b = 0; b < k; ++b) kkt(a, b) = p[cur[a]].dot(p[cur[b]]);
        kkt(a, k) = kkt(k, a) = 1;
      }
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(k + 1);
      rhs[k] = 1;
      Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
      lu.setThreshold(1e-12);
      if (lu.isInvertible()) {
        const Eigen::VectorXd s = lu.solve(rhs);
        if (s.head(k).minCoeff() >= -1e-12) {
          Vec<D> x = Vec<D>::Zero();
          for (int a = 0; a < k; ++a) x += s[a] * p[cur[a]];
          best = std::min(best, x.norm());
        }
      }
    }
    if (static_cast<int>(cur.size()) == D + 1) return;
    for (int i = start; i < n; ++i) {
      cur.push_back(i);
      rec(i + 1);
      cur.pop_back();
    }
  };
  rec(0);
  return best;
}

// ---- Reference 2: accelerated projected gradient on the weight simplex -------------------------

Eigen::VectorXd projectOntoSimplex(const Eigen::VectorXd& y) {
  Eigen::VectorXd s = y;
  std::sort(s.data(), s.data() + s.size(), std::greater<double>());
  double cum = 0, tau = 0;
  for (int i = 0; i < s.size(); ++i) {
    cum += s[i];
    const double t = (cum - 1) / (i + 1);
    if (s[i] - t > 0) tau = t;
  }
  return (y.array() - tau).max(0.0);
}

// Upper and lower bounds on the distance from a dense first-order solve: |Pλ| for the final
// weights and the hyperplane certificate min_i (x/|x|)·p_i. Independent of Wolfe's machinery.
struct Bounds {
  double upper, lower;
};
template <int D>
Bounds projectedGradient(const std::vector<Vec<D>>& pts, int iterations) {
  const int m = static_cast<int>(pts.size());
  Eigen::MatrixXd p(D, m);
  for (int i = 0; i < m; ++i) p.col(i) = pts[i];
  const Eigen::MatrixXd gram = p.transpose() * p;
  const double lipschitz =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gram).eigenvalues().maxCoeff();
  Eigen::VectorXd lam = Eigen::VectorXd::Constant(m, 1.0 / m), z = lam;
  double t = 1, lower = -1;
  for (int it = 0; it < iterations; ++it) {
    const Eigen::VectorXd next = projectOntoSimplex(z - gram * z / lipschitz);
    const double t_next = (1 + std::sqrt(1 + 4 * t * t)) / 2;
    z = next + ((t - 1) / t_next) * (next - lam);
    lam = next;
    t = t_next;
    const Eigen::VectorXd x = p * lam;
    if (x.norm() > 0) lower = std::max(lower, (p.transpose() * x).minCoeff() / x.norm());
    if (x.norm() - lower < 1e-11) break;
  }
  return {(p * lam).norm(), std::max(lower, 0.0)};
}

// ---- Generators ---------------------------------------------------------------------------------

template <int D>
std::vector<Vec<D>> randomPoints(std::mt19937& rng, int m, double offset) {
  std::normal_distribution<double> g;
  Vec<D> shift;
  for (int k = 0; k < D; ++k) shift[k] = g(rng);
  shift *= offset;
  std::vector<Vec<D>> p(m);
  for (auto& x : p) {
    for (int k = 0; k < D; ++k) x[k] = g(rng);
    x += shift;
  }
  return p;
}

template <int D>
void expectValidResult(const std::vector<Vec<D>>& p, const MinNormResult<D>& r) {
  ASSERT_GE(r.active_size, 1);
  ASSERT_LE(r.active_size, D + 2);
  Vec<D> x = Vec<D>::Zero();
  double sum = 0;
  for (int k = 0; k < r.active_size; ++k) {
    ASSERT_GE(r.active[k], 0);
    ASSERT_LT(r.active[k], static_cast<int>(p.size()));
    EXPECT_GT(r.weights[k], 0);
    sum += r.weights[k];
    x += r.weights[k] * p[r.active[k]];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  if (r.status != MinNormStatus::OriginInside) {
    EXPECT_LT((x - r.point).norm(), 1e-12);
    EXPECT_NEAR(r.distance, r.point.norm(), 1e-15);
  } else {
    EXPECT_LT(x.norm(), 1e-10);  // the weights reproduce the origin
    EXPECT_EQ(r.distance, 0);
  }
  EXPECT_LE(r.lower_bound, r.distance);
}

template <int D>
void compareWithBruteForce(unsigned seed, int trials) {
  std::mt19937 rng(seed);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const int m = 1 + trial % (2 * D + 1);
    const double offset = (trial % 4) * 0.7;
    const auto p = randomPoints<D>(rng, m, offset);
    const auto r = minNormPoint<D>(p);
    const double ref = bruteDistance<D>(p);
    SCOPED_TRACE(testing::Message() << "D=" << D << " trial " << trial << " m=" << m);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    expectValidResult<D>(p, r);
    EXPECT_NEAR(r.distance, ref, 1e-10 * (1 + ref));
    if (r.status == MinNormStatus::Optimal) {
      EXPECT_NEAR(r.lower_bound, r.distance, 1e-10);
    }
    (ref < 1e-12 ? inside : outside)++;
  }
  EXPECT_GT(inside, trials / 20);
  EXPECT_GT(outside, trials / 4);
}

TEST(MinNormPoint, MatchesEveryFaceBruteForce2D) {
  compareWithBruteForce<2>(1, 400);
}
TEST(MinNormPoint, MatchesEveryFaceBruteForce3D) {
  compareWithBruteForce<3>(2, 400);
}
TEST(MinNormPoint, MatchesEveryFaceBruteForce6D) {
  compareWithBruteForce<6>(3, 150);
}

TEST(MinNormPoint, MatchesProjectedGradientOnLargerSets) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 30; ++trial) {
    const int m = 20 + 3 * trial;
    const auto p = randomPoints<6>(rng, m, trial % 3 == 0 ? 0.3 : 1.5);
    const auto r = minNormPoint<6>(p);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    expectValidResult<6>(p, r);
    const Bounds b = projectedGradient<6>(p, 200000);
    SCOPED_TRACE(testing::Message() << "trial " << trial << " pg [" << b.lower << ", " << b.upper
                                    << "] wolfe " << r.distance);
    if (r.status == MinNormStatus::OriginInside) {
      EXPECT_LT(b.upper, 1e-4);  // first-order methods reach an interior origin only slowly
      EXPECT_LT(b.lower, 1e-12);
    } else {
      ASSERT_LT(b.upper - b.lower, 1e-8);
      EXPECT_GE(r.distance, b.lower - 1e-12);
      EXPECT_LE(r.distance, b.upper + 1e-12);
      EXPECT_NEAR(r.lower_bound, r.distance, 1e-10);
    }
  }
}

// ---- Hand-made cases
// ------------------------------------------------------------------------------

TEST(MinNormPoint, OriginInsideGivesExactlyZero) {
  // A simplex around the origin in 3-D and a cube in 6-D.
  std::vector<Vec<3>> tet = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  auto r = minNormPoint<3>(tet);
  EXPECT_EQ(r.status, MinNormStatus::OriginInside);
  EXPECT_EQ(r.distance, 0);
  EXPECT_EQ(r.point, Vec<3>::Zero());
  expectValidResult<3>(tet, r);

  std::vector<Vec<6>> cube;
  for (int mask = 0; mask < 64; ++mask) {
    Vec<6> c;
    for (int k = 0; k < 6; ++k) c[k] = (mask >> k) & 1 ? 1.0 : -1.0;
    cube.push_back(c + Vec<6>::Constant(0.3));
  }
  const auto rc = minNormPoint<6>(cube);
  EXPECT_EQ(rc.status, MinNormStatus::OriginInside);
  expectValidResult<6>(cube, rc);
}

TEST(MinNormPoint, OriginOnTheBoundaryIsDistanceZero) {
  // The origin is a vertex, then the midpoint of an edge, then inside a 2-face of a 6-D set.
  std::vector<Vec<2>> vertex = {{0, 0}, {1, 0.5}, {2, -1}};
  EXPECT_EQ(minNormPoint<2>(vertex).distance, 0);
  std::vector<Vec<3>> edge = {{-1, 0, 0}, {1, 0, 0}, {0, 1, 1}, {0.5, 2, 1}};
  const auto re = minNormPoint<3>(edge);
  EXPECT_TRUE(re.converged());
  EXPECT_LT(re.distance, 1e-12);
  std::vector<Vec<6>> face;
  Vec<6> a, b, c, d;
  a << 1, 0, 0, 0, 0, 0;
  b << -1, 1, 0, 0, 0, 0;
  c << -1, -1, 0, 0, 0, 0;
  d << 0, 0, 1, 1, 1, 1;
  face = {a, b, c, d, d + a};
  EXPECT_LT(minNormPoint<6>(face).distance, 1e-12);
}

TEST(MinNormPoint, NearestPointOnAVertex) {
  std::vector<Vec<3>> p = {{3, 4, 5}, {1, 2, 2}, {2, 2, 4}, {1, 3, 2}};
  const auto r = minNormPoint<3>(p);
  ASSERT_EQ(r.status, MinNormStatus::Optimal);
  EXPECT_NEAR(r.distance, 3.0, 1e-14);
  ASSERT_EQ(r.active_size, 1);
  EXPECT_EQ(r.active[0], 1);
  EXPECT_EQ(r.weights[0], 1.0);
}

TEST(MinNormPoint, NearestPointOnAnEdge) {
  // Segment from (−1, 1) to (3, 1) plus points farther up: the foot is (0, 1), weights ¾ and ¼.
  std::vector<Vec<2>> p = {{2, 5}, {-1, 1}, {3, 1}, {0, 4}};
  const auto r = minNormPoint<2>(p);
  ASSERT_EQ(r.status, MinNormStatus::Optimal);
  EXPECT_NEAR(r.distance, 1.0, 1e-14);
  EXPECT_LT((r.point - Vec<2>(0, 1)).norm(), 1e-14);
  ASSERT_EQ(r.active_size, 2);
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(r.weights[k], r.active[k] == 1 ? 0.75 : 0.25, 1e-14) << r.active[k];

  // The same edge lifted into 6-D next to the origin's orthogonal complement.
  std::vector<Vec<6>> q;
  for (const auto& x : p) {
    Vec<6> y = Vec<6>::Zero();
    y.head<2>() = x;
    y[4] = 0.25;  // the whole set is offset along a third axis
    q.push_back(y);
  }
  EXPECT_NEAR(minNormPoint<6>(q).distance, std::sqrt(1 + 0.0625), 1e-14);
}

TEST(MinNormPoint, DuplicatesAndNearDuplicates) {
  std::mt19937 rng(9);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 60; ++trial) {
    auto base = randomPoints<6>(rng, 5 + trial % 5, trial % 2 ? 0.4 : 1.2);
    std::vector<Vec<6>> p;
    for (int copy = 0; copy < 3; ++copy)
      for (const auto& x : base) {
        Vec<6> y = x;
        if (copy == 2)
          for (int k = 0; k < 6; ++k) y[k] += 1e-13 * g(rng);
        p.push_back(y);
      }
    std::shuffle(p.begin(), p.end(), rng);
    const auto r = minNormPoint<6>(p);
    ASSERT_TRUE(r.converged()) << trial << " " << toString(r.status);
    expectValidResult<6>(p, r);
    EXPECT_NEAR(r.distance, bruteDistance<6>(base), 1e-10) << trial;
  }
  // One point repeated: that point. All points at the origin: zero.
  std::vector<Vec<3>> same(7, Vec<3>(1, 2, 2));
  const auto rs = minNormPoint<3>(same);
  EXPECT_EQ(rs.status, MinNormStatus::Optimal);
  EXPECT_NEAR(rs.distance, 3, 1e-15);
  EXPECT_EQ(rs.active_size, 1);
  EXPECT_EQ(minNormPoint<3>(std::vector<Vec<3>>(4, Vec<3>::Zero())).status,
            MinNormStatus::OriginInside);
}

TEST(MinNormPoint, LowDimensionalSetsInSixDimensions) {
  // Points confined to a random 1-, 2- or 3-D affine subspace of R^6, and friction-cone-like
  // octagons (each in its own 2-plane): every large corral is affinely dependent.
  std::mt19937 rng(12);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 60; ++trial) {
    const int dim = 1 + trial % 3;
    Eigen::Matrix<double, 6, 3> basis;
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 3; ++k) basis(i, k) = g(rng);
    Vec<6> origin;
    for (int i = 0; i < 6; ++i) origin[i] = (trial % 2 ? 0.2 : 1.0) * g(rng);
    std::vector<Vec<6>> p;
    for (int j = 0; j < 12; ++j) {
      Vec<3> c = Vec<3>::Zero();
      for (int k = 0; k < dim; ++k) c[k] = g(rng);
      p.push_back(origin + basis * c);
    }
    const auto r = minNormPoint<6>(p);
    ASSERT_TRUE(r.converged()) << trial << " " << toString(r.status);
    expectValidResult<6>(p, r);
    const Bounds b = projectedGradient<6>(p, 200000);
    EXPECT_GE(r.distance, b.lower - 1e-12) << trial;
    EXPECT_LE(r.distance, b.upper + 1e-12) << trial;
    EXPECT_LT(b.upper - b.lower, 1e-8) << trial;
  }
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Vec<6>> p;
    for (int c = 0; c < 2 + trial % 5; ++c) {
      Vec<6> n, tx, ty;
      for (int i = 0; i < 6; ++i) n[i] = g(rng), tx[i] = g(rng), ty[i] = g(rng);
      n += Vec<6>::Constant(trial % 2 ? 0.0 : 1.5);
      for (int e = 0; e < 8; ++e)
        p.push_back(n + 0.5 * (std::cos(e * kPi / 4) * tx + std::sin(e * kPi / 4) * ty));
    }
    const auto r = minNormPoint<6>(p);
    ASSERT_TRUE(r.converged()) << trial << " " << toString(r.status);
    expectValidResult<6>(p, r);
    if (r.status == MinNormStatus::Optimal) {
      const Bounds b = projectedGradient<6>(p, 200000);
      EXPECT_GE(r.distance, b.lower - 1e-12) << trial;
      EXPECT_LE(r.distance, b.upper + 1e-12) << trial;
    }
  }
}

TEST(MinNormPoint, EarlySeparationGivesAValidLowerBound) {
  std::mt19937 rng(15);
  int early = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const auto p = randomPoints<6>(rng, 40, 2.0);
    const auto full = minNormPoint<6>(p);
    MinNormOptions o;
    o.stop_when_separated_by = 0.05;
    const auto quick = minNormPoint<6>(p, o);
    expectValidResult<6>(p, quick);
    EXPECT_LE(quick.lower_bound, full.distance + 1e-12);
    EXPECT_GE(quick.distance, full.distance - 1e-12);
    if (quick.status == MinNormStatus::Separated) {
      ++early;
      EXPECT_GT(quick.lower_bound, 0.05);
      EXPECT_LE(quick.major_cycles, full.major_cycles);
    } else {
      EXPECT_LE(full.distance, 0.05 + 1e-10);
    }
  }
  EXPECT_GT(early, 50);
}

TEST(MinNormPoint, InvalidInputsAndTheIterationCap) {
  EXPECT_EQ(minNormPoint<3>(std::vector<Vec<3>>{}).status, MinNormStatus::EmptyInput);
  std::vector<Vec<3>> bad = {{1, 2, 3}, {std::nan(""), 0, 0}};
  EXPECT_EQ(minNormPoint<3>(bad).status, MinNormStatus::NonFiniteInput);
  bad[1] = Vec<3>(std::numeric_limits<double>::infinity(), 0, 0);
  EXPECT_EQ(minNormPoint<3>(bad).status, MinNormStatus::NonFiniteInput);

  std::mt19937 rng(21);
  const auto p = randomPoints<6>(rng, 60, 0.8);
  MinNormOptions o;
  o.max_iterations = 2;
  const auto capped = minNormPoint<6>(p, o);
  const auto full = minNormPoint<6>(p);
  ASSERT_GT(full.major_cycles + full.minor_cycles, 2);
  EXPECT_EQ(capped.status, MinNormStatus::IterationLimit);
  expectValidResult<6>(p, capped);
  EXPECT_GE(capped.distance, full.distance - 1e-12);
  EXPECT_LE(capped.lower_bound, full.distance + 1e-12);
}

TEST(MinNormPoint, NeverAllocates) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
#endif
  std::mt19937 rng(30);
  const auto p = randomPoints<6>(rng, 80, 0.5);
  const auto q = randomPoints<6>(rng, 80, 3.0);
  const Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>> view(p.front().data(), 6, 80);
  g_allocations = 0;
  g_counting = true;
  const auto a = minNormPoint<6>(p);
  const auto b = minNormPoint<6>(q);
  const auto c = minNormPoint<6>(view);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(a.converged() && b.converged() && c.converged());
  EXPECT_EQ(a.distance, c.distance);
}

}  // namespace
}  // namespace evograsp
