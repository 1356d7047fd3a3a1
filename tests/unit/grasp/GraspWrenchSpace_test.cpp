#include "core/grasp/GraspWrenchSpace.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>
#include <vector>

#include "support/TestPaths.h"

namespace evograsp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- Independent reference: hull facets by brute force over all D-subsets ---------------------
//
// Every facet hyperplane of a full-dimensional polytope passes through D affinely independent
// input points and has all points on one side, so trying every D-subset finds them all without
// any incremental-hull machinery. Exponential, but exact up to roundoff for the ~24–40 points
// used here. The volume recurses: vol_D = Σ_facets dist(c, F)·vol_{D−1}(F) / D.

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

template <int D>
struct RefFacet {
  Vec<D> normal;  // unit, outward
  double d = 0;   // plane normal·x = d; all points have normal·x ≤ d
  std::vector<int> on;
};

void subsets(int n, int k, int start, std::vector<int>& cur,
             const std::function<void(const std::vector<int>&)>& f) {
  if (static_cast<int>(cur.size()) == k) {
    f(cur);
    return;
  }
  for (int i = start; i <= n - (k - static_cast<int>(cur.size())); ++i) {
    cur.push_back(i);
    subsets(n, k, i + 1, cur, f);
    cur.pop_back();
  }
}

template <int D>
std::vector<RefFacet<D>> bruteFacets(const std::vector<Vec<D>>& p, double tol) {
  std::vector<RefFacet<D>> facets;
  const int n = static_cast<int>(p.size());
  if (n < D) return facets;
  std::vector<int> cur;
  subsets(n, D, 0, cur, [&](const std::vector<int>& idx) {
    Vec<D> normal;
    if constexpr (D == 1) {
      normal << 1.0;
    } else {
      // Generalised cross product of the D−1 edge vectors (cofactor expansion).
      Eigen::Matrix<double, D - 1, D> e;
      for (int k = 1; k < D; ++k) e.row(k - 1) = (p[idx[k]] - p[idx[0]]).transpose();
      for (int c = 0; c < D; ++c) {
        Eigen::Matrix<double, D - 1, D - 1> m;
        for (int r = 0, cc = 0; r < D; ++r)
          if (r != c) m.col(cc++) = e.col(r);
        normal[c] = ((c % 2) ? -1.0 : 1.0) * m.determinant();
      }
    }
    const double len = normal.norm();
    if (len < 1e-12) return;
    normal /= len;
    double d = normal.dot(p[idx[0]]);
    double lo = 0, hi = 0;
    for (const auto& q : p) {
      const double s = normal.dot(q) - d;
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    if (hi > tol && lo < -tol) return;
    if (hi > tol) {
      normal = -normal;
      d = -d;
    }
    for (const auto& f : facets)
      if ((f.normal - normal).norm() < 1e-7 && std::abs(f.d - d) < 1e-7) return;
    RefFacet<D> f{normal, d, {}};
    for (int j = 0; j < n; ++j)
      if (std::abs(normal.dot(p[j]) - d) <= tol) f.on.push_back(j);
    facets.push_back(std::move(f));
  });
  return facets;
}

template <int D>
double bruteVolume(const std::vector<Vec<D>>& p, double tol) {
  if (p.empty()) return 0;
  if constexpr (D == 1) {
    double lo = p[0][0], hi = p[0][0];
    for (const auto& q : p) lo = std::min(lo, q[0]), hi = std::max(hi, q[0]);
    return hi - lo;
  } else {
    Vec<D> c = Vec<D>::Zero();
    for (const auto& q : p) c += q;
    c /= static_cast<double>(p.size());
    double volume = 0;
    for (const auto& f : bruteFacets<D>(p, tol)) {
      const double h = f.d - f.normal.dot(c);
      if (h <= tol) continue;  // flat set: every "facet" passes through the centroid
      // Orthonormal coordinates inside the facet hyperplane.
      Eigen::Matrix<double, D, D> q =
          Eigen::HouseholderQR<Eigen::Matrix<double, D, 1>>(f.normal).householderQ() *
          Eigen::Matrix<double, D, D>::Identity();
      std::vector<Vec<D - 1>> proj;
      for (int j : f.on)
        proj.push_back(q.template rightCols<D - 1>().transpose() * (p[j] - p[f.on[0]]));
      volume += h * bruteVolume<D - 1>(proj, tol) / D;
    }
    return volume;
  }
}

struct Reference {
  double epsilon = -1;
  double volume = 0;
  bool force_closure = false;
};

Reference bruteReference(const std::vector<Vector6d>& w, bool with_volume = true) {
  std::vector<Vec<6>> p(w.begin(), w.end());
  Reference r;
  const auto facets = bruteFacets<6>(p, 1e-10);
  double eps = std::numeric_limits<double>::infinity();
  for (const auto& f : facets) eps = std::min(eps, f.d);
  if (!facets.empty() && eps > 1e-10) {
    r.force_closure = true;
    r.epsilon = eps;
  }
  if (with_volume) r.volume = bruteVolume<6>(p, 1e-10);
  return r;
}

// Support function h(u) = max_i u·w_i; min over unit u is ε when the origin is inside, so the
// minimum over any direction sample is an upper bound that approaches ε from above.
double supportUpperBound(const std::vector<Vector6d>& w, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s < samples; ++s) {
    Vector6d u;
    for (int k = 0; k < 6; ++k) u[k] = g(rng);
    u.normalize();
    double h = -std::numeric_limits<double>::infinity();
    for (const auto& x : w) h = std::max(h, u.dot(x));
    best = std::min(best, h);
  }
  return best;
}

