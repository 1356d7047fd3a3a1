// MJCF hands through MuJoCo's compiler: the parallel gripper loads in millimetres with its
// equality coupled; a finger with tilted axes, a hinge reference, two joints in one body and a
// tendon coupling poses its links exactly where MuJoCo's own forward kinematics puts them; bad
// files get errors naming the file and the element.
#include "core/io/MjcfLoader.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <fstream>
#include <memory>
#include <random>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "core/kinematics/HandState.h"
#include "support/HandFileTest.h"
#include "support/TempDir.h"
#include "support/TestMjcf.h"
#include "support/TestUrdf.h"

namespace evograsp {
namespace {

namespace fs = std::filesystem;

using test::replaced;

class Mjcf : public test::HandFileTest {
 protected:
  Mjcf() : HandFileTest("gripper.xml") {}
};

// The same gripper as URDF (checked in UrdfLoader_test) and as MJCF: the same hand.
TEST_F(Mjcf, AParallelGripperLoadsAsItsUrdfTwinDoes) {
  const HandModel hand = io::loadHand(write(test::kParallelGripperMjcf));
  const HandModel twin = io::loadHand(write(test::kParallelGripperUrdf, "gripper.urdf"));
  EXPECT_EQ(hand.source_format, "mjcf");
  EXPECT_EQ(hand.name, twin.name);
  ASSERT_EQ(hand.dofCount(), twin.dofCount());
  ASSERT_EQ(hand.linkCount(), twin.linkCount());
  EXPECT_EQ(hand.dofs[0].joints, twin.dofs[0].joints);
  EXPECT_DOUBLE_EQ(hand.dofs[0].min, twin.dofs[0].min);
  EXPECT_DOUBLE_EQ(hand.dofs[0].max, twin.dofs[0].max);
  HandState state(hand), twin_state(twin);
  for (const double q : {0.0, 20.0, 50.0}) {
    setDofValues(hand, Eigen::VectorXd::Constant(1, q), state);
    setDofValues(twin, Eigen::VectorXd::Constant(1, q), twin_state);
    for (std::size_t l = 0; l < hand.links.size(); ++l) {
      const Aabb a = boundingBox(hand.links[l].mesh), b = boundingBox(twin.links[l].mesh);
      EXPECT_TRUE((state.X_HL[l] * a.center()).isApprox(twin_state.X_HL[l] * b.center(), 1e-12))
          << "link " << l << " at " << q;
      EXPECT_TRUE(a.size().isApprox(b.size(), 1e-12)) << "link " << l;
    }
  }
}

TEST_F(Mjcf, ContactExcludesBecomeDisabledCollisions) {
  // A body welded to the palm ("bare") is part of the palm link: its exclude with the palm is
  // within one link, and nothing.
  std::string text = test::replaced(
      test::kParallelGripperMjcf, "</equality>",
      "</equality>\n  <contact><exclude body1=\"left_finger\" body2=\"right_finger\"/>"
      "<exclude body1=\"base\" body2=\"bare\"/></contact>");
  text = test::replaced(text, "<body name=\"right_finger\"",
                        "<body name=\"bare\" pos=\"0 0.1 0\"/>\n      <body name=\"right_finger\"");
  const HandModel hand = io::loadHand(write(text));
  ASSERT_EQ(hand.disabled_collisions.size(), 1u);
  const auto [a, b] = hand.disabled_collisions[0];
  EXPECT_EQ(hand.links[static_cast<std::size_t>(a)].body, "left_finger");
  EXPECT_EQ(hand.links[static_cast<std::size_t>(b)].body, "right_finger");
}

TEST_F(Mjcf, LinksArePosedWhereMuJoCosKinematicsPutsThem) {
  io::HandFileOptions options;
  options.hand_root = "palm";
  const fs::path file = write(test::kTiltedFingerMjcf, "finger.xml");
  const HandModel hand = io::loadHand(file, FrictionTable{}, options);
  ASSERT_EQ(hand.dofCount(), 2);  // j1 and j2; j3 follows j1, j4 follows j3
  ASSERT_EQ(hand.jointCount(), 4);
  ASSERT_EQ(hand.linkCount(), 4);

  char error[1000] = "";
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> m(
      mj_loadXML(file.c_str(), nullptr, error, sizeof error), mj_deleteModel);
  ASSERT_TRUE(m) << error;
  std::unique_ptr<mjData, decltype(&mj_deleteData)> d(mj_makeData(m.get()), mj_deleteData);
  const auto bodyPose = [&](const char* name) {
    const int b = mj_name2id(m.get(), mjOBJ_BODY, name);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(d->xquat[4 * b], d->xquat[4 * b + 1], d->xquat[4 * b + 2],
                                    d->xquat[4 * b + 3])
                     .toRotationMatrix();
    X.translation() =
        1000 * Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    return X;
  };
  const auto geomCentre = [&](const char* body) {
    const int g = m->body_geomadr[mj_name2id(m.get(), mjOBJ_BODY, body)];
    return (bodyPose("palm").inverse() * Eigen::Vector3d(1000 * d->geom_xpos[3 * g],
                                                         1000 * d->geom_xpos[3 * g + 1],
                                                         1000 * d->geom_xpos[3 * g + 2]))
        .eval();
  };
  HandState state(hand);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u1(-0.6, 1.2), u2(0.0, 0.02);
  const double t0 = 2 * 0.0 + 0.0;  // the tendon's length at qpos0 (every ref is 0 there)
  for (int i = 0; i < 20; ++i) {
    const double q1 = u1(rng), q2 = u2(rng);
    const double q3 = 0.1 + 0.5 * (q1 - 0.2);
    const double q4 = t0 + 0.3 - 2 * q3;
    d->qpos[m->jnt_qposadr[0]] = q1;
    d->qpos[m->jnt_qposadr[1]] = q2;
    d->qpos[m->jnt_qposadr[2]] = q3;
    d->qpos[m->jnt_qposadr[3]] = q4;
    mj_kinematics(m.get(), d.get());
    setDofValues(hand, Eigen::Vector2d(q1, 1000 * q2), state);
    for (int link = 1; link < 4; ++link) {
      const char* body = hand.links[static_cast<std::size_t>(link)].body.c_str();
      const Eigen::Vector3d ours =
          state.X_HL[static_cast<std::size_t>(link)] *
          boundingBox(hand.links[static_cast<std::size_t>(link)].mesh).center();
      EXPECT_LT((ours - geomCentre(body)).norm(), 1e-6)
          << body << " at sample " << i << ": " << ours.transpose() << " vs "
          << geomCentre(body).transpose();
    }
  }
}

TEST_F(Mjcf, BadFilesNameTheFileAndTheElement) {
  const std::string g = test::kParallelGripperMjcf;
  struct Case {
    std::string what, text, expected;
  } cases[] = {
      {"missing mesh",
       replaced(replaced(g, "<worldbody>",
                         "<asset><mesh name=\"m\" file=\"nowhere.stl\"/></asset><worldbody>"),
                "<geom type=\"box\" size=\"0.08 0.015 0.01\"/>",
                "<geom type=\"mesh\" mesh=\"m\"/>"),
       "nowhere.stl"},
      {"NaN range", replaced(g, "range=\"0 0.05\"", "range=\"0 nan\""), "left"},
      {"ball joint",
       replaced(replaced(g, "type=\"slide\" axis=\"1 0 0\"", "type=\"ball\""),
                "<joint joint1=\"right\" joint2=\"left\" polycoef=\"0 1 0 0 0\"/>", ""),
       "joint 'left'"},
      {"free joint",
       replaced(g, "<body name=\"base\">", "<body name=\"base\"><freejoint name=\"f\"/>"),
       "body 'base'"},
      {"slide without range", replaced(g, "range=\"0 0.05\"", ""), "joint 'left'"},
      {"two top-level bodies",
       replaced(g, "</worldbody>", "<body name=\"other\"><geom size=\"0.01\"/></body></worldbody>"),
       "base, other"},
      {"coupled to nothing", replaced(g, "joint2=\"left\"", "joint2=\"thumb\""), "thumb"},
      {"not XML", "<mujoco model=", "malformed XML"},
  };
  for (const Case& c : cases) {
    const std::string error = errorOf(c.text);
    EXPECT_NE(error.find("gripper.xml"), std::string::npos) << c.what << ": " << error;
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.what << ": " << error;
  }
}

}  // namespace
}  // namespace evograsp
