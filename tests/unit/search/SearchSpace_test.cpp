#include "core/search/SearchSpace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "core/model/HandModel.h"
#include "support/TestPaths.h"

// Eigen takes its memory straight from malloc, so counting operator new would miss it: wrap
// malloc itself (glibc only, and not under a sanitizer that owns malloc).
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define EVOGRASP_TEST_NO_MALLOC_HOOK
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define EVOGRASP_TEST_NO_MALLOC_HOOK
#endif
#if defined(__GLIBC__) && !defined(EVOGRASP_TEST_NO_MALLOC_HOOK)
#define EVOGRASP_TEST_COUNT_MALLOC 1
namespace {
bool g_count_mallocs = false;
std::size_t g_malloc_count = 0;
}  // namespace
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  if (g_count_mallocs) ++g_malloc_count;
  return __libc_malloc(size);
}
#endif

namespace evograsp {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

// Barrett, graspit-notes §3.3 (file values; the loader normalises the rows).
EigenGraspBasis barrettBasis() {
  EigenGraspBasis basis;
  basis.vectors.resize(2, 4);
  basis.vectors << 1, 0, 0, 0, 0, 1, 1, 1;
  basis.vectors.row(1).normalize();
  basis.origin = Eigen::Vector4d(1.13, 0.79, 0.79, 0.79);
  basis.scale = Eigen::VectorXd::Ones(4);
  basis.amplitude_min = Eigen::VectorXd::Constant(2, -4.0);
  basis.amplitude_max = Eigen::VectorXd::Constant(2, 4.0);
  return basis;
}

// HumanHand20DOF, eigen/human_eigen_cgdb.xml as listed in graspit-notes §3.4: origin, EG0..EG5.
EigenGraspBasis humanBasis() {
  static const double kTable[20][7] = {
      {0.19197, 0.034087, 0.074145, -0.095752, -0.14243, -0.078782, -0.011948},
      {0.47323, -0.32693, -0.28327, 0.37306, 0.017106, -0.015595, 0.30042},
      {0.67992, -0.17099, 0.26458, 0.096876, -0.024995, -0.031469, 0.054811},
      {0.27881, -0.10252, 0.28808, 0.10774, -0.12247, -0.09409, 0.051906},
      {0, 0, 0, 0, 0, 0, 0},
      {0.49347, -0.41806, -0.37447, 0.30106, 0.061079, 0.070025, 0.036503},
      {0.82186, -0.19203, 0.34216, 0.12745, 0.039986, -0.15124, -0.17394},
      {0.25013, -0.13479, 0.31102, 0.13599, -0.010149, -0.1788, -0.24651},
      {-0.2005, -0.0096439, -0.085612, 0.22693, 0.11978, 0.072107, -0.027802},
      {0.5056, -0.43483, -0.26818, -0.033659, -0.057259, -0.027741, -0.21434},
      {0.72864, -0.21957, 0.19886, -0.009018, 0.3923, -0.064885, -0.22737},
      {0.39479, -0.15292, 0.26111, 0.21118, 0.17858, -0.077309, -0.31797},
      {-0.29755, -0.097505, -0.066266, 0.022653, 0.19113, 0.086505, -0.15336},
      {0.42906, -0.44251, -0.099665, -0.5994, -0.40464, -0.1798, -0.18528},
      {0.35904, -0.27362, 0.18775, -0.29445, 0.42451, -0.031225, 0.50797},
      {0.19415, -0.16543, 0.21355, -0.088552, 0.0029201, -0.14309, 0.49352},
      {0.10917, -0.17303, 0.20494, -0.15438, 0.013994, 0.89659, -0.077819},
      {-0.74088, -0.036373, -0.12406, 0.031568, 0.13188, -0.042279, -0.12365},
      {0.73897, -0.12276, 0.25431, 0.35887, -0.59387, 0.11096, 0.17332},
      {0.046224, -0.087935, 0.054929, 0.0043917, -0.064842, 0.16905, 0.034786},
  };
  EigenGraspBasis basis;
  basis.vectors.resize(6, 20);
  basis.origin.resize(20);
  for (int d = 0; d < 20; ++d) {
    basis.origin[d] = kTable[d][0];
    for (int e = 0; e < 6; ++e) basis.vectors(e, d) = kTable[d][e + 1];
  }
  // The file's rows are unit only to its printed precision; GraspIt! normalises them on load.
  basis.vectors.rowwise().normalize();
  basis.scale = Eigen::VectorXd::Ones(20);
  basis.amplitude_min = Eigen::VectorXd::Constant(6, -4.0);
  basis.amplitude_max = Eigen::VectorXd::Constant(6, 4.0);
  return basis;
}

Eigen::Isometry3d humanApproachFrame() {
  return approachFrame(Eigen::Vector3d(-130, -15, 0), Eigen::Vector3d(0, -1, 0));
}

// Limits so wide that clamping never bites, for the amplitude round trip.
SearchSpace wideSpace(const Eigen::Isometry3d& X_HA) {
  return SearchSpace(X_HA, barrettBasis(), Eigen::VectorXd::Constant(4, -100.0),
                     Eigen::VectorXd::Constant(4, 100.0));
}

std::vector<double> randomState(const SearchSpace& space, std::mt19937_64& rng) {
  std::vector<double> s(static_cast<std::size_t>(space.size()));
  for (int i = 0; i < space.size(); ++i) {
    std::uniform_real_distribution<double> u(space.range(i).min, space.range(i).max);
    s[static_cast<std::size_t>(i)] = u(rng);
  }
  return s;
}

double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Quaterniond q(a * b.transpose());
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

double wrapAngle(double a) {
  return std::remainder(a, 2.0 * kPi);
}

void expectSamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t_tol,
                    double r_tol) {
  EXPECT_LE((a.translation() - b.translation()).norm(), t_tol);
  EXPECT_LE(rotationAngle(a.linear(), b.linear()), r_tol);
}