std::vector<Vector6d> allWrenches(const std::vector<GraspContact>& cs, double rho,
                                  const Eigen::Vector3d& cog = Eigen::Vector3d::Zero()) {
  std::vector<Vector6d> w;
  for (const auto& c : cs) contactWrenches(c, cog, rho, w);
  return w;
}

GraspContact onSphere(const Eigen::Vector3d& dir, double radius, double mu,
                      ContactModel model = ContactModel::PointWithFriction, double tau = 1.6) {
  GraspContact c;
  c.point_O = radius * dir.normalized();
  c.normal_O = -dir.normalized();
  c.mu = mu;
  c.model = model;
  c.torsion_mm = tau;
  return c;
}

// Random contacts on a 50 mm sphere: one opposing "thumb" and the rest spread around the other
// side, like a power grasp.
std::vector<GraspContact> randomGrasp(std::mt19937& rng, int n, double mu, ContactModel model) {
  std::normal_distribution<double> g;
  const Eigen::Vector3d a = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  std::vector<GraspContact> cs;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d centre = i == 0 ? -a : a;
    const double spread = i == 0 ? 0.3 : 0.9;
    const Eigen::Vector3d d = centre + spread * Eigen::Vector3d(g(rng), g(rng), g(rng));
    cs.push_back(onSphere(d, 50, mu, model));
  }
  return cs;
}

// ---- Edges and wrenches -----------------------------------------------------------------------

TEST(GraspWrenchSpace, PointContactEdgesAreTheInscribedOctagon) {
  const auto e = pointContactEdges();
  ASSERT_EQ(e.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(e[i][0], std::cos(i * kPi / 4), 1e-15);
    EXPECT_NEAR(e[i][1], std::sin(i * kPi / 4), 1e-15);
    EXPECT_EQ(e[i].tail<4>().norm(), 0.0);
  }
  EXPECT_EQ(pointContactEdges(5).size(), 5u);
}

TEST(GraspWrenchSpace, SoftFingerEdgesLieOnTheFrictionEllipsoid) {
  const double tau = 2.0;
  const auto e = softFingerEdges(tau);
  ASSERT_EQ(e.size(), 20u);
  int poles = 0;
  for (const auto& x : e) {
    EXPECT_NEAR(x[0] * x[0] + x[1] * x[1] + x[5] * x[5] / (tau * tau), 1.0, 1e-12);
    EXPECT_EQ(x[2], 0.0);
    if (std::abs(std::abs(x[5]) - tau) < 1e-12) ++poles;
  }
  EXPECT_EQ(poles, 2);
  // The 45° ring: cos45·s and sin45·s with s = 1/√(½ + ½/τ²).
  const double s = 1.0 / std::sqrt(0.5 + 0.5 / (tau * tau));
  EXPECT_NEAR(e[1][0], std::cos(kPi / 4) * s, 1e-12);
  EXPECT_NEAR(e[1][5], std::sin(kPi / 4) * s, 1e-12);
}

