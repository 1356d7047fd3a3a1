// URDF hands through urdfdom: a parallel gripper written here (two prismatic fingers, one a
// mimic of the other) loads with the right kinematics in millimetres, a revolute finger keeps
// URDF's joint axes and origins, and bad files get errors naming the file and the element.
#include "core/io/UrdfLoader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "core/kinematics/HandState.h"
#include "support/HandFileTest.h"
#include "support/TempDir.h"
#include "support/TestUrdf.h"

namespace evograsp {
namespace {

namespace fs = std::filesystem;

using test::replaced;

Eigen::Vector3d centreOf(const HandModel& hand, const HandState& state, int link) {
  const TriangleMesh& mesh = hand.links[static_cast<std::size_t>(link)].mesh;
  return state.X_HL[static_cast<std::size_t>(link)] * boundingBox(mesh).center();
}

class Urdf : public test::HandFileTest {
 protected:
  Urdf() : HandFileTest("gripper.urdf") {}
};

TEST_F(Urdf, AParallelGripperLoadsInMillimetresWithItsMimicCoupled) {
  const HandModel hand = io::loadHand(write(test::kParallelGripperUrdf));
  EXPECT_EQ(hand.source_format, "urdf");
  ASSERT_EQ(hand.dofCount(), 1);
  ASSERT_EQ(hand.jointCount(), 2);
  ASSERT_EQ(hand.linkCount(), 3);
  EXPECT_EQ(hand.dofs[0].joints, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(hand.dofs[0].min, 0.0);
  EXPECT_DOUBLE_EQ(hand.dofs[0].max, 50.0);
  EXPECT_TRUE(boundingBox(hand.links[0].mesh).size().isApprox(Eigen::Vector3d(160, 30, 20)));
  EXPECT_TRUE(hand.approachDirection().isApprox(Eigen::Vector3d::UnitZ()));
  HandState state(hand);
  for (const double q : {0.0, 20.0, 50.0}) {
    setDofValues(hand, Eigen::VectorXd::Constant(1, q), state);
    EXPECT_TRUE(centreOf(hand, state, 1).isApprox(Eigen::Vector3d(-65 + q, 0, 50), 1e-12)) << q;
    EXPECT_TRUE(centreOf(hand, state, 2).isApprox(Eigen::Vector3d(65 - q, 0, 50), 1e-12)) << q;
  }
}

TEST_F(Urdf, RevoluteFingersTurnAboutTheirUrdfAxes) {
  // A two-joint finger with tilted axes and origins, checked against URDF's own rule
  // child = parent * origin * Rot(axis, q), written out here with Eigen.
  const std::string urdf = R"(<robot name="finger">
  <link name="palm"><collision><geometry><sphere radius="0.02"/></geometry></collision></link>
  <link name="a"><collision><origin xyz="0.02 0 0"/><geometry><cylinder radius="0.005" length="0.03"/></geometry></collision></link>
  <link name="b"><collision><origin xyz="0.01 0.01 0"/><geometry><box size="0.01 0.02 0.01"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="a"/>
    <origin xyz="0.03 0.01 -0.02" rpy="0.3 -0.2 0.5"/><axis xyz="0 1 1"/>
    <limit lower="-1" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/>
    <origin xyz="0.04 0 0.005" rpy="0 0.4 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="2" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="-0.5" offset="0.25"/></joint>
</robot>)";
  const HandModel hand = io::loadHand(write(urdf));
  ASSERT_EQ(hand.dofCount(), 1);
  ASSERT_EQ(hand.linkCount(), 3);
  const auto origin = [](Eigen::Vector3d xyz, Eigen::Vector3d rpy) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = 1000 * xyz;
    X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return X;
  };
  const auto turn = [](double q, Eigen::Vector3d axis) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
    return X;
  };
  // The DOF's range: j1 in [-1, 1.5] and j2 = 0.25 - q/2 in [0, 2], so q in [-1, 0.5].
  EXPECT_NEAR(hand.dofs[0].min, -1.0, 1e-12);
  EXPECT_NEAR(hand.dofs[0].max, 0.5, 1e-12);
  HandState state(hand);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 0.5);
  for (int i = 0; i < 20; ++i) {
    const double q = u(rng);
    setDofValues(hand, Eigen::VectorXd::Constant(1, q), state);
    const Eigen::Isometry3d A =
        origin({0.03, 0.01, -0.02}, {0.3, -0.2, 0.5}) * turn(q, Eigen::Vector3d(0, 1, 1));
    const Eigen::Isometry3d B =
        A * origin({0.04, 0, 0.005}, {0, 0.4, 0}) * turn(0.25 - 0.5 * q, Eigen::Vector3d::UnitX());
    // Points of each link's geometry in the URDF link frames, posed both ways.
    const Eigen::Vector3d a_point = A * Eigen::Vector3d(20, 0, 0);   // cylinder centre
    const Eigen::Vector3d b_point = B * Eigen::Vector3d(10, 10, 0);  // box centre
    EXPECT_TRUE(centreOf(hand, state, 1).isApprox(a_point, 1e-9)) << i;
    EXPECT_TRUE(centreOf(hand, state, 2).isApprox(b_point, 1e-9)) << i;
  }
}