// ---------------------------------------------------------------------------------------------
// Layout and defaults

TEST(SearchSpace, ThesisOrderAndDefaultRanges) {
  const SearchSpace space = wideSpace(Eigen::Isometry3d::Identity());
  ASSERT_EQ(space.size(), 8);
  const char* names[] = {"Tx", "Ty", "Tz", "theta", "phi", "alpha", "EG 0", "EG 1"};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(space.range(i).name, names[i]);
  EXPECT_EQ(space.range(SearchSpace::kTx).min, -250);
  EXPECT_EQ(space.range(SearchSpace::kTy).max, 250);
  EXPECT_EQ(space.range(SearchSpace::kTz).min, -250);
  EXPECT_EQ(space.range(SearchSpace::kTz).max, 350);
  EXPECT_EQ(space.range(SearchSpace::kTheta).min, 0);
  EXPECT_DOUBLE_EQ(space.range(SearchSpace::kTheta).max, kPi);
  EXPECT_DOUBLE_EQ(space.range(SearchSpace::kPhi).min, -kPi);
  EXPECT_TRUE(space.range(SearchSpace::kPhi).circular);
  EXPECT_FALSE(space.range(SearchSpace::kAlpha).circular);
  EXPECT_EQ(space.range(6).min, -4);
  EXPECT_EQ(space.range(7).max, 4);
  EXPECT_EQ(space.indexOf("phi"), SearchSpace::kPhi);
  EXPECT_EQ(space.indexOf("EG 1"), 7);
  EXPECT_EQ(space.indexOf("Qw"), -1);
}