TEST(GraspWrenchSpace, SingleContactWrenchesByHand) {
  // Contact on +x of a sphere, normal −x (parallel to x, so t_x = n × z = (0, 1, 0) and
  // t_y = n × t_x = (0, 0, −1)); μ = 0.5, ρ = 50.
  GraspContact c = onSphere({1, 0, 0}, 50, 0.5);
  std::vector<Vector6d> w;
  contactWrenches(c, Eigen::Vector3d::Zero(), 50, w);
  ASSERT_EQ(w.size(), 8u);
  Vector6d expect0, expect2;
  // θ = 0: f = (−1, 0.5, 0), τ = (50,0,0) × f / 50 = (0, 0, 0.5).
  expect0 << -1, 0.5, 0, 0, 0, 0.5;
  // θ = 90°: f = (−1, 0, −0.5), τ = (0, 0.5, 0).
  expect2 << -1, 0, -0.5, 0, 0.5, 0;
  EXPECT_LT((w[0] - expect0).norm(), 1e-12);
  EXPECT_LT((w[2] - expect2).norm(), 1e-12);

  // Normal −z at (0, 0, 50), CoG shifted to (10, 0, 0), ρ = 100: t_x = n × x = (0, −1, 0),
  // t_y = (−1, 0, 0); θ = 0: f = (0, −0.5, −1), r = (−10, 0, 50),
  // r × f = (0·(−1) − 50·(−0.5), 50·0 − (−10)·(−1), (−10)·(−0.5) − 0) = (25, −10, 5).
  GraspContact top = onSphere({0, 0, 1}, 50, 0.5);
  w.clear();
  contactWrenches(top, Eigen::Vector3d(10, 0, 0), 100, w);
  Vector6d expect_top;
  expect_top << 0, -0.5, -1, 0.25, -0.1, 0.05;
  EXPECT_LT((w[0] - expect_top).norm(), 1e-12);

  // Soft finger: the torsion pole adds μ·e_τ·n/ρ to the torque and nothing to the force.
  GraspContact soft = onSphere({1, 0, 0}, 50, 0.5, ContactModel::SoftFinger, 2.0);
  w.clear();
  contactWrenches(soft, Eigen::Vector3d::Zero(), 50, w);
  ASSERT_EQ(w.size(), 20u);
  Vector6d pole;
  pole << -1, 0, 0, -0.5 * 2.0 / 50, 0, 0;
  EXPECT_LT((w[0] - pole).norm(), 1e-12);
}

TEST(GraspWrenchSpace, FinalGraspEnergyIsThesisEquation41) {
  GraspQuality q;
  q.epsilon = 0.1;
  q.volume = 0.5;
  EXPECT_DOUBLE_EQ(finalGraspEnergy(q), -(10.0 + 15.0));
  EXPECT_DOUBLE_EQ(finalGraspEnergy(GraspQuality{}), 100.0);
}

// ---- Degenerate inputs ------------------------------------------------------------------------