TEST_F(Urdf, FixedLinksMergeAndPackagePathsResolve) {
  fs::create_directories(dir.path() / "pkgs/my_hand/meshes");
  std::ofstream(dir.path() / "pkgs/my_hand/meshes/tip.off")
      << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  std::string urdf = replaced(test::kParallelGripperUrdf, "</robot>", R"(
  <link name="tip"><collision><geometry><mesh filename="package://my_hand/meshes/tip.off" scale="0.01 0.01 0.01"/></geometry></collision></link>
  <joint name="tip_mount" type="fixed"><parent link="left_finger"/><child link="tip"/><origin xyz="0 0 0.09"/></joint>
</robot>)");
  const fs::path file = write(urdf);
  io::HandFileOptions options;
  options.package_paths = {dir.path() / "pkgs"};
  const HandModel hand = io::loadHand(file, {}, options);
  ASSERT_EQ(hand.linkCount(), 3);  // the tip is part of the left finger
  EXPECT_EQ(hand.links[1].mesh.triangleCount(), 12u + 4u);
  HandState state(hand);
  setDofValues(hand, Eigen::VectorXd::Zero(1), state);
  TriangleMesh posed = hand.links[1].mesh;
  transformMesh(posed, state.X_HL[1]);
  EXPECT_NEAR(boundingBox(posed).max.z(), 100.0, 1e-9);  // the tip reaches 90 + 10 mm

  // Without the folder, the package cannot be found and the error says where it looked.
  const std::string error = [&] {
    try {
      io::loadHand(file);
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(error.find("link 'tip'"), std::string::npos) << error;
  EXPECT_NE(error.find("my_hand"), std::string::npos) << error;
}

TEST_F(Urdf, BadFilesNameTheFileAndTheElement) {
  struct Case {
    std::string what, text, expected;
  } cases[] = {
      {"missing mesh",
       replaced(test::kParallelGripperUrdf,
                "<box size=\"0.01 0.03 0.08\"/></geometry></collision>\n  </link>\n  <link "
                "name=\"right_finger\">",
                "<mesh filename=\"nowhere.stl\"/></geometry></collision>\n  </link>\n  <link "
                "name=\"right_finger\">"),
       "link 'left_finger'"},
      {"NaN limit",
       replaced(test::kParallelGripperUrdf, "upper=\"0.05\" effort", "upper=\"nan\" effort"),
       "left"},
      {"floating joint",
       replaced(test::kParallelGripperUrdf, "type=\"prismatic\"", "type=\"floating\""),
       "joint 'left'"},
      {"mimic of nothing",
       replaced(test::kParallelGripperUrdf, "mimic joint=\"left\"", "mimic joint=\"thumb\""),
       "thumb"},
      {"two parents",
       replaced(test::kParallelGripperUrdf, "<child link=\"right_finger\"/>",
                "<child link=\"left_finger\"/>"),
       "already has a parent, through joint 'left'"},
      {"not XML", "<robot name=", "not well-formed XML (line 1)"},
      // fuzz_urdf, 10 s: urdfdom parsed this and leaked its whole model (a link with two
      // parents, in a tag it read leniently); now refused before urdfdom sees it.
      {"fuzz finding",
       std::string(
           "<robot name=\"finger\">\n"
           "  <link name=\"palm\"><collision><geometry><sphere "
           "r\272dius=\"0.02\"/></geometry></collision></link>\n"
           "  <link name=\"a\"><collision><origin xyz=\"0.02 0 0\"/><geometry><cylinder "
           "radius=\"0.005\" length=\"0.03\"/></geometry></collision></link>\n"
           "  <link name=\"b\"><collision><geometry><mesh filename=\"box.off\" scale=\"0.001 0.001 "
           "0.001\"/></geometry></collision></link>\n"
           "  <link name=\"tip\"><visual><geometry><box size=\"0.01 0.01 "
           "0.01\"/></geometry></visual></link>\n"
           "  <joint name=\"j1\" type=\"revolute\"><parent link=\"palm\"/><child link=\"a\"/>\n"
           "    <origin xyz=\"0.03 0.01 -0.02\" rpy=\"0.3 -0.2 0.5\"/><axis xyz=\"0 1 1\"/>\n"
           "    <limit lower=\"-1\" upper=\"1.5\" effort=\"1\" velocity=\"1\"/></joint>\n"
           "  <joint name=\"j2\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>\n"
           "    <origin xyz=\"0.04 0 0.005\"/><axis xyz=\"1 0 0\"/>\n"
           "    <mimic joint=\"j1\" multiplier=\"-0.5\" offset=\"0.25\"/></joint>\n"
           "  <joint name=\"t\" type=\"fixed\"><parent link=\"b\"/>< link=\"palm\"/><child "
           "link=\"a\"/>\n"
           "    .01\"/></joint>\n"
           "</robot>\n"
           "",
           979),
       "not well-formed XML (line 12)"},
      {"a loop",
       replaced(test::kParallelGripperUrdf, "</robot>",
                "<link name=\"x\"/><link name=\"y\"/>"
                "<joint name=\"xy\" type=\"fixed\"><parent link=\"x\"/><child link=\"y\"/></joint>"
                "<joint name=\"yx\" type=\"fixed\"><parent link=\"y\"/><child link=\"x\"/></joint>"
                "</robot>"),
       "loop"},
      {"no limit",
       replaced(test::kParallelGripperUrdf,
                "<limit lower=\"0\" upper=\"0.05\" effort=\"20\" velocity=\"0.1\"/>\n  </joint>\n  "
                "<joint name=\"right\"",
                "</joint>\n  <joint name=\"right\""),
       "Joint [left]"},
  };
  for (const Case& c : cases) {
    const std::string error = errorOf(c.text);
    EXPECT_NE(error.find("gripper.urdf"), std::string::npos) << c.what << ": " << error;
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.what << ": " << error;
  }
}

}  // namespace
}  // namespace evograsp
