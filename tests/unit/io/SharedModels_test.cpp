// Every GraspIt! model shipped beside the checkout loads with the counts GraspIt! reports.
#include <gtest/gtest.h>

#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "support/TestPaths.h"

namespace evograsp::io {
namespace {

using test::sharedModelsDir;

TEST(SharedModels, Barrett) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const HandModel hand = loadHand(sharedModelsDir() / "robots/Barrett/Barrett.xml");
  EXPECT_EQ(hand.name, "Barrett");
  EXPECT_EQ(hand.dofCount(), 4);
  EXPECT_EQ(hand.jointCount(), 8);
  EXPECT_EQ(hand.chains.size(), 3u);
  EXPECT_EQ(hand.linkCount(), 9);  // palm + 3 + 3 + 2
  EXPECT_EQ(hand.eigengrasps.count(), 2);
  EXPECT_EQ(hand.virtual_contacts.size(), 19u);
  EXPECT_EQ(hand.links[0].material.name, "plastic");
  for (int l = 1; l < hand.linkCount(); ++l) EXPECT_EQ(hand.links[l].material.name, "wood");
  EXPECT_EQ(hand.dofs[0].type, DofType::Rigid);
  EXPECT_EQ(hand.dofs[1].type, DofType::Breakaway);
  EXPECT_NEAR(hand.dofs[0].max, M_PI, 1e-12);
  EXPECT_NEAR(hand.dofs[1].max, 144.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(hand.dofs[1].breakaway_torque, 500.0);
  // The distal joint follows a third of the proximal DOF.
  EXPECT_NEAR(hand.joints[2].ratio, 0.333333333, 1e-12);
  EXPECT_NEAR(hand.joints[2].offset, 40.0 * M_PI / 180.0, 1e-12);
  // Eigengrasps normalised on load; origin from the file.
  EXPECT_NEAR(hand.eigengrasps.vectors(1, 1), 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(hand.eigengrasps.origin[0], 1.13, 1e-12);
  EXPECT_DOUBLE_EQ(hand.eigengrasps.amplitude_min[0], -4.0);
  EXPECT_TRUE(hand.X_HA.isApprox(Eigen::Isometry3d::Identity()));
  for (const Link& link : hand.links) EXPECT_FALSE(link.mesh.empty()) << link.name;
  // Tip contacts carry μ = 1 and 8 edges, pads μ = 0.2 and 20 edges (graspit-notes §4.3).
  EXPECT_DOUBLE_EQ(hand.virtual_contacts[12].mu, 1.0);
  EXPECT_EQ(hand.virtual_contacts[12].friction_edges.size(), 8u);
  EXPECT_EQ(hand.virtual_contacts[0].friction_edges.size(), 20u);
  EXPECT_EQ(hand.virtual_contacts[15].link, 0);  // palm
}

TEST(SharedModels, HumanHand20Dof) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const HandModel hand = loadHand(sharedModelsDir() / "robots/HumanHand/HumanHand20DOF.xml");
  EXPECT_EQ(hand.dofCount(), 20);
  EXPECT_EQ(hand.eigengrasps.count(), 6);
  EXPECT_EQ(hand.virtual_contacts.size(), 18u);
  EXPECT_EQ(hand.chains.size(), 5u);
  EXPECT_EQ(hand.linkCount(), 16);
  // Universal first links follow two joints.
  EXPECT_EQ(hand.links[1].last_joint, 1);
  EXPECT_EQ(hand.links[2].last_joint, 2);
  int rubber = 0;
  for (const Link& link : hand.links)
    if (link.material.name == "rubber") {
      ++rubber;
      EXPECT_TRUE(link.material.elastic()) << link.name;
    }
  EXPECT_EQ(rubber, 5);
  // Approach frame of graspit-notes §1.6: columns x=(1,0,0), y=(0,0,1), z=(0,−1,0).
  Eigen::Matrix3d expected;
  expected << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  EXPECT_TRUE(hand.X_HA.linear().isApprox(expected, 1e-12)) << hand.X_HA.linear();
  EXPECT_TRUE(hand.X_HA.translation().isApprox(Eigen::Vector3d(-130, -15, 0)));
  // Thumb base from a column-major rotationMatrix: the first triple is the x-axis image.
  const Eigen::Matrix3d R = hand.chains[4].X_HB.linear();
  EXPECT_NEAR(R(0, 0), -0.1486, 2e-3);
  EXPECT_NEAR(R(1, 0), -0.9003, 2e-3);
  EXPECT_NEAR(R(2, 0), 0.4089, 2e-3);
}

TEST(SharedModels, OtherHumanHandVariantsLoad) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  EXPECT_EQ(loadHand(sharedModelsDir() / "robots/HumanHand/HumanHand16DOF.xml").dofCount(), 16);
  EXPECT_NO_THROW(loadHand(sharedModelsDir() / "robots/HumanHand/HumanHandAltAxes.xml"));
}

struct ObjectCase {
  const char* file;
  std::size_t triangles;
  double max_radius;  // GraspIt!'s maxRadius (graspit-notes §2.1), mm
  const char* material;
};

TEST(SharedModels, Objects) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  // Triangle counts are what GraspIt! reports for the same files.
  const ObjectCase cases[] = {{"glass.xml", 3210, 113.96, "glass"},
                              {"mug.xml", 3450, 83.41, "glass"},
                              {"flask.xml", 2118, 138.48, "glass"},
                              {"cube.xml", 12, 43.30, "plastic"},
                              {"cylinder.xml", 0, 92.65, "rubber"}};
  for (const ObjectCase& c : cases) {
    const ObjectModel object = loadObject(sharedModelsDir() / "objects" / c.file);
    if (c.triangles) {
      EXPECT_EQ(object.mesh.triangleCount(), c.triangles) << c.file;
    }
    EXPECT_NEAR(object.max_radius, c.max_radius, 0.05) << c.file;
    EXPECT_EQ(object.material.name, c.material) << c.file;
    EXPECT_TRUE(object.cog.isZero()) << c.file;  // the files declare cog 0 0 0
  }
  const ObjectModel sphere = loadObject(sharedModelsDir() / "objects/sphere.xml");
  EXPECT_NEAR(sphere.max_radius, 8.0, 1e-3);
  EXPECT_TRUE(sphere.material.elastic());
}

TEST(SharedModels, BareInventorMeshLoadsAsObject) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const ObjectModel glass = loadObject(sharedModelsDir() / "objects/glass.iv");
  EXPECT_EQ(glass.mesh.triangleCount(), 3210u);
  EXPECT_EQ(glass.material.name, "wood");
  ObjectLoadOptions metres;
  metres.bare_mesh_scale = 0.001;
  const ObjectModel small = loadObject(sharedModelsDir() / "objects/glass.iv", metres);
  EXPECT_NEAR(small.max_radius, glass.max_radius * 0.001, 1e-9);
}

}  // namespace
}  // namespace evograsp::io