TEST(GraspWrenchSpace, DegenerateSetsGiveMinusOneAndZeroSilently) {
  GraspWrenchSpace gws;
  std::vector<std::vector<GraspContact>> cases;
  cases.push_back({});                              // no contacts
  cases.push_back({onSphere({1, 0, 0}, 50, 0.5)});  // one octagon: 2-D
  cases.push_back({onSphere({1, 0, 0}, 50, 0.5), onSphere({0.3, 1, 0}, 50, 0.5)});  // ≤ 5-D
  std::vector<GraspContact> frictionless;  // six single wrenches
  for (int i = 0; i < 6; ++i)
    frictionless.push_back(onSphere({std::cos(i), std::sin(i), 0.2 * i}, 50, 0));
  cases.push_back(frictionless);
  // Frictionless contacts in one plane: forces in the plane, torques about its normal → 3-D.
  std::vector<GraspContact> planar;
  for (int i = 0; i < 9; ++i) {
    GraspContact c = onSphere({std::cos(0.7 * i), std::sin(0.7 * i), 0}, 50, 0);
    c.normal_O = Eigen::Vector3d(std::cos(0.7 * i + 0.3), std::sin(0.7 * i + 0.3), 0);
    planar.push_back(c);
  }
  cases.push_back(planar);
  // The same contact repeated: duplicates collapse to one octagon.
  cases.push_back(std::vector<GraspContact>(5, onSphere({0, 1, 0}, 50, 1.0)));

  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  for (const auto& cs : cases) {
    const GraspQuality q = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
    EXPECT_EQ(q.epsilon, -1);
    EXPECT_EQ(q.volume, 0);
    EXPECT_FALSE(q.force_closure);
    EXPECT_EQ(q.facet_count, 0);
    EXPECT_FALSE(q.note.empty());
  }
  EXPECT_EQ(gws.evaluate(cases[1], Eigen::Vector3d::Zero(), 0).note.empty(), false);
  // An explicit wrench set in a hyperplane (τz = 0) with many points.
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::vector<Vector6d> flat;
  for (int i = 0; i < 30; ++i) {
    Vector6d w;
    for (int k = 0; k < 6; ++k) w[k] = g(rng);
    w[5] = 0;
    flat.push_back(w);
  }
  const GraspQuality qf = gws.evaluateWrenches(flat);
  EXPECT_EQ(qf.epsilon, -1);
  EXPECT_EQ(qf.volume, 0);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(GraspWrenchSpace, TwoAntipodalPointContactsAreNotForceClosure) {
  // Every wrench has τ about the contact axis equal to zero (r ∥ axis and no torsion), so the
  // wrench set lies in a hyperplane for any μ.
  GraspWrenchSpace gws;
  for (double mu : {0.2, 1.0, 3.0}) {
    const std::vector<GraspContact> cs = {onSphere({1, 0, 0}, 50, mu),
                                          onSphere({-1, 0, 0}, 50, mu)};
    for (const auto& w : allWrenches(cs, 50)) EXPECT_NEAR(w[3], 0.0, 1e-15);
    const GraspQuality q = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
    EXPECT_EQ(q.epsilon, -1) << mu;
    EXPECT_FALSE(q.force_closure);
  }
}

TEST(GraspWrenchSpace, TwoAntipodalSoftFingersAreForceClosureForAnyPositiveMu) {
  // Physically: torsional friction resists torque about the axis; opposite tangential friction
  // forces at the two ends resist torque about the perpendicular axes (τ = 2·R·f_t) and the two
  // normals squeeze along the axis. So FC holds for every μ > 0 (with e_τ > 0), not only large μ.
  GraspWrenchSpace gws;
  double previous = 0;
  for (double mu : {0.05, 0.3, 1.0}) {
    const std::vector<GraspContact> cs = {onSphere({1, 0, 0}, 50, mu, ContactModel::SoftFinger),
                                          onSphere({-1, 0, 0}, 50, mu, ContactModel::SoftFinger)};
    const auto w = allWrenches(cs, 50);
    const GraspQuality q = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
    ASSERT_TRUE(q.force_closure) << mu << " " << q.note;
    EXPECT_GT(q.epsilon, previous);
    previous = q.epsilon;
    EXPECT_LE(q.epsilon, supportUpperBound(w, 20000, 1) + 1e-9);
    if (mu == 0.3) {
      const Reference ref = bruteReference(w, /*with_volume=*/false);
      ASSERT_TRUE(ref.force_closure);
      EXPECT_NEAR(q.epsilon, ref.epsilon, 1e-8 * ref.epsilon + 1e-10);
    }
  }
  // Without torsion capacity (e_τ → 0) the pair degenerates to two point contacts.
  const std::vector<GraspContact> weak = {
      onSphere({1, 0, 0}, 50, 0.5, ContactModel::SoftFinger, 1e-9),
      onSphere({-1, 0, 0}, 50, 0.5, ContactModel::SoftFinger, 1e-9)};
  EXPECT_FALSE(gws.evaluate(weak, Eigen::Vector3d::Zero(), 50).force_closure);
}

// ---- Against the brute-force reference --------------------------------------------------------

TEST(GraspWrenchSpace, ThreeSymmetricContactsOnACylinderMatchTheReference) {
  // Three contacts 120° apart round a 30 mm cylinder, tilted normals so the set is generic.
  GraspWrenchSpace gws;
  std::vector<GraspContact> cs;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * kPi * i / 3;
    GraspContact c;
    c.point_O = Eigen::Vector3d(30 * std::cos(a), 30 * std::sin(a), 0);
    c.normal_O = -Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    c.mu = 0.5;
    cs.push_back(c);
  }
  const auto w = allWrenches(cs, 60);
  const GraspQuality q = gws.evaluate(cs, Eigen::Vector3d::Zero(), 60);
  const Reference ref = bruteReference(w);
  ASSERT_EQ(q.force_closure, ref.force_closure);
  ASSERT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, ref.epsilon, 1e-8 * ref.epsilon);
  EXPECT_NEAR(q.volume, ref.volume, 1e-8 * ref.volume);
  EXPECT_LE(q.epsilon, supportUpperBound(w, 20000, 2) + 1e-9);
  EXPECT_EQ(q.wrench_count, 24);
}

TEST(GraspWrenchSpace, FourTetrahedralContactsOnASphereMatchTheReference) {
  GraspWrenchSpace gws;
  const std::vector<Eigen::Vector3d> dirs = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  std::vector<GraspContact> cs;
  for (const auto& d : dirs) cs.push_back(onSphere(d, 50, 0.3));
  const auto w = allWrenches(cs, 50);
  const GraspQuality q = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
  const Reference ref = bruteReference(w, /*with_volume=*/false);
  ASSERT_EQ(q.force_closure, ref.force_closure);
  ASSERT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, ref.epsilon, 1e-8 * ref.epsilon);
}

TEST(GraspWrenchSpace, RandomThreeContactGraspsMatchTheReference) {
  GraspWrenchSpace gws;
  std::mt19937 rng(11);
  int fc = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const double mu = trial % 2 ? 1.0 : 0.3;
    const auto cs = randomGrasp(rng, 3, mu, ContactModel::PointWithFriction);
    const auto w = allWrenches(cs, 50);
    const GraspQuality q = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
    const Reference ref = bruteReference(w);
    EXPECT_EQ(q.force_closure, ref.force_closure) << trial;
    if (ref.force_closure) {
      ++fc;
      EXPECT_NEAR(q.epsilon, ref.epsilon, 1e-8 * ref.epsilon) << trial;
    } else {
      EXPECT_EQ(q.epsilon, -1);
    }
    EXPECT_NEAR(q.volume, ref.volume, 1e-8 * ref.volume) << trial;
  }
  EXPECT_GT(fc, 0);
}

