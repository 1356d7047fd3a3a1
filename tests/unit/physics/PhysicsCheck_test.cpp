// The physics check on analytic cases: a box squeezed between the test gripper's two fingers
// holds against a push below μ × its grip force and slips well above it (the grip force
// computed here from the actuator's gain and the squeeze); one finger alone never holds; the
// same input gives the same result; bad input gets clear errors.
#include "core/physics/PhysicsCheck.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/Errors.h"
#include "core/geometry/PrimitiveMeshes.h"
#include "core/io/HandLoader.h"
#include "core/io/MeshWriter.h"
#include "core/io/ObjectLoader.h"
#include "core/kinematics/HandState.h"
#include "core/physics/PhysicsBatch.h"
#include "support/TempDir.h"
#include "support/TestMeshes.h"
#include "support/TestUrdf.h"

namespace evograsp {
namespace {

// A 40 × 30 × 30 mm box centred on the origin, as OFF; open when one face is dropped.
std::string boxText(bool drop_a_face) {
  TriangleMesh box = test::boxMesh(Eigen::Vector3d(40, 30, 30));
  if (drop_a_face) box.triangles.resize(box.triangles.size() - 2);
  return io::offText(box);
}

// Bit for bit: the same verdict, displacements and rotations.
void expectSameResult(const PhysicsResult& a, const PhysicsResult& b) {
  EXPECT_EQ(a.held, b.held);
  ASSERT_EQ(a.directions.size(), b.directions.size());
  for (std::size_t i = 0; i < a.directions.size(); ++i) {
    EXPECT_EQ(a.directions[i].displacement_mm, b.directions[i].displacement_mm) << "push " << i;
    EXPECT_EQ(a.directions[i].rotation_deg, b.directions[i].rotation_deg) << "push " << i;
  }
}

class Physics : public ::testing::Test {
 protected:
  HandModel gripper() const {
    return io::loadHand(dir.write("gripper.urdf", test::kParallelGripperUrdf));
  }
  ObjectModel box(bool drop_a_face = false) const {
    return io::loadObject(dir.write(drop_a_face ? "open.off" : "box.off", boxText(drop_a_face)));
  }
  // The palm 50 mm below the box's centre, so that the fingers (z 10 to 90 mm) reach across it.
  static Eigen::Isometry3d handPose() {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0, 0, -50);
    return X;
  }
  // Each finger's inner face is at 60 − v mm from the middle: v = 40 touches the 40 mm box.
  static Eigen::VectorXd touching() { return Eigen::VectorXd::Constant(1, 40.0); }
  static Eigen::VectorXd open() { return Eigen::VectorXd::Constant(1, 30.0); }
  test::TempDir dir;
};

TEST_F(Physics, ABoxHoldsBelowTheFrictionLimitAndSlipsAboveIt) {
  PhysicsParameters p;
  // Pushes along the finger faces only, where friction alone holds the box (−z would push it
  // onto the palm).
  p.directions = {Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  // The one actuator pushes kp × squeeze on the coupled fingers, which share it: the two
  // contacts' normal forces add up to it, and their friction to μ times that.
  const double grip_n = p.kp_prismatic * p.squeeze_mm * 1e-3;
  const double limit_n = p.sliding_friction * grip_n;
  const HandModel hand = gripper();
  const ObjectModel object = box();
  p.push_acceleration = 0.3 * limit_n / p.object_mass_kg;
  const PhysicsResult weak = PhysicsScene(hand, object, p).simulate(handPose(), open(), touching());
  EXPECT_TRUE(weak.held) << weak.failure;
  ASSERT_EQ(weak.directions.size(), 3u);
  for (const PushResult& r : weak.directions) EXPECT_LT(r.displacement_mm, 5.0);
  p.push_acceleration = 3.0 * limit_n / p.object_mass_kg;
  const PhysicsResult strong =
      PhysicsScene(hand, object, p).simulate(handPose(), open(), touching());
  EXPECT_FALSE(strong.held);
  for (const PushResult& r : strong.directions) {
    EXPECT_FALSE(r.held);
    EXPECT_NEAR(r.force_n.norm(), 3.0 * limit_n, 1e-9);
  }
  EXPECT_LT(weak.penetration_mm, 1.0);
}

TEST_F(Physics, GraspItFrictionTakesTheTablesCoefficient) {
  const HandModel hand = gripper();
  const ObjectModel object = box();
  PhysicsParameters p;
  p.graspit_friction = true;
  p.sliding_friction = 5.0;  // ignored with GraspIt!'s table: pushes sized on it would all hold
  p.directions = {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const double mu =
      FrictionTable{}.staticFriction(hand.links[1].material.name, object.material.name);
  ASSERT_LT(mu, 1.0);
  const double limit_n = mu * p.kp_prismatic * p.squeeze_mm * 1e-3;
  p.push_acceleration = 0.3 * limit_n / p.object_mass_kg;
  EXPECT_TRUE(PhysicsScene(hand, object, p).simulate(handPose(), open(), touching()).held);
  p.push_acceleration = 3.0 * limit_n / p.object_mass_kg;
  EXPECT_FALSE(PhysicsScene(hand, object, p).simulate(handPose(), open(), touching()).held);
}

TEST_F(Physics, OneFingerAloneNeverHolds) {
  // The gripper without its coupling: the right finger stays open, the left pushes alone.
  HandModel hand = gripper();
  hand.joints[1].dof = 0;
  hand.joints[1].ratio = 0.0;
  const ObjectModel object = box();
  const PhysicsResult r =
      PhysicsScene(hand, object, PhysicsParameters{}).simulate(handPose(), open(), touching());
  EXPECT_FALSE(r.held);
}

TEST_F(Physics, TheSameInputGivesTheSameResult) {
  const HandModel hand = gripper();
  const ObjectModel object = box();
  PhysicsParameters p;
  p.directions = {Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, -1, 1)};
  const PhysicsScene scene(hand, object, p);
  Eigen::Isometry3d X = handPose();
  X.rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  expectSameResult(scene.simulate(X, open(), touching()), scene.simulate(X, open(), touching()));
}

TEST_F(Physics, APushThatEndsAtRestGivesTheFullPushVerdict) {
  const HandModel hand = gripper();
  const ObjectModel object = box();
  PhysicsParameters settled;
  settled.directions = {Eigen::Vector3d::UnitY(), Eigen::Vector3d(0, -1, 1),
                        Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ()};
  PhysicsParameters full = settled;
  full.settle_seconds = 0;
  const double limit_n =
      settled.sliding_friction * settled.kp_prismatic * settled.squeeze_mm * 1e-3;
  int ended_early = 0;
  for (const double strength : {0.3, 0.7, 3.0}) {
    settled.push_acceleration = full.push_acceleration =
        strength * limit_n / settled.object_mass_kg;
    const PhysicsResult a =
        PhysicsScene(hand, object, settled).simulate(handPose(), open(), touching());
    const PhysicsResult b =
        PhysicsScene(hand, object, full).simulate(handPose(), open(), touching());
    ASSERT_EQ(a.directions.size(), b.directions.size());
    EXPECT_EQ(a.held, b.held) << strength;
    for (std::size_t i = 0; i < a.directions.size(); ++i) {
      EXPECT_EQ(a.directions[i].held, b.directions[i].held) << strength << " push " << i;
      EXPECT_LE(a.directions[i].seconds, settled.push_seconds + 1e-9);
      // A held push that ended early had come to rest: the rest of it moves the object little.
      if (a.directions[i].held && a.directions[i].seconds < settled.push_seconds) {
        ++ended_early;
        EXPECT_LT(b.directions[i].displacement_mm - a.directions[i].displacement_mm,
                  0.1 * settled.max_displacement_mm);
      }
      // A failing push ends once past the limit, before the push time when it is far past.
      if (!b.directions[i].held) {
        EXPECT_FALSE(a.directions[i].held);
      }
      if (b.directions[i].held) {
        EXPECT_NEAR(b.directions[i].seconds, full.push_seconds, 1e-9);
      }
    }
  }
  EXPECT_GT(ended_early, 0) << "no push ever came to rest";
}

TEST_F(Physics, HooksRecordTheTestAndStopIt) {
  const HandModel hand = gripper();
  const ObjectModel object = box();
  PhysicsParameters p;
  p.directions = {Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
  const PhysicsScene scene(hand, object, p);
  std::vector<PhysicsFrame> frames;
  PhysicsHooks hooks;
  hooks.record = [&frames](const PhysicsFrame& f) { frames.push_back(f); };
  const PhysicsResult r = scene.simulate(handPose(), open(), touching(), nullptr, hooks);
  ASSERT_FALSE(frames.empty());
  // The first frame is the start: the hand at the grasp pose, open, the object not moved yet.
  EXPECT_TRUE(frames.front().X_OH.isApprox(handPose(), 1e-9));
  EXPECT_EQ(frames.front().phase, PhysicsFrame::Phase::Close);
  Eigen::VectorXd start(hand.jointCount());
  computeJointValues(hand, open(), start);
  EXPECT_TRUE(frames.front().joint_values.isApprox(start, 1e-9));
  // Phases in order, each push once; a frame every 0.02 s of simulated time.
  double simulated = 3 * p.drive_seconds;
  for (const PushResult& d : r.directions) simulated += d.seconds;
  EXPECT_NEAR(static_cast<double>(frames.size()), simulated / hooks.frame_seconds, 8.0);
  for (std::size_t i = 1; i < frames.size(); ++i) {
    EXPECT_GE(frames[i].phase, frames[i - 1].phase);
    EXPECT_GE(frames[i].direction, frames[i - 1].direction);
  }
  EXPECT_EQ(frames.back().phase, PhysicsFrame::Phase::Push);
  EXPECT_EQ(frames.back().direction, 1);
  // Squeezed, the fingers have closed onto the box: 40 mm apart at the faces, not 30.
  EXPECT_GT(frames.back().joint_values[0], 39.0);
  StopToken stop;
  stop.requestStop();
  hooks.stop = &stop;
  const PhysicsResult stopped = scene.simulate(handPose(), open(), touching(), nullptr, hooks);
  EXPECT_FALSE(stopped.held);
  EXPECT_EQ(stopped.failure, "stopped");
}

TEST_F(Physics, GraspsOnManyThreadsGiveTheOneThreadResults) {
  const HandModel hand = gripper();
  const ObjectModel object = box();
  PhysicsParameters p;
  p.directions = {Eigen::Vector3d::UnitY(), Eigen::Vector3d(1, 0, 1)};
  const PhysicsScene scene(hand, object, p);
  std::vector<PhysicsGrasp> grasps;
  for (int i = 0; i < 5; ++i) {
    Eigen::Isometry3d X = handPose();
    X.rotate(Eigen::AngleAxisd(0.05 * i, Eigen::Vector3d::UnitX()));
    grasps.push_back({X, open(), touching(), std::nullopt});
  }
  ThreadPool one(1), three(3);
  std::vector<std::size_t> heard;
  const auto a = simulateGrasps(scene, grasps, one);
  const auto b =
      simulateGrasps(scene, grasps, three, nullptr,
                     [&heard](std::size_t i, const PhysicsResult&) { heard.push_back(i); });
  ASSERT_EQ(a.size(), grasps.size());
  ASSERT_EQ(b.size(), grasps.size());
  std::sort(heard.begin(), heard.end());
  EXPECT_EQ(heard, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  for (std::size_t i = 0; i < a.size(); ++i) expectSameResult(a[i], b[i]);
  StopToken stop;
  stop.requestStop();
  for (const PhysicsResult& r : simulateGrasps(scene, grasps, three, &stop)) {
    EXPECT_FALSE(r.held);
    EXPECT_EQ(r.failure, "not run");
  }
}

TEST_F(Physics, BadInputGetsClearErrors) {
  const HandModel hand = gripper();
  const ObjectModel object = box();
  PhysicsParameters p;
  p.object_mass_kg = 0.0;
  EXPECT_THROW(PhysicsScene(hand, object, p), InvalidArgument);
  p.object_mass_kg = -1.0;
  EXPECT_THROW(PhysicsScene(hand, object, p), InvalidArgument);
  try {
    PhysicsScene(hand, box(true), PhysicsParameters{});
    ADD_FAILURE() << "an open object mesh was simulated";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a closed mesh"), std::string::npos) << e.what();
  }
  // One triangle missing among a sphere's many: nearly closed, simulated with a warning.
  TriangleMesh sphere = spherePrimitive(18.0, 32);
  sphere.triangles.pop_back();
  const ObjectModel holed = io::loadObject(dir.write("holed.off", io::offText(sphere)));
  const PhysicsScene nearly(hand, holed, PhysicsParameters{});
  ASSERT_EQ(nearly.warnings().size(), 1u);
  EXPECT_NE(nearly.warnings()[0].find("not quite closed (3 open"), std::string::npos)
      << nearly.warnings()[0];
  HandModel still = hand;
  still.dofs[0].default_velocity = 0.0;
  try {
    PhysicsScene(still, object, PhysicsParameters{});
    ADD_FAILURE() << "a hand with no closing DOF was simulated";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no DOF that closes"), std::string::npos) << e.what();
  }
  const PhysicsScene scene(hand, object, PhysicsParameters{});
  EXPECT_THROW(scene.simulate(handPose(), Eigen::VectorXd::Zero(2), touching()), InvalidArgument);
  // Started 10 mm inside the box (the fingers' faces at 60 − 50 mm from the middle, the box's
  // at 20), past a 5 mm limit: a failure, not a simulation.
  PhysicsParameters strict;
  strict.max_penetration_mm = 5.0;
  const PhysicsResult inside = PhysicsScene(hand, object, strict)
                                   .simulate(handPose(), Eigen::VectorXd::Constant(1, 50.0),
                                             Eigen::VectorXd::Constant(1, 50.0));
  EXPECT_FALSE(inside.held);
  EXPECT_NEAR(inside.penetration_mm, 10.0, 0.5);
  EXPECT_EQ(inside.failure, "the hand starts inside the object");
  EXPECT_TRUE(inside.directions.empty());
}

}  // namespace
}  // namespace evograsp