TEST(SearchSpace, GraspItOrderConversion) {
  const SearchSpace space = wideSpace(Eigen::Isometry3d::Identity());
  const double thesis[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  double graspit[8];
  space.toGraspItOrder(thesis, graspit);
  const double expected[8] = {7, 8, 1, 2, 3, 4, 5, 6};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(graspit[i], expected[i]);
  double back[8];
  space.fromGraspItOrder(graspit, back);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(back[i], thesis[i]);
}

TEST(SearchSpace, ForHandCopiesTheModel) {
  HandModel hand;
  hand.dofs.resize(4);
  for (auto& d : hand.dofs) d.max = 2.0;
  hand.X_HA = humanApproachFrame();
  hand.eigengrasps = barrettBasis();
  hand.eigengrasps.amplitude_min[1] = -2.5;
  SearchSpace space = SearchSpace::forHand(hand);
  hand = HandModel();  // the space must not refer back to the model
  EXPECT_EQ(space.size(), 8);
  EXPECT_EQ(space.range(7).min, -2.5);
  EXPECT_TRUE(space.X_HA().isApprox(humanApproachFrame()));
  EXPECT_EQ(space.dofMax(), Eigen::VectorXd::Constant(4, 2.0));

  // Without eigengrasps GraspIt! searches one amplitude per DOF.
  HandModel bare;
  bare.dofs.resize(3);
  for (auto& d : bare.dofs) d.max = 1.0;
  EXPECT_EQ(SearchSpace::forHand(bare).size(), 9);
}

TEST(SearchSpace, HumanHandApproachFrameMatchesGraspIt) {
  // graspit-notes §1.6 / README: t = [−130, −15, 0], q = [0.7071, 0.7071, 0, 0].
  const Eigen::Isometry3d A = humanApproachFrame();
  EXPECT_LE((A.translation() - Eigen::Vector3d(-130, -15, 0)).norm(), 1e-12);
  const Eigen::Quaterniond q(A.linear());
  const Eigen::Vector4d expected(0.70710678118654752, 0.70710678118654752, 0, 0);
  const Eigen::Vector4d got(q.w(), q.x(), q.y(), q.z());
  EXPECT_LE(std::min((got - expected).norm(), (got + expected).norm()), 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Forward map details

TEST(SearchSpace, HandPoseRemovesTheApproachFrame) {
  const SearchSpace space = wideSpace(humanApproachFrame());
  const double state[8] = {10, -20, 30, 0.7, -2.0, 1.2, 0, 0};
  const Eigen::Isometry3d X_OA = space.approachPose(state);
  expectSamePose(space.handPose(state) * space.X_HA(), X_OA, 1e-12, 1e-12);
  const Eigen::Vector3d u(std::sin(0.7) * std::cos(-2.0), std::sin(0.7) * std::sin(-2.0),
                          std::cos(0.7));
  expectSamePose(
      X_OA,
      Eigen::Translation3d(10, -20, 30) * Eigen::AngleAxisd(1.2, u) * Eigen::Isometry3d::Identity(),
      1e-12, 1e-12);
  // The approach direction of the hand (z of A) is the rotated z axis in the object frame.
  const Eigen::Vector3d dir = space.handPose(state).linear() * space.X_HA().linear().col(2);
  EXPECT_LE((dir - X_OA.linear().col(2)).norm(), 1e-12);
}

TEST(SearchSpace, DofValuesClampToTheLimits) {
  const SearchSpace space(Eigen::Isometry3d::Identity(), barrettBasis(), Eigen::Vector4d::Zero(),
                          Eigen::Vector4d(kPi, 2.5133, 2.5133, 2.5133));
  const double state[8] = {0, 0, 0, 0, 0, 0, 4.0, -4.0};
  Eigen::VectorXd dofs(4);
  space.dofValues(state, dofs);
  EXPECT_DOUBLE_EQ(dofs[0], kPi);  // 1.13 + 4 > π
  const double finger = std::max(0.0, 0.79 - 4.0 / std::sqrt(3.0));
  for (int i = 1; i < 4; ++i) EXPECT_DOUBLE_EQ(dofs[i], finger);
}

// Every posture of an amplitude box lies within dofBounds, whose ends are reached (up to the
// pad) at the box's corners: the range is the exact one, clamped where the limits bite.
void checkDofBounds(const SearchSpace& space, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int b = space.amplitudeCount();
  std::vector<double> state(static_cast<std::size_t>(space.size()), 0.0);
  double* amplitudes = state.data() + SearchSpace::kFirstAmplitude;
  Eigen::VectorXd lo(space.dofCount()), hi(space.dofCount()), dofs(space.dofCount());
  int clamped = 0;
  for (int box = 0; box < 300; ++box) {
    std::vector<double> a_lo(static_cast<std::size_t>(b)), a_hi(static_cast<std::size_t>(b));
    for (int k = 0; k < b; ++k) {
      const VariableRange& r = space.range(SearchSpace::kFirstAmplitude + k);
      std::uniform_real_distribution<double> u(r.min, r.max);
      // Wide boxes, thin ones and single points.
      const double x = u(rng), y = box % 3 == 0 ? x : box % 3 == 1 ? u(rng) : x + 1e-3;
      a_lo[static_cast<std::size_t>(k)] = std::min(x, y);
      a_hi[static_cast<std::size_t>(k)] = std::max(x, y);
    }
    space.dofBounds(a_lo.data(), a_hi.data(), lo, hi);
    Eigen::VectorXd seen_lo = Eigen::VectorXd::Constant(space.dofCount(), HUGE_VAL);
    Eigen::VectorXd seen_hi = Eigen::VectorXd::Constant(space.dofCount(), -HUGE_VAL);
    const int corners = 1 << b;
    for (int sample = 0; sample < corners + 50; ++sample) {
      for (int k = 0; k < b; ++k) {
        const auto i = static_cast<std::size_t>(k);
        std::uniform_real_distribution<double> u(a_lo[i], a_hi[i]);
        amplitudes[k] = sample < corners ? ((sample >> k) & 1 ? a_hi[i] : a_lo[i]) : u(rng);
      }
      space.dofValues(state.data(), dofs);
      for (int d = 0; d < space.dofCount(); ++d) {
        ASSERT_GE(dofs[d], lo[d]) << "box " << box << " DOF " << d;
        ASSERT_LE(dofs[d], hi[d]) << "box " << box << " DOF " << d;
      }
      seen_lo = seen_lo.cwiseMin(dofs);
      seen_hi = seen_hi.cwiseMax(dofs);
    }
    EXPECT_LE((seen_lo - lo).cwiseAbs().maxCoeff(), 1e-9) << "box " << box;
    EXPECT_LE((seen_hi - hi).cwiseAbs().maxCoeff(), 1e-9) << "box " << box;
    clamped += (lo.array() == space.dofMin().array() || hi.array() == space.dofMax().array()).any();
  }
  EXPECT_GT(clamped, 30);  // the limits bit often enough to be tested
}

TEST(SearchSpace, DofBoundsHoldEveryPostureOfAnAmplitudeBox) {
  checkDofBounds(SearchSpace(Eigen::Isometry3d::Identity(), barrettBasis(), Eigen::Vector4d::Zero(),
                             Eigen::Vector4d(kPi, 2.5133, 2.5133, 2.5133)),
                 5);
  checkDofBounds(
      SearchSpace(humanApproachFrame(), humanBasis(), Eigen::VectorXd::Constant(20, -1.0),
                  Eigen::VectorXd::Constant(20, 1.0)),
      6);
}

#ifdef EVOGRASP_TEST_COUNT_MALLOC
TEST(SearchSpace, HotPathDoesNotAllocate) {
  const SearchSpace space(humanApproachFrame(), humanBasis(), Eigen::VectorXd::Constant(20, -1.0),
                          Eigen::VectorXd::Constant(20, 1.0));
  std::mt19937_64 rng(3);
  const std::vector<double> a = randomState(space, rng);
  const std::vector<double> b = randomState(space, rng);
  Eigen::VectorXd dofs(20);
  double sink = 0;
  // The hook must see Eigen's own allocations, or the zero below proves nothing.
  g_malloc_count = 0;
  g_count_mallocs = true;
  Eigen::VectorXd control(static_cast<Eigen::Index>(a.size()));
  g_count_mallocs = false;
  ASSERT_GT(g_malloc_count, 0u);
  control.setOnes();
  sink += control.sum();

  g_malloc_count = 0;
  g_count_mallocs = true;
  for (int k = 0; k < 100; ++k) {
    sink += space.handPose(a.data()).translation().x();
    space.dofValues(a.data(), dofs);
    sink += dofs.sum();
    sink += space.stateDistance(a.data(), b.data(), 100.0);
  }
  g_count_mallocs = false;
  EXPECT_EQ(g_malloc_count, 0u);
  EXPECT_TRUE(std::isfinite(sink));
}
#endif

// ---------------------------------------------------------------------------------------------
// (a) state → pose → state

void roundTrip(const Eigen::Isometry3d& X_HA) {
  const SearchSpace space = wideSpace(X_HA);
  std::mt19937_64 rng(20240611);
  std::vector<double> back(static_cast<std::size_t>(space.size()));
  Eigen::VectorXd dofs(4);
  int compared_states = 0;
  for (int k = 0; k < 10000; ++k) {
    const std::vector<double> s = randomState(space, rng);
    const Eigen::Isometry3d X_OH = space.handPose(s.data());
    space.dofValues(s.data(), dofs);
    space.stateFromPose(X_OH, dofs, back.data());
    SCOPED_TRACE("state " + std::to_string(k));

    // The pose is what matters and must always survive.
    expectSamePose(space.handPose(back.data()), X_OH, 1e-9, 1e-12);
    ASSERT_TRUE(space.checkState(back.data(), space.size()).empty())
        << space.checkState(back.data(), space.size());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], s[i], 1e-9);
    for (int i = SearchSpace::kFirstAmplitude; i < space.size(); ++i)
      EXPECT_NEAR(back[i], s[i], 1e-12);

    // The state itself is unique except at α = 0 (any axis), α = π (u ≡ −u) and θ ∈ {0, π}
    // (any φ); φ = ±π are the same value of a circular variable.
    const double theta = s[SearchSpace::kTheta], alpha = s[SearchSpace::kAlpha];
    if (alpha > 1e-4 && alpha < kPi - 1e-4 && theta > 1e-4 && theta < kPi - 1e-4) {
      ++compared_states;
      EXPECT_NEAR(back[SearchSpace::kAlpha], alpha, 1e-9);
      EXPECT_NEAR(back[SearchSpace::kTheta], theta, 1e-9);
      EXPECT_NEAR(wrapAngle(back[SearchSpace::kPhi] - s[SearchSpace::kPhi]), 0.0, 1e-9);
    }
  }
  EXPECT_GT(compared_states, 9900);
}

TEST(SearchSpace, RoundTripIdentityApproach) {
  roundTrip(Eigen::Isometry3d::Identity());
}
TEST(SearchSpace, RoundTripHumanHandApproach) {
  roundTrip(humanApproachFrame());
}

TEST(SearchSpace, RoundTripDegenerateOrientations) {
  const SearchSpace space = wideSpace(humanApproachFrame());
  Eigen::VectorXd dofs(4);
  double back[8];
  const auto convert = [&](double theta, double phi, double alpha) {
    const double s[8] = {1, 2, 3, theta, phi, alpha, 0.5, -0.5};
    space.dofValues(s, dofs);
    space.stateFromPose(space.handPose(s), dofs, back);
    expectSamePose(space.handPose(back), space.handPose(s), 1e-9, 1e-12);
    EXPECT_TRUE(space.checkState(back, 8).empty()) << space.checkState(back, 8);
  };

  // No rotation: GraspIt!'s convention, axis x.
  convert(1.0, 2.0, 0.0);
  EXPECT_EQ(back[SearchSpace::kAlpha], 0.0);
  EXPECT_DOUBLE_EQ(back[SearchSpace::kTheta], kPi / 2);
  EXPECT_EQ(back[SearchSpace::kPhi], 0.0);

  // Axis on ±z: φ is meaningless, θ stays at the pole.
  convert(0.0, 1.5, 1.0);
  EXPECT_EQ(back[SearchSpace::kTheta], 0.0);
  EXPECT_EQ(back[SearchSpace::kPhi], 0.0);
  EXPECT_NEAR(back[SearchSpace::kAlpha], 1.0, 1e-12);
  convert(kPi, -0.5, 2.0);
  EXPECT_DOUBLE_EQ(back[SearchSpace::kTheta], kPi);
  EXPECT_NEAR(back[SearchSpace::kAlpha], 2.0, 1e-12);

  // Half turn: (u, π) and (−u, π) are the same rotation.
  convert(0.6, 0.4, kPi);
  EXPECT_NEAR(back[SearchSpace::kAlpha], kPi, 1e-9);
  const bool same = std::abs(back[SearchSpace::kTheta] - 0.6) < 1e-7 &&
                    std::abs(wrapAngle(back[SearchSpace::kPhi] - 0.4)) < 1e-7;
  const bool flipped = std::abs(back[SearchSpace::kTheta] - (kPi - 0.6)) < 1e-7 &&
                       std::abs(wrapAngle(back[SearchSpace::kPhi] - 0.4 - kPi)) < 1e-7;
  EXPECT_TRUE(same || flipped) << back[SearchSpace::kTheta] << " " << back[SearchSpace::kPhi];

  // φ = −π and φ = π: one circular value.
  convert(1.0, -kPi, 1.0);
  EXPECT_NEAR(std::abs(back[SearchSpace::kPhi]), kPi, 1e-12);
}

TEST(SearchSpace, StateDistance) {
  const SearchSpace space = wideSpace(humanApproachFrame());
  const double a[8] = {0, 0, 0, 1.0, 0.5, 1.0, 0, 0};
  double b[8] = {30, 40, 0, 1.0, 0.5, 1.0, 3, -3};
  EXPECT_DOUBLE_EQ(space.stateDistance(a, b, 100.0), 0.5);  // 50 mm / 100 mm, posture ignored
  EXPECT_DOUBLE_EQ(space.stateDistance(a, b, 0.0), 0.25);   // not graspable: / 200 mm
  EXPECT_DOUBLE_EQ(space.stateDistance(a, a, 100.0), 0.0);
  // Same axis, α differing by 0.9 rad: d_r = 0.45/π.
  b[0] = b[1] = 0;
  b[SearchSpace::kAlpha] = 1.9;
  EXPECT_NEAR(space.stateDistance(a, b, 100.0), 0.45 / kPi, 1e-12);
  // Equivalent encodings are at distance 0.
  const double c[8] = {0, 0, 0, 0.6, 0.4, kPi, 0, 0};
  const double d[8] = {0, 0, 0, kPi - 0.6, 0.4 - kPi, kPi, 0, 0};
  EXPECT_NEAR(space.stateDistance(c, d, 100.0), 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// (b) GraspIt!'s recorded best states

json loadSaRuns() {
  std::ifstream in(test::graspitResultsDir() / "sa_runs.json");
  EXPECT_TRUE(in.good());
  return json::parse(in);
}

Eigen::Isometry3d poseFromJson(const json& j) {
  const auto& t = j.at("t_mm");
  const auto& q = j.at("q_wxyz");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                  q[3].get<double>())
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  return X;
}

double quaternionGap(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

// The hand as the test knows it: DOF limits from the JSON, everything else from the notes.
SearchSpace recordedHandSpace(const std::string& hand_file, const json& hand) {
  const auto& dof = hand.at("dof");
  Eigen::VectorXd lo(static_cast<Eigen::Index>(dof.size())), hi(lo.size());
  for (std::size_t d = 0; d < dof.size(); ++d) {
    lo[static_cast<Eigen::Index>(d)] = dof[d].at("min_rad").get<double>();
    hi[static_cast<Eigen::Index>(d)] = dof[d].at("max_rad").get<double>();
  }
  const bool human = hand_file.find("HumanHand20DOF") != std::string::npos;
  const Eigen::Isometry3d X_HA = human ? humanApproachFrame() : Eigen::Isometry3d::Identity();
  return SearchSpace(X_HA, human ? humanBasis() : barrettBasis(), lo, hi);
}

TEST(SearchSpace, HandDescriptionsMatchGraspIt) {
  EVOGRASP_REQUIRE_GRASPIT_RESULTS();
  const json runs = loadSaRuns();
  for (const auto& [file, hand] : runs.at("hands").items()) {
    SCOPED_TRACE(file);
    const SearchSpace space = recordedHandSpace(file, hand);
    ASSERT_EQ(space.amplitudeCount(), hand.at("num_eigengrasps").get<int>());

    // The approach frame, from GraspIt!'s own record.
    const Eigen::Isometry3d A = poseFromJson(hand.at("approach_tran_in_palm"));
    EXPECT_LE((space.X_HA().translation() - A.translation()).norm(), 1e-9);
    EXPECT_LE(
        quaternionGap(Eigen::Quaterniond(space.X_HA().linear()), Eigen::Quaterniond(A.linear())),
        1e-9);

    // The basis from the notes against GraspIt!'s normalised vectors.
    const auto& per_unit = hand.at("eg_dof_per_unit_amplitude");
    const auto& origin = hand.at("eg_dof_at_zero_amplitudes_unclamped");
    for (int d = 0; d < space.dofCount(); ++d) {
      EXPECT_NEAR(space.basis().origin[d], origin[static_cast<std::size_t>(d)].get<double>(),
                  1e-12);
      for (int e = 0; e < space.amplitudeCount(); ++e)
        EXPECT_NEAR(
            space.basis().vectors(e, d),
            per_unit[static_cast<std::size_t>(e)][static_cast<std::size_t>(d)].get<double>(), 1e-9);
    }

    // The variables, which GraspIt! lists amplitudes first.
    const auto& vars = hand.at("search_variables");
    ASSERT_EQ(static_cast<int>(vars.size()), space.size());
    std::vector<double> graspit_index(vars.size()), thesis_index(vars.size());
    for (std::size_t i = 0; i < vars.size(); ++i) graspit_index[i] = static_cast<double>(i);
    space.fromGraspItOrder(graspit_index.data(), thesis_index.data());
    for (int i = 0; i < space.size(); ++i) {
      const json& v = vars[static_cast<std::size_t>(thesis_index[static_cast<std::size_t>(i)])];
      EXPECT_EQ(space.range(i).name, v.at("name").get<std::string>());
      EXPECT_NEAR(space.range(i).min, v.at("min").get<double>(), 1e-9);
      EXPECT_NEAR(space.range(i).max, v.at("max").get<double>(), 1e-9);
      EXPECT_EQ(space.range(i).circular, v.at("circular").get<bool>());
    }
  }
}

using SpaceFactory = std::function<SearchSpace(const std::string& hand_file, const json& hand)>;

void checkBestStates(const SpaceFactory& make_space) {
  const json runs = loadSaRuns();
  int checked = 0;
  std::map<std::string, SearchSpace> spaces;
  for (const auto& combo : runs.at("combinations")) {
    const std::string hand_file = combo.at("hand").get<std::string>();
    if (!spaces.count(hand_file))
      spaces.emplace(hand_file, make_space(hand_file, runs.at("hands").at(hand_file)));
    const SearchSpace& space = spaces.at(hand_file);
    for (const auto& run : combo.at("runs")) {
      const json& best = run.at("best_state");
      SCOPED_TRACE(hand_file + " / " + combo.at("object").get<std::string>() + " seed " +
                   std::to_string(run.at("seed").get<int>()));
      const auto aa = best.at("axis_angle_vars").get<std::vector<double>>();
      const auto eg = best.at("eg_amplitudes").get<std::vector<double>>();
      ASSERT_EQ(aa.size(), 6u);
      ASSERT_EQ(static_cast<int>(eg.size()), space.amplitudeCount());
      std::vector<double> state(aa);
      state.insert(state.end(), eg.begin(), eg.end());
      EXPECT_TRUE(space.checkState(state.data(), space.size()).empty())
          << space.checkState(state.data(), space.size());

      const Eigen::Isometry3d recorded = poseFromJson(best.at("palm_pose_in_object"));
      const Eigen::Isometry3d X_OH = space.handPose(state.data());
      EXPECT_LE((X_OH.translation() - recorded.translation()).norm(), 1e-3);
      const auto& q = best.at("palm_pose_in_object").at("q_wxyz");
      const Eigen::Quaterniond q_rec(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                     q[3].get<double>());
      EXPECT_LE(quaternionGap(Eigen::Quaterniond(X_OH.linear()), q_rec), 1e-6);

      const auto dof_rad = best.at("dof_rad").get<std::vector<double>>();
      ASSERT_EQ(static_cast<int>(dof_rad.size()), space.dofCount());
      Eigen::VectorXd dofs(space.dofCount());
      space.dofValues(state.data(), dofs);
      for (int d = 0; d < space.dofCount(); ++d)
        EXPECT_NEAR(dofs[d], dof_rad[static_cast<std::size_t>(d)], 1e-8) << "DOF " << d;

      // And back: the recorded pose gives the recorded position variables (none is degenerate).
      std::vector<double> back(state.size());
      space.stateFromPose(recorded, dofs, back.data());
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], aa[i], 1e-6);
      for (int i = 3; i < 6; ++i)
        EXPECT_NEAR(wrapAngle(back[static_cast<std::size_t>(i)] - aa[static_cast<std::size_t>(i)]),
                    0.0, 1e-6)
            << space.range(i).name;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 30);
}

TEST(SearchSpace, ReproducesGraspItBestStates) {
  EVOGRASP_REQUIRE_GRASPIT_RESULTS();
  checkBestStates(recordedHandSpace);
}

// The same through the real loaders and forHand, so the defaults come from the hand files.
TEST(SearchSpace, LoadedHandsReproduceGraspItBestStates) {
  EVOGRASP_REQUIRE_GRASPIT_RESULTS();
  EVOGRASP_REQUIRE_SHARED_MODELS();
  checkBestStates([](const std::string& hand_file, const json&) {
    const std::string relative = hand_file.substr(hand_file.find("robots/"));
    return SearchSpace::forHand(io::loadHand(test::sharedModelsDir() / relative));
  });
}

// ---------------------------------------------------------------------------------------------
// (c) bad input

TEST(SearchSpace, CheckStateNamesTheProblem) {
  const SearchSpace space = wideSpace(Eigen::Isometry3d::Identity());
  double s[8] = {0, 0, 0, 1, 0, 1, 0, 0};
  EXPECT_EQ(space.checkState(s, 8), "");

  const std::string count = space.checkState(s, 7);
  EXPECT_NE(count.find("expected 8"), std::string::npos) << count;
  EXPECT_NE(count.find("got 7"), std::string::npos) << count;
  EXPECT_NE(space.checkState(nullptr, 8), "");

  s[SearchSpace::kTheta] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(space.checkState(s, 8), "search variable 'theta' is NaN");
  s[SearchSpace::kTheta] = 1;
  s[7] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(space.checkState(s, 8), "search variable 'EG 1' is -inf");
  s[7] = 0;
  s[SearchSpace::kTz] = 400;
  EXPECT_EQ(space.checkState(s, 8), "search variable 'Tz' = 400 is outside its range [-250, 350]");
  s[SearchSpace::kAlpha] = -0.1;  // only the first problem is reported
  EXPECT_NE(space.checkState(s, 8).find("'Tz'"), std::string::npos);
}

TEST(SearchSpace, SetRangeValidates) {
  SearchSpace space = wideSpace(Eigen::Isometry3d::Identity());
  space.setRange(SearchSpace::kTz, -100, 500);
  EXPECT_EQ(space.range(SearchSpace::kTz).min, -100);
  EXPECT_EQ(space.range(SearchSpace::kTz).max, 500);

  const auto message = [&](int i, double lo, double hi) {
    try {
      space.setRange(i, lo, hi);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(SearchSpace::kTx, 5, 5).find("'Tx'"), std::string::npos);
  EXPECT_NE(message(SearchSpace::kTx, 5, 5).find("min must be less than max"), std::string::npos);
  EXPECT_NE(message(SearchSpace::kPhi, 1, -1).find("'phi'"), std::string::npos);
  EXPECT_NE(message(6, nan, 1).find("'EG 0'"), std::string::npos);
  EXPECT_NE(message(6, -inf, 1).find("finite"), std::string::npos);
  EXPECT_NE(message(8, 0, 1).find("index 8"), std::string::npos);
  EXPECT_NE(message(-1, 0, 1).find("index -1"), std::string::npos);
  // A failed call leaves the range as it was.
  EXPECT_EQ(space.range(SearchSpace::kTx).min, -250);
  EXPECT_THROW(space.range(8), InvalidArgument);
}

TEST(SearchSpace, RejectsMismatchedHands) {
  EXPECT_THROW(SearchSpace(Eigen::Isometry3d::Identity(), barrettBasis(), Eigen::VectorXd::Zero(3),
                           Eigen::VectorXd::Ones(3)),
               InvalidArgument);
  EigenGraspBasis bad = barrettBasis();
  bad.amplitude_min[0] = 4;  // Limits min = max in an eigengrasp file
  try {
    SearchSpace(Eigen::Isometry3d::Identity(), bad, Eigen::VectorXd::Zero(4),
                Eigen::VectorXd::Ones(4));
    ADD_FAILURE() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'EG 0'"), std::string::npos) << e.what();
  }
  const SearchSpace space = wideSpace(Eigen::Isometry3d::Identity());
  double out[8];
  EXPECT_THROW(space.stateFromPose(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(3), out),
               InvalidArgument);
}

}  // namespace
}  // namespace evograsp