// ---- Properties -------------------------------------------------------------------------------

TEST(GraspWrenchSpace, EpsilonGrowsWithFriction) {
  GraspWrenchSpace gws;
  double previous = 0;
  for (double mu : {0.5, 0.7, 0.9, 1.1, 1.3}) {
    std::vector<GraspContact> cs;
    for (int i = 0; i < 3; ++i) {
      const double a = 2 * kPi * i / 3;
      cs.push_back(onSphere({std::cos(a), std::sin(a), 0.2}, 50, mu));
    }
    const GraspQuality q = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
    ASSERT_TRUE(q.force_closure) << mu;
    EXPECT_GT(q.epsilon, previous) << mu;
    previous = q.epsilon;
  }
}

TEST(GraspWrenchSpace, ContactOrderDoesNotMatter) {
  GraspWrenchSpace gws;
  std::mt19937 rng(5);
  auto cs = randomGrasp(rng, 5, 0.5, ContactModel::PointWithFriction);
  const GraspQuality a = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
  ASSERT_GT(a.volume, 0);
  for (int k = 0; k < 3; ++k) {
    std::shuffle(cs.begin(), cs.end(), rng);
    const GraspQuality b = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
    EXPECT_NEAR(b.volume, a.volume, 1e-8 * a.volume);
    EXPECT_EQ(b.force_closure, a.force_closure);
    EXPECT_NEAR(b.epsilon, a.epsilon, 1e-8 * std::abs(a.epsilon));
  }
}

TEST(GraspWrenchSpace, VolumeScalesWithTheCubeOfTheTorqueScale) {
  // Dividing torques by ρ scales three of the six axes by 1/ρ, so ν ∝ ρ⁻³.
  GraspWrenchSpace gws;
  std::mt19937 rng(8);
  const auto cs = randomGrasp(rng, 4, 0.6, ContactModel::PointWithFriction);
  const GraspQuality a = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
  const GraspQuality b = gws.evaluate(cs, Eigen::Vector3d::Zero(), 100);
  ASSERT_GT(a.volume, 0);
  EXPECT_NEAR(a.volume / b.volume, 8.0, 1e-7);
  // Moving the CoG with the contacts changes nothing.
  auto moved = cs;
  for (auto& c : moved) c.point_O += Eigen::Vector3d(5, -7, 3);
  const GraspQuality m = gws.evaluate(moved, Eigen::Vector3d(5, -7, 3), 50);
  EXPECT_NEAR(m.volume, a.volume, 1e-8 * a.volume);
}

