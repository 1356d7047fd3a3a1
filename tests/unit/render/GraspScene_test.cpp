// GraspScene: what each layer holds and where it puts it, read back from the Coin graph.
#include "render/GraspScene.h"

#include <gtest/gtest.h>

#include <Inventor/SbBox3f.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoSeparator.h>

#include "core/Errors.h"
#include "core/kinematics/HandState.h"

namespace evograsp {
namespace {

using render::GraspScene;

// An axis-aligned box [lo, hi] as a closed triangle mesh.
TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) m.triangles.emplace_back(f[0], f[1], f[2]);
  return m;
}

// A palm and one finger on a revolute joint: enough hand for every layer.
HandModel tinyHand() {
  HandModel hand;
  hand.name = "tiny";
  Link palm;
  palm.name = "palm";
  palm.mesh = box({-20, -20, -10}, {20, 20, 0});
  palm.material.name = "plastic";
  Link finger;
  finger.name = "chain0_link0";
  finger.chain = 0;
  finger.last_joint = 0;
  finger.mesh = box({0, -5, -5}, {40, 5, 5});
  finger.material.name = "rubber";
  hand.links = {palm, finger};
  Chain chain;
  chain.X_HB.translation() = Eigen::Vector3d(20, 0, 0);
  chain.joint_count = 1;
  chain.links = {1};
  hand.chains = {chain};
  Joint joint;
  joint.min = -1.0;
  joint.max = 1.0;
  hand.joints = {joint};
  Dof dof;
  dof.min = -1.0;
  dof.max = 1.0;
  dof.joints = {0};
  hand.dofs = {dof};
  VirtualContact contact;
  contact.link = 1;
  contact.p_L = Eigen::Vector3d(30, 0, 5);
  hand.virtual_contacts = {contact};
  return hand;
}

ObjectModel cube() {
  ObjectModel object;
  object.name = "cube";
  object.mesh = box({-25, -25, -25}, {25, 25, 25});
  object.material.name = "glass";
  return object;
}

SoNode* layer(const GraspScene& scene, const char* name) {
  SoSearchAction search;
  search.setName(name);
  search.setSearchingAll(TRUE);
  search.apply(scene.root());
  return search.getPath() ? search.getPath()->getTail() : nullptr;
}

SbBox3f bounds(const GraspScene& scene, const char* name) {
  SoGetBoundingBoxAction action{SbViewportRegion(100, 100)};
  action.apply(layer(scene, name));
  return action.getBoundingBox();
}

std::vector<SbColor> diffuseColours(const GraspScene& scene, const char* name) {
  SoSearchAction search;
  search.setType(SoMaterial::getClassTypeId());
  search.setInterest(SoSearchAction::ALL);
  search.setSearchingAll(TRUE);
  search.apply(layer(scene, name));
  std::vector<SbColor> colours;
  const SoPathList& paths = search.getPaths();
  for (int i = 0; i < paths.getLength(); ++i)
    colours.push_back(static_cast<SoMaterial*>(paths[i]->getTail())->diffuseColor[0]);
  return colours;
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

void expectNear(const SbVec3f& actual, const Eigen::Vector3d& expected, double tolerance) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], tolerance) << "axis " << k;
}

TEST(GraspScene, BuildsOneTransformPerLinkAndTheLayersStartEmpty) {
  const GraspScene scene(tinyHand(), cube());
  EXPECT_EQ(scene.linkCount(), 2);
  EXPECT_EQ(scene.arrowCount(), 0);
  EXPECT_EQ(scene.contactMarkerCount(), 0);
  EXPECT_EQ(scene.virtualContactCount(), 0);
  EXPECT_FALSE(scene.handColliding());
  EXPECT_EQ(scene.label(), "");
  ASSERT_NE(layer(scene, "object"), nullptr);
  // The object is drawn where its mesh is: the object frame is the world.
  const SbBox3f object = bounds(scene, "object");
  expectNear(object.getMin(), {-25, -25, -25}, 1e-4);
  expectNear(object.getMax(), {25, 25, 25}, 1e-4);
}

