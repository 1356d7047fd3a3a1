// Every kind of broken input gives a LoadError that names the file and the element at fault.
// The robot is a small two-finger gripper written here, in GraspIt! format.
#include <gtest/gtest.h>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"
#include "support/TempDir.h"

namespace evograsp::io {
namespace {

const char* kCubeOff =
    "OFF\n8 12 0\n"
    "0 0 0\n10 0 0\n10 10 0\n0 10 0\n0 0 10\n10 0 10\n10 10 10\n0 10 10\n"
    "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
    "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";

std::string body(const std::string& material, const std::string& mesh = "cube.off") {
  return "<root><material>" + material + "</material><mass>50</mass>"
         "<geometryFile type=\"off\">" + mesh + "</geometryFile></root>";
}

std::string joint(const std::string& theta) {
  return "<joint type=\"Revolute\"><theta>" + theta +
         "</theta><d>0</d><a>30</a><alpha>0</alpha><minValue>0</minValue>"
         "<maxValue>90</maxValue></joint>";
}

const char* kDof =
    "<dof type=\"r\"><defaultVelocity>1</defaultVelocity><maxEffort>1e9</maxEffort><Kp>1</Kp>"
    "<Kd>1</Kd><draggerScale>10</draggerScale></dof>";

struct GripperFiles {
  std::string dof_type = "r";
  std::string theta1 = "d0";
  std::string link_type = "Revolute";
  std::string palm_material = "plastic";
  std::string eigen_dimensions = "1";
  bool eigen = true;
};

// Writes robot.xml, iv/*.xml + cube.off, eigen/e.xml into `dir`; returns the robot file.
std::filesystem::path writeGripper(const test::TempDir& dir, const GripperFiles& f = {}) {
  std::string dof = kDof;
  dof.replace(dof.find("\"r\""), 3, "\"" + f.dof_type + "\"");
  const std::string robot =
      "<robot type=\"Hand\" DBName=\"Gripper\"><palm>palm.xml</palm>" + dof +
      "<chain><transform><translation>10 0 0</translation></transform>" + joint(f.theta1) +
      "<link dynamicJointType=\"" + f.link_type + "\">finger.xml</link></chain>"
      "<chain><transform><translation>-10 0 0</translation><rotation>180 z</rotation>"
      "</transform>" + joint("d0*1+10") +
      "<link dynamicJointType=\"Revolute\">finger.xml</link></chain>"
      "<approachDirection><referenceLocation>0 0 0</referenceLocation><direction>0 0 1"
      "</direction></approachDirection>" +
      (f.eigen ? "<eigenGrasps>eigen/e.xml</eigenGrasps>" : "") + "</robot>";
  dir.write("iv/cube.off", kCubeOff);
  dir.write("iv/palm.xml", body(f.palm_material));
  dir.write("iv/finger.xml", body("rubber"));
  dir.write("eigen/e.xml", "<EigenGrasps dimensions=\"" + f.eigen_dimensions +
                               "\"><EG><EigenValue value=\"1\"/><DimVals d0=\"2\"/></EG>"
                               "<ORIGIN><DimVals d0=\"0.5\"/></ORIGIN></EigenGrasps>");
  return dir.write("robot.xml", robot);
}

// Runs `load` and returns the LoadError it must throw.
template <typename F>
LoadError expectLoadError(F&& load) {
  try {
    load();
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "no LoadError thrown";
  return LoadError("", "", "");
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(BadInput, WellFormedGripperLoads) {
  // The baseline the other cases break: it must load, so each failure below is the one change.
  test::TempDir dir;
  const HandModel hand = loadHand(writeGripper(dir));
  EXPECT_EQ(hand.dofCount(), 1);
  EXPECT_EQ(hand.linkCount(), 3);
  EXPECT_EQ(hand.eigengrasps.count(), 1);
  EXPECT_DOUBLE_EQ(hand.eigengrasps.vectors(0, 0), 1.0);  // normalised from 2
  EXPECT_NEAR(hand.dofs[0].max, M_PI / 2, 1e-12);
  EXPECT_EQ(hand.links[1].material.name, "rubber");
}

TEST(BadInput, MissingFile) {
  test::TempDir dir;
  const auto e = expectLoadError([&] { loadHand(dir.path() / "nothing.xml"); });
  EXPECT_TRUE(contains(e.what(), "nothing.xml")) << e.what();
  EXPECT_TRUE(contains(e.what(), "not found")) << e.what();
}

TEST(BadInput, MissingMeshReferencedByBody) {
  test::TempDir dir;
  const auto robot = writeGripper(dir);
  std::filesystem::remove(dir.path() / "iv/cube.off");
  const auto e = expectLoadError([&] { loadHand(robot); });
  EXPECT_TRUE(contains(e.what(), "palm.xml")) << e.what();
  EXPECT_TRUE(contains(e.what(), "cube.off")) << e.what();
}

TEST(BadInput, MalformedXml) {
  test::TempDir dir;
  const auto file = dir.write("robot.xml", "<robot type=\"Hand\"><palm>palm.xml</palm>\n<dof>");
  const auto e = expectLoadError([&] { loadHand(file); });
  EXPECT_TRUE(contains(e.what(), "robot.xml")) << e.what();
  EXPECT_TRUE(contains(e.what(), "malformed XML")) << e.what();
}

TEST(BadInput, UnknownMaterial) {
  test::TempDir dir;
  GripperFiles f;
  f.palm_material = "unobtainium";
  const auto e = expectLoadError([&] { loadHand(writeGripper(dir, f)); });
  EXPECT_TRUE(contains(e.file(), "palm.xml")) << e.what();
  EXPECT_EQ(e.element(), "material");
  EXPECT_TRUE(contains(e.what(), "unobtainium")) << e.what();
}

TEST(BadInput, UnknownDofType) {
  test::TempDir dir;
  GripperFiles f;
  f.dof_type = "q";
  const auto e = expectLoadError([&] { loadHand(writeGripper(dir, f)); });
  EXPECT_EQ(e.element(), "dof");
  EXPECT_TRUE(contains(e.what(), "'q'")) << e.what();
}

TEST(BadInput, UnknownDynamicJointType) {
  test::TempDir dir;
  GripperFiles f;
  f.link_type = "Hinge";
  const auto e = expectLoadError([&] { loadHand(writeGripper(dir, f)); });
  EXPECT_EQ(e.element(), "link");
  EXPECT_TRUE(contains(e.what(), "Hinge")) << e.what();
}

TEST(BadInput, JointExpressionThatDoesNotParse) {
  test::TempDir dir;
  GripperFiles f;
  f.theta1 = "d0-5";
  const auto e = expectLoadError([&] { loadHand(writeGripper(dir, f)); });
  EXPECT_TRUE(contains(e.file(), "robot.xml"));
  EXPECT_EQ(e.element(), "theta");
  EXPECT_TRUE(contains(e.what(), "d0-5")) << e.what();
}

TEST(BadInput, JointExpressionNamingAMissingDof) {
  test::TempDir dir;
  GripperFiles f;
  f.theta1 = "d3";
  const auto e = expectLoadError([&] { loadHand(writeGripper(dir, f)); });
  EXPECT_EQ(e.element(), "theta");
  EXPECT_TRUE(contains(e.what(), "DOF 3")) << e.what();
}

TEST(BadInput, MeshWithNoTriangles) {
  test::TempDir dir;
  const auto mesh = dir.write("empty.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  const auto e = expectLoadError([&] { loadObject(mesh); });
  EXPECT_TRUE(contains(e.what(), "empty.off")) << e.what();
  EXPECT_TRUE(contains(e.what(), "triangle") || contains(e.what(), "faces")) << e.what();
}

TEST(BadInput, EigengraspDimensionDiffersFromDofCount) {
  test::TempDir dir;
  GripperFiles f;
  f.eigen_dimensions = "4";
  const auto e = expectLoadError([&] { loadHand(writeGripper(dir, f)); });
  EXPECT_TRUE(contains(e.file(), "e.xml")) << e.what();
  EXPECT_EQ(e.element(), "EigenGrasps");
  EXPECT_TRUE(contains(e.what(), "1 DOFs")) << e.what();
}

TEST(BadInput, UnknownBuiltInName) {
  test::TempDir dir;
  dir.write("hands/alpha/alpha.xml", "<robot/>");
  dir.write("objects/cup.xml", "<root/>");
  const ResourceLocator locator({dir.path()});
  const auto e = expectLoadError([&] { locator.hand("omega"); });
  EXPECT_TRUE(contains(e.what(), "omega")) << e.what();
  EXPECT_TRUE(contains(e.what(), "alpha")) << e.what();  // lists what is available
  const auto o = expectLoadError([&] { locator.object("plate"); });
  EXPECT_TRUE(contains(o.what(), "cup")) << o.what();
  EXPECT_EQ(locator.hand("alpha"), dir.path() / "hands/alpha/alpha.xml");
}

TEST(BadInput, WithoutEigengraspFileTheHandGetsTheIdentityBasis) {
  test::TempDir dir;
  GripperFiles f;
  f.eigen = false;
  const HandModel hand = loadHand(writeGripper(dir, f));
  EXPECT_EQ(hand.eigengrasps.count(), 1);
  EXPECT_NEAR(hand.eigengrasps.origin[0], M_PI / 4, 1e-12);
}

}  // namespace
}  // namespace evograsp::io