TEST(GraspWrenchSpace, RandomGraspsAreStableAndSilent) {
  GraspWrenchSpace gws;
  std::mt19937 rng(21);
  testing::internal::CaptureStderr();
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 3 + trial % 6;
    const ContactModel m =
        trial % 3 == 0 ? ContactModel::SoftFinger : ContactModel::PointWithFriction;
    auto cs = randomGrasp(rng, n, trial % 2 ? 1.0 : 0.3, m);
    cs.push_back(cs.back());  // an exact duplicate contact
    cs.back().point_O += Eigen::Vector3d(1e-7, 0, 0);
    const GraspQuality q = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
    EXPECT_TRUE(std::isfinite(q.epsilon) && std::isfinite(q.volume));
    EXPECT_GE(q.volume, 0);
    EXPECT_EQ(q.force_closure, q.epsilon > 0);
    if (q.force_closure) {
      EXPECT_LE(q.epsilon, supportUpperBound(allWrenches(cs, 50), 2000, trial) + 1e-9);
    }
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(GraspWrenchSpace, QhullOptionSetsAgree) {
  std::mt19937 rng(4);
  const auto cs = randomGrasp(rng, 4, 0.5, ContactModel::SoftFinger);
  GraspWrenchSpace joggle("QJ"), triangulated("Qt"), exact("Qx");
  const GraspQuality a = joggle.evaluate(cs, Eigen::Vector3d::Zero(), 50);
  const GraspQuality b = triangulated.evaluate(cs, Eigen::Vector3d::Zero(), 50);
  const GraspQuality c = exact.evaluate(cs, Eigen::Vector3d::Zero(), 50);
  ASSERT_TRUE(a.force_closure && b.force_closure && c.force_closure);
  EXPECT_NEAR(a.epsilon, b.epsilon, 1e-8 * b.epsilon);
  EXPECT_NEAR(c.epsilon, b.epsilon, 1e-8 * b.epsilon);
  EXPECT_NEAR(a.volume, b.volume, 1e-8 * b.volume);
  EXPECT_NEAR(c.volume, b.volume, 1e-8 * b.volume);
}

TEST(GraspWrenchSpace, MovedAndThreadLocalInstancesGiveTheSameResults) {
  std::mt19937 rng(6);
  std::vector<std::vector<GraspContact>> grasps;
  for (int i = 0; i < 8; ++i)
    grasps.push_back(randomGrasp(rng, 4, 0.5, ContactModel::PointWithFriction));
  GraspWrenchSpace serial;
  std::vector<GraspQuality> expect;
  for (const auto& g : grasps) expect.push_back(serial.evaluate(g, Eigen::Vector3d::Zero(), 50));

  GraspWrenchSpace moved = std::move(serial);
  EXPECT_EQ(moved.evaluate(grasps[0], Eigen::Vector3d::Zero(), 50).volume, expect[0].volume);

  std::vector<std::vector<GraspQuality>> got(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      GraspWrenchSpace local;
      for (int r = 0; r < 3; ++r)
        for (const auto& g : grasps)
          got[t].push_back(local.evaluate(g, Eigen::Vector3d::Zero(), 50));
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 2; ++t)
    for (size_t i = 0; i < got[t].size(); ++i) {
      EXPECT_EQ(got[t][i].volume, expect[i % grasps.size()].volume);
      EXPECT_EQ(got[t][i].epsilon, expect[i % grasps.size()].epsilon);
    }
}

// ---- Skipping the hull for grasps that are not force closure
// -------------------------------------

// ForceClosureOnly either returns the Always result bit for bit or, when its pre-check proved the
// origin outside, the documented no-hull result for a grasp the Always path also calls non-FC.
void expectModesAgree(const GraspQuality& always, const GraspQuality& quick) {
  EXPECT_EQ(quick.force_closure, always.force_closure);
  EXPECT_EQ(quick.epsilon, always.epsilon);
  EXPECT_EQ(quick.wrench_count, always.wrench_count);
  if (quick.force_closure) {
    EXPECT_GT(quick.volume, 0);
  }
  const bool skipped = quick.note.find("volume not computed") != std::string::npos;
  if (skipped) {
    EXPECT_FALSE(always.force_closure);
    EXPECT_EQ(quick.epsilon, -1);
    EXPECT_EQ(quick.volume, 0);
    EXPECT_EQ(quick.facet_count, 0);
    EXPECT_EQ(quick.note,
              "not force closure (origin outside the wrench hull); volume not computed");
  } else {
    EXPECT_EQ(quick.volume, always.volume);
    EXPECT_EQ(quick.facet_count, always.facet_count);
    EXPECT_EQ(quick.note, always.note);
  }
}

TEST(GraspWrenchSpace, OriginOutsideIsAProvenSeparation) {
  std::mt19937 rng(31);
  std::normal_distribution<double> g;
  // Every point on or beyond the hyperplane w0 = d: the distance is exactly d when the foot
  // (d, 0, …) is in the hull, which the symmetric cloud around it makes sure of.
  const double d = 0.01;
  std::vector<Vector6d> slab;
  for (int i = 0; i < 60; ++i) {
    Vector6d w;
    for (int k = 0; k < 6; ++k) w[k] = g(rng);
    w[0] = d + (i % 2 ? 0.0 : std::abs(w[0]));
    slab.push_back(w);
    w.tail<5>() *= -1;
    slab.push_back(w);
  }
  EXPECT_TRUE(originOutside(slab, 0));
  EXPECT_TRUE(originOutside(slab, 0.999 * d));
  EXPECT_FALSE(originOutside(slab, 1.001 * d));
  EXPECT_FALSE(originOutside(slab, std::nan("")));
  EXPECT_FALSE(originOutside({}, 0));

  // A force-closure grasp is never "outside"; two far-apart non-FC ones are.
  const std::vector<GraspContact> tet = {
      onSphere({1, 1, 1}, 50, 0.3), onSphere({1, -1, -1}, 50, 0.3), onSphere({-1, 1, -1}, 50, 0.3),
      onSphere({-1, -1, 1}, 50, 0.3)};
  const auto w = allWrenches(tet, 50);
  EXPECT_FALSE(originOutside(w, 0));
  const std::vector<GraspContact> push = {onSphere({1, 0, 0}, 50, 0.3),
                                          onSphere({1, 0.3, 0.2}, 50, 0.3)};
  EXPECT_TRUE(originOutside(allWrenches(push, 50), forceClosureTolerance(allWrenches(push, 50))));

  // The tolerance is Qhull-sized: far below any meaningful ε, far above double roundoff.
  const double tol = forceClosureTolerance(w);
  EXPECT_GT(tol, 1e-12);
  EXPECT_LT(tol, 1e-7);
}

TEST(GraspWrenchSpace, ForceClosureOnlyAgreesWithAlwaysOnRandomGrasps) {
  GraspWrenchSpace gws;
  std::mt19937 rng(41);
  int skipped = 0, fc = 0, non_fc = 0;
  for (int trial = 0; trial < 240; ++trial) {
    const int n = 2 + trial % 7;
    const double mu = 0.2 + 0.2 * (trial % 5);
    const ContactModel m =
        trial % 3 == 0 ? ContactModel::SoftFinger : ContactModel::PointWithFriction;
    const auto cs = randomGrasp(rng, n, mu, m);
    const GraspQuality a = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
    const GraspQuality b =
        gws.evaluate(cs, Eigen::Vector3d::Zero(), 50, VolumeMode::ForceClosureOnly);
    SCOPED_TRACE(testing::Message() << "trial " << trial << " n=" << n << " mu=" << mu);
    expectModesAgree(a, b);
    const auto w = allWrenches(cs, 50);
    if (originOutside(w, forceClosureTolerance(w))) {
      EXPECT_FALSE(a.force_closure);
    }
    skipped += b.facet_count == 0 && a.facet_count > 0;
    (a.force_closure ? fc : non_fc)++;
  }
  EXPECT_GT(fc, 20);
  EXPECT_GT(non_fc, 20);
  // Nearly every full-dimensional non-FC grasp misses the origin by far more than roundoff.
  EXPECT_GT(skipped, non_fc / 2);
}

TEST(GraspWrenchSpace, ForceClosureOnlyAgreesAtTheForceClosureThreshold) {
  // Three contacts tilted towards +z lose force closure below some μ*; right at μ* the origin is
  // on the hull boundary, where the pre-check and Qhull's tolerance meet.
  auto grasp = [](double mu) {
    std::vector<GraspContact> cs;
    for (int i = 0; i < 3; ++i) {
      const double a = 2 * kPi * i / 3;
      cs.push_back(onSphere({std::cos(a), std::sin(a), 0.2}, 50, mu));
    }
    return cs;
  };
  GraspWrenchSpace gws;
  double lo = 0.01, hi = 0.5;
  ASSERT_FALSE(gws.evaluate(grasp(lo), Eigen::Vector3d::Zero(), 50).force_closure);
  ASSERT_TRUE(gws.evaluate(grasp(hi), Eigen::Vector3d::Zero(), 50).force_closure);
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (gws.evaluate(grasp(mid), Eigen::Vector3d::Zero(), 50).force_closure ? hi : lo) = mid;
  }
  for (double delta : {-1e-3, -1e-6, -1e-9, -1e-12, 0.0, 1e-12, 1e-9, 1e-6, 1e-3}) {
    for (double mu : {lo + delta, hi + delta}) {
      const auto cs = grasp(mu);
      const GraspQuality a = gws.evaluate(cs, Eigen::Vector3d::Zero(), 50);
      const GraspQuality b =
          gws.evaluate(cs, Eigen::Vector3d::Zero(), 50, VolumeMode::ForceClosureOnly);
      SCOPED_TRACE(testing::Message() << "mu* + " << mu - lo);
      expectModesAgree(a, b);
    }
  }
  // Well below μ* the pre-check does skip the hull.
  const GraspQuality far =
      gws.evaluate(grasp(0.5 * lo), Eigen::Vector3d::Zero(), 50, VolumeMode::ForceClosureOnly);
  EXPECT_EQ(far.facet_count, 0);
  EXPECT_EQ(far.epsilon, -1);
}