TEST(GraspScene, PopulationOfTenWithTwoElitistsHasTwoRedArrows) {
  GraspScene scene(tinyHand(), cube());
  std::vector<Eigen::Isometry3d> frames;
  for (int i = 0; i < 10; ++i) frames.push_back(at(10.0 * i, 0, 100));
  scene.setPopulation(frames, {8, 9});
  EXPECT_EQ(scene.arrowCount(), 10);
  EXPECT_EQ(scene.redArrowCount(), 2);
  // Duplicates and indices outside the population do not paint anything extra.
  scene.setPopulation(frames, {3, 3, 42, -1});
  EXPECT_EQ(scene.arrowCount(), 10);
  EXPECT_EQ(scene.redArrowCount(), 1);
  scene.setPopulationVisible(false);
  EXPECT_FALSE(scene.populationVisible());
  EXPECT_EQ(scene.arrowCount(), 10);  // hidden, not dropped
  scene.clearPopulation();
  EXPECT_EQ(scene.arrowCount(), 0);
  EXPECT_EQ(scene.redArrowCount(), 0);
}

TEST(GraspScene, AnArrowStartsAtTheFrameOriginAndPointsAlongItsZ) {
  GraspScene scene(tinyHand(), cube());
  // Approach frame at (100, 0, 0) whose z is the world -x: the arrow lies on [40, 100] in x.
  Eigen::Isometry3d X = at(100, 0, 0);
  X.linear() = Eigen::AngleAxisd(-EIGEN_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.setPopulation({X}, {});
  const SbBox3f arrow = bounds(scene, "population");
  EXPECT_NEAR(arrow.getMax()[0], 100.0, 1e-3);
  EXPECT_NEAR(arrow.getMin()[0], 40.0, 1e-3);
  EXPECT_LT(arrow.getMax()[1] - arrow.getMin()[1], 10.0);  // thin
}

TEST(GraspScene, PopulationFromASnapshotFollowsTheSearchSpace) {
  const HandModel hand = tinyHand();
  GraspScene scene(hand, cube());
  const SearchSpace space = SearchSpace::forHand(hand);
  PlanSnapshot snapshot;
  snapshot.dimension = space.size();
  for (int individual = 0; individual < 4; ++individual) {
    std::vector<double> state(static_cast<std::size_t>(space.size()), 0.0);
    state[SearchSpace::kTx] = 50.0 * individual;
    snapshot.population.insert(snapshot.population.end(), state.begin(), state.end());
  }
  snapshot.elitists = {2, 3};
  scene.setPopulation(space, snapshot);
  EXPECT_EQ(scene.arrowCount(), 4);
  EXPECT_EQ(scene.redArrowCount(), 2);
  snapshot.dimension = space.size() + 1;
  EXPECT_THROW(scene.setPopulation(space, snapshot), InvalidArgument);
}

TEST(GraspScene, FinalGraspsAreLabelledGhostHands) {
  const HandModel hand = tinyHand();
  GraspScene scene(hand, cube());
  HandState state(hand);
  setDofValues(hand, Eigen::VectorXd::Constant(1, 0.3), state);
  render::GhostGrasp closed;
  closed.X_OH = at(0, 0, 50);
  closed.X_HL = state.X_HL;
  closed.label = "ε 0.203  ν 0.189";
  closed.force_closure = true;
  render::GhostGrasp open = closed;
  open.label = "no force closure";
  open.force_closure = false;
  scene.setFinalGrasps({closed, open});
  EXPECT_EQ(scene.finalGraspCount(), 2);
  EXPECT_EQ(scene.finalGraspLabels(), (std::vector<std::string>{closed.label, open.label}));
  // Each ghost is the hand, where its grasp put it.
  const SbBox3f ghosts = bounds(scene, "final_grasps");
  EXPECT_GT(ghosts.getMax()[2], 49.0);
  scene.setFinalGrasps({closed});
  EXPECT_EQ(scene.finalGraspCount(), 1);
  closed.X_HL.pop_back();
  EXPECT_THROW(scene.setFinalGrasps({closed}), InvalidArgument);
  scene.clearFinalGrasps();
  EXPECT_EQ(scene.finalGraspCount(), 0);
}

TEST(GraspScene, ContactsGetMarkersAndFrictionConesOpeningOutOfTheObject) {
  GraspScene scene(tinyHand(), cube());
  GraspContact top;
  top.point_O = Eigen::Vector3d(0, 0, 25);
  top.normal_O = Eigen::Vector3d(0, 0, -1);  // into the cube
  top.mu = 0.5;
  GraspContact side = top;
  side.point_O = Eigen::Vector3d(25, 0, 0);
  side.normal_O = Eigen::Vector3d(-1, 0, 0);
  scene.setContacts({top});
  EXPECT_EQ(scene.contactMarkerCount(), 1);
  EXPECT_EQ(scene.frictionConeCount(), 1);
  // Apex at the contact, 15 mm tall outward, base radius 15·μ.
  const SbBox3f cone = bounds(scene, "friction_cones");
  EXPECT_NEAR(cone.getMin()[2], 25.0, 1e-3);
  EXPECT_NEAR(cone.getMax()[2], 40.0, 1e-3);
  EXPECT_NEAR(cone.getMax()[0], 7.5, 0.05);
  const SbBox3f marker = bounds(scene, "contact_markers");
  expectNear(marker.getCenter(), {0, 0, 25}, 1e-3);

  scene.setContacts({top, side, top});
  EXPECT_EQ(scene.contactMarkerCount(), 3);
  scene.setFrictionConesVisible(false);
  EXPECT_FALSE(scene.frictionConesVisible());
  EXPECT_EQ(scene.contactMarkerCount(), 3);
  scene.clearContacts();
  EXPECT_EQ(scene.contactMarkerCount(), 0);
  EXPECT_EQ(scene.frictionConeCount(), 0);
}

TEST(GraspScene, CollidingHandTurnsRedAndBack) {
  GraspScene scene(tinyHand(), cube());
  const auto before = diffuseColours(scene, "hand");
  ASSERT_EQ(before.size(), 2u);
  scene.setHandColliding(true);
  EXPECT_TRUE(scene.handColliding());
  for (const SbColor& c : diffuseColours(scene, "hand")) {
    EXPECT_GT(c[0], 0.8f);
    EXPECT_LT(c[1], 0.2f);
    EXPECT_LT(c[2], 0.2f);
  }
  scene.setHandColliding(false);
  EXPECT_FALSE(scene.handColliding());
  EXPECT_EQ(diffuseColours(scene, "hand"), before);
  // The material colours follow the material names.
  EXPECT_NEAR(before[1][0], render::materialLook("rubber").diffuse.x(), 1e-6);
}

TEST(GraspScene, SetHandPlacesThePalmAndTheLinks) {
  const HandModel hand = tinyHand();
  GraspScene scene(hand, cube());
  HandState state(hand);
  setDofValues(hand, Eigen::VectorXd::Constant(1, 0.0), state);
  scene.setHand(at(0, 0, 300), state.X_HL);
  const SbBox3f placed = bounds(scene, "hand");
  // Palm [-20, 20] plus the finger reaching to x = 20 + 40, lifted by 300 mm.
  expectNear(placed.getMin(), {-20, -20, 290}, 1e-3);
  expectNear(placed.getMax(), {60, 20, 305}, 1e-3);
  EXPECT_THROW(scene.setHand(Eigen::Isometry3d::Identity(), {Eigen::Isometry3d::Identity()}),
               InvalidArgument);
}

TEST(GraspScene, VirtualContactsComeFromTheHandOrFromTheCaller) {
  const HandModel hand = tinyHand();
  GraspScene scene(hand, cube());
  HandState state(hand);
  setDofValues(hand, Eigen::VectorXd::Constant(1, 0.0), state);
  scene.setVirtualContactsFromHand(at(0, 0, 100), state.X_HL);
  EXPECT_EQ(scene.virtualContactCount(), 1);
  const SbBox3f marker = bounds(scene, "virtual_contacts");
  // Link frame at x = 20; contact 30 mm out and 5 mm up, stick along the default +z normal.
  EXPECT_NEAR(marker.getCenter()[0], 50.0, 0.1);
  EXPECT_GT(marker.getMax()[2], 105.0 + 7.0);

  scene.setVirtualContacts({{0, 0, 0}, {1, 0, 0}}, {{0, 0, 1}, {0, 1, 0}});
  EXPECT_EQ(scene.virtualContactCount(), 2);
  scene.setVirtualContactsVisible(false);
  EXPECT_FALSE(scene.virtualContactsVisible());
  EXPECT_THROW(scene.setVirtualContacts({{0, 0, 0}}, {}), InvalidArgument);
}

TEST(GraspScene, LabelKeepsItsLinesAndHidesWhenEmpty) {
  GraspScene scene(tinyHand(), cube());
  scene.setLabel("ε 0.21\nν 0.034");
  EXPECT_EQ(scene.label(), "ε 0.21\nν 0.034");
  scene.setLabel("");
  EXPECT_EQ(scene.label(), "");
}

TEST(GraspScene, OnlyGlassIsTranslucent) {
  for (const char* name : {"wood", "plastic", "rubber", "metal", "stone", "unobtainium"})
    EXPECT_EQ(render::materialLook(name).transparency, 0.0f) << name;
  EXPECT_GT(render::materialLook("glass").transparency, 0.3f);
  EXPECT_NE(render::materialLook("wood").diffuse, render::materialLook("stone").diffuse);
}

}  // namespace
}  // namespace evograsp
