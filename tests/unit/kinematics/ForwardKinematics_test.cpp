// Barrett forward kinematics against the frame origins computed by hand from its DH table
// (graspit-notes §1.5), and invariants of the DH chain that hold for any hand. The built-in
// Barrett has GraspIt!'s kinematics (resources/README.md), so every check runs on it; GraspIt!'s
// own Barrett repeats them when ../shared is there, with its virtual contacts besides.
#include <gtest/gtest.h>

#include <random>

#include "core/io/HandLoader.h"
#include "core/kinematics/HandState.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

// Origin of the frame after the k-th joint of a chain: the pose of the link attached there.
Eigen::Vector3d jointFrameOrigin(const HandModel& hand, const HandState& state, int chain, int k) {
  const Chain& c = hand.chains[chain];
  Eigen::Isometry3d X = c.X_HB;
  for (int j = 0; j <= k; ++j) {
    const int g = c.first_joint + j;
    X = X * jointTransform(hand.joints[g], state.joint_values[g]);
  }
  return X.translation();
}

// The parameter: which Barrett file, "builtin" or "graspit".
class BarrettFk : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (std::string(GetParam()) == "graspit") {
      EVOGRASP_REQUIRE_SHARED_MODELS();
      hand_ = io::loadHand(test::sharedModelsDir() / "robots/Barrett/Barrett.xml");
    } else {
      hand_ = io::loadHand(test::resourceDir() / "hands/barrett/barrett.xml");
    }
  }
  HandModel hand_;
};

TEST_P(BarrettFk, ZeroPosture) {
  HandState state(hand_);
  setDofValues(hand_, Eigen::Vector4d::Zero(), state);
  EXPECT_TRUE(jointFrameOrigin(hand_, state, 0, 0).isApprox(Eigen::Vector3d(25, 50, -1), 1e-4));
  EXPECT_TRUE(state.X_HL[2].translation().isApprox(Eigen::Vector3d(25, 119.734, 5.101), 1e-4))
      << state.X_HL[2].translation().transpose();
  EXPECT_TRUE(state.X_HL[3].translation().isApprox(Eigen::Vector3d(25, 158.625, 43.992), 1e-4));
  const int thumb0 = hand_.findLink(2, 0), thumb1 = hand_.findLink(2, 1);
  EXPECT_TRUE(state.X_HL[thumb0].translation().isApprox(Eigen::Vector3d(0, -119.734, 5.101), 1e-4));
  EXPECT_TRUE(
      state.X_HL[thumb1].translation().isApprox(Eigen::Vector3d(0, -158.625, 43.992), 1e-4));
}

// GraspIt!'s virtual contact #0 on the thumb's proximal link (graspit-notes §1.5): its contact
// file, not the kinematics, so only on GraspIt!'s Barrett.
TEST(GraspItBarrettFk, ThumbContactInTheZeroPosture) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const HandModel hand = io::loadHand(test::sharedModelsDir() / "robots/Barrett/Barrett.xml");
  HandState state(hand);
  setDofValues(hand, Eigen::Vector4d::Zero(), state);
  const VirtualContact& vc = hand.virtual_contacts[0];
  EXPECT_EQ(vc.link, hand.findLink(2, 0));
  const Eigen::Vector3d p = state.X_HL[vc.link] * vc.p_L;
  const Eigen::Vector3d n = state.X_HL[vc.link].linear() * vc.n_L;
  EXPECT_NEAR((p - Eigen::Vector3d(0, -98.786, 16.659)).norm(), 0.0, 2e-3);
  EXPECT_NEAR((n - Eigen::Vector3d(0, 0.041, 0.999)).norm(), 0.0, 2e-3);
}

TEST_P(BarrettFk, EigengraspOriginPosture) {
  HandState state(hand_);
  setDofValues(hand_, Eigen::Vector4d(1.13, 0.79, 0.79, 0.79), state);
  const auto near = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return (a - b).norm() < 2e-3;
  };
  EXPECT_TRUE(near(jointFrameOrigin(hand_, state, 0, 0), {70.221, 21.333, -1}));
  EXPECT_TRUE(near(state.X_HL[2].translation(), {110.691, 40.425, 52.830}))
      << state.X_HL[2].translation().transpose();
  EXPECT_TRUE(near(state.X_HL[3].translation(), {97.522, 34.213, 105.867}));
  EXPECT_TRUE(near(state.X_HL[hand_.findLink(2, 0)].translation(), {0, -94.748, 52.830}));
  EXPECT_TRUE(near(state.X_HL[hand_.findLink(2, 1)].translation(), {0, -80.187, 105.867}));
  // Chain 1 mirrors chain 0 in x.
  const Eigen::Vector3d a = state.X_HL[3].translation(), b = state.X_HL[6].translation();
  EXPECT_TRUE(near(b, {-a.x(), a.y(), a.z()})) << b.transpose();
}

TEST_P(BarrettFk, DistalJointFollowsAThird) {
  HandState state(hand_);
  setDofValues(hand_, Eigen::Vector4d(0, 0.9, 0, 0), state);
  EXPECT_NEAR(state.joint_values[1], 0.9, 1e-12);
  EXPECT_NEAR(state.joint_values[2], 0.3, 1e-9);
  EXPECT_NEAR(state.joint_values[5], 0.0, 1e-12);
}

TEST_P(BarrettFk, LinkLengthsAreRigid) {
  // Whatever the posture, consecutive joint frames of a finger stay a_k apart (d = 0).
  HandState state(hand_);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Vector4d q;
    for (int i = 0; i < 4; ++i)
      q[i] = hand_.dofs[i].min + u(rng) * (hand_.dofs[i].max - hand_.dofs[i].min);
    setDofValues(hand_, q, state);
    EXPECT_NEAR((state.X_HL[3].translation() - state.X_HL[2].translation()).norm(), 55.0, 1e-9);
    EXPECT_NEAR((state.X_HL[2].translation() - state.X_HL[1].translation()).norm(), 70.0, 1e-9);
    EXPECT_TRUE(state.X_HL[3].linear().isUnitary(1e-12));
  }
}

INSTANTIATE_TEST_SUITE_P(BothBarretts, BarrettFk, ::testing::Values("builtin", "graspit"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           return std::string(param.param);
                         });

}  // namespace
}  // namespace evograsp