TEST(GraspWrenchSpace, ForceClosureOnlyKeepsDegenerateNotesAndOptionSets) {
  GraspWrenchSpace gws;
  const std::vector<GraspContact> pair = {onSphere({1, 0, 0}, 50, 0.5),
                                          onSphere({-1, 0, 0}, 50, 0.5)};
  const GraspQuality a = gws.evaluate(pair, Eigen::Vector3d::Zero(), 50);
  const GraspQuality b =
      gws.evaluate(pair, Eigen::Vector3d::Zero(), 50, VolumeMode::ForceClosureOnly);
  EXPECT_EQ(a.note, b.note);  // flat sets are reported as flat in both modes
  std::mt19937 rng(43);
  for (const char* options : {"Qt", "Qx"}) {
    GraspWrenchSpace other(options);
    for (int trial = 0; trial < 20; ++trial) {
      const auto cs = randomGrasp(rng, 3 + trial % 4, 0.4, ContactModel::PointWithFriction);
      expectModesAgree(
          other.evaluate(cs, Eigen::Vector3d::Zero(), 50),
          other.evaluate(cs, Eigen::Vector3d::Zero(), 50, VolumeMode::ForceClosureOnly));
    }
  }
}

// ---- GraspIt!'s own numbers -------------------------------------------------------------------

