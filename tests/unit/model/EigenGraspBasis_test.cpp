#include "core/model/EigenGraspBasis.h"

#include <gtest/gtest.h>

#include <random>

#include "core/io/HandLoader.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

TEST(EigenGraspBasis, AmplitudesRoundTripThroughDofs) {
  // A random 3 × 7 basis with unit rows: dofs(a) projects back to a exactly (no clamping).
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  EigenGraspBasis basis;
  basis.vectors = Eigen::MatrixXd::NullaryExpr(3, 7, [&] { return g(rng); });
  basis.vectors.rowwise().normalize();
  basis.origin = Eigen::VectorXd::NullaryExpr(7, [&] { return g(rng); });
  basis.scale = Eigen::VectorXd::Constant(7, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd a = Eigen::VectorXd::NullaryExpr(3, [&] { return 2 * g(rng); });
    Eigen::VectorXd dofs(7);
    basis.amplitudesToDofsUnclamped(a, dofs);
    EXPECT_TRUE(basis.dofsToAmplitudes(dofs).isApprox(a, 1e-10));
  }
}

TEST(EigenGraspBasis, BuiltInBarrettMapping) {
  const HandModel hand = io::loadHand(test::resourceDir() / "hands/barrett/barrett.xml");
  ASSERT_EQ(hand.eigengrasps.count(), 2);
  Eigen::VectorXd dofs(4);
  hand.eigengrasps.amplitudesToDofsUnclamped(Eigen::Vector2d(0.5, 1.0), dofs);
  // resources/hands/barrett/eigen: spread = 1.047198 + a0, each finger = 0.8 + a1/√3 (the
  // file's 0.57735, normalised to a unit vector on loading).
  EXPECT_NEAR(dofs[0], 1.547198, 1e-12);
  for (int f = 1; f < 4; ++f) EXPECT_NEAR(dofs[f], 0.8 + 1.0 / std::sqrt(3.0), 1e-9);
  hand.eigengrasps.amplitudesToDofsUnclamped(Eigen::Vector2d(-4, -4), dofs);
  hand.clampDofs(dofs);
  EXPECT_DOUBLE_EQ(dofs[0], hand.dofs[0].min);
  EXPECT_DOUBLE_EQ(dofs[1], hand.dofs[1].min);
  // The inverse on DOFs the eigengrasps can reach.
  const Eigen::Vector2d a(0.1, -0.3);
  hand.eigengrasps.amplitudesToDofsUnclamped(a, dofs);
  EXPECT_TRUE(hand.eigengrasps.dofsToAmplitudes(dofs).isApprox(a, 1e-9));
}

// GraspIt!'s own eigengrasp file (graspit-notes §3.3): a cross-check of the numbers there.
TEST(EigenGraspBasis, GraspItBarrettMapping) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const HandModel hand = io::loadHand(test::sharedModelsDir() / "robots/Barrett/Barrett.xml");
  Eigen::VectorXd dofs(4);
  hand.eigengrasps.amplitudesToDofsUnclamped(Eigen::Vector2d(0.5, 1.0), dofs);
  // graspit-notes §3.3: spread = 1.13 + a0, each finger = 0.79 + 0.57735·a1.
  EXPECT_NEAR(dofs[0], 1.63, 1e-12);
  for (int f = 1; f < 4; ++f) EXPECT_NEAR(dofs[f], 0.79 + 1.0 / std::sqrt(3.0), 1e-9);
  hand.eigengrasps.amplitudesToDofsUnclamped(Eigen::Vector2d(-4, -4), dofs);
  hand.clampDofs(dofs);
  EXPECT_DOUBLE_EQ(dofs[0], 0.0);
  EXPECT_DOUBLE_EQ(dofs[1], 0.0);
  const Eigen::VectorXd a = hand.eigengrasps.dofsToAmplitudes(Eigen::Vector4d(1.2, 1, 1, 1));
  EXPECT_NEAR(a[0], 0.07, 1e-12);
  EXPECT_NEAR(a[1], 0.21 * std::sqrt(3.0), 1e-9);
}

TEST(EigenGraspBasis, IdentityWithoutAFile) {
  const auto basis = EigenGraspBasis::identity(Eigen::Vector2d(0, -1), Eigen::Vector2d(2, 1));
  EXPECT_EQ(basis.count(), 2);
  EXPECT_TRUE(basis.origin.isApprox(Eigen::Vector2d(1, 0)));
}

}  // namespace
}  // namespace evograsp