TEST(GraspWrenchSpace, AgreesWithGraspItAutograspQuality) {
  EVOGRASP_REQUIRE_GRASPIT_RESULTS();
  const auto path = test::graspitResultsDir() / "autograsp_quality.json";
  std::ifstream in(path);
  if (!in) GTEST_SKIP() << "missing " << path;
  const auto j = nlohmann::json::parse(in);
  GraspWrenchSpace gws;

  struct Tally {
    int total = 0, agree = 0, both_fc = 0;
    std::vector<double> eps_err, vol_err;
  };
  Tally all, barrett, soft;
  int mode_checks = 0, mode_skips = 0, mode_non_fc = 0;
  for (const auto& combo : j["combinations"]) {
    const double rho = combo["object_max_radius_mm"];
    const bool is_barrett = std::string(combo["hand"]).find("Barrett") != std::string::npos;
    for (const auto& g : combo["grasps"]) {
      std::vector<GraspContact> cs;
      for (const auto& c : g["contacts"]) {
        GraspContact k;
        k.point_O = Eigen::Vector3d(c["pos_obj_mm"][0], c["pos_obj_mm"][1], c["pos_obj_mm"][2]);
        // normal_obj is the hand-side frame's z (out of the object); ours points in.
        k.normal_O = -Eigen::Vector3d(c["normal_obj"][0], c["normal_obj"][1], c["normal_obj"][2])
                          .normalized();
        k.mu = c["cof"];
        cs.push_back(k);
      }
      const GraspQuality q = gws.evaluate(cs, Eigen::Vector3d::Zero(), rho);
      const bool fc = g["force_closure"];
      // GraspIt! makes contacts on elastic (rubber, μ = 1 here) fingertips soft fingers
      // despite the file's "point contact" label; e_τ is unknown, so use the default.
      auto soft_cs = cs;
      for (auto& k : soft_cs)
        if (k.mu == 1.0) k.model = ContactModel::SoftFinger;
      const GraspQuality qs = is_barrett ? q : gws.evaluate(soft_cs, Eigen::Vector3d::Zero(), rho);
      for (const auto* grasp : {&cs, &soft_cs}) {
        const GraspQuality& exact = grasp == &cs ? q : qs;
        if (grasp == &soft_cs && is_barrett) continue;
        const GraspQuality quick =
            gws.evaluate(*grasp, Eigen::Vector3d::Zero(), rho, VolumeMode::ForceClosureOnly);
        expectModesAgree(exact, quick);
        ++mode_checks;
        mode_non_fc += !exact.force_closure;
        mode_skips += quick.facet_count == 0 && exact.facet_count > 0;
      }
      ++soft.total;
      soft.agree += fc == qs.force_closure;
      if (fc && qs.force_closure) {
        ++soft.both_fc;
        const double ge = g["epsilon"];
        soft.eps_err.push_back(std::abs(qs.epsilon - ge) / ge);
      }
      for (Tally* t : {&all, is_barrett ? &barrett : nullptr}) {
        if (!t) continue;
        ++t->total;
        t->agree += fc == q.force_closure;
        if (fc && q.force_closure) {
          ++t->both_fc;
          const double ge = g["epsilon"], gv = g["volume"];
          t->eps_err.push_back(std::abs(q.epsilon - ge) / ge);
          t->vol_err.push_back(std::abs(q.volume - gv) / gv);
        }
      }
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  for (const auto& [name, t] :
       {std::pair<const char*, const Tally&>{"all", all}, {"Barrett", barrett}, {"soft tip", soft}})
    std::printf(
        "[ GraspIt  ] %-8s FC agreement %d/%d, both FC %d, median |Δε|/ε %.4f, median |Δν|/ν "
        "%.4f\n",
        name, t.agree, t.total, t.both_fc, median(t.eps_err), median(t.vol_err));
  std::printf(
      "[ GraspIt  ] ForceClosureOnly skipped the hull on %d of %d non-FC evaluations (%d in all)\n",
      mode_skips, mode_non_fc, mode_checks);
  EXPECT_GT(mode_skips, 0);
  ASSERT_EQ(all.total, 300);
  // Barrett: rigid links, so GraspIt's 8-edge point contacts are exactly our model.
  EXPECT_EQ(barrett.agree, barrett.total);
  EXPECT_LE(median(barrett.eps_err), 0.01);
  EXPECT_LE(median(barrett.vol_err), 0.01);
  // HumanHand: GraspIt gives several rubber-fingertip grasps no hull at all (ν = 0), which
  // 8-edge point contacts on the same data cannot reproduce; see the report.
  EXPECT_GE(all.agree, static_cast<int>(0.9 * all.total));
  EXPECT_LE(median(all.eps_err), 0.05);
  EXPECT_GE(soft.agree, all.agree);
  EXPECT_LE(median(soft.eps_err), 0.01);
}

}  // namespace
}  // namespace evograsp
