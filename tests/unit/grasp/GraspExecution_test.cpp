// Approach and closing on objects built in the test, where the outcome is known.
#include "core/grasp/GraspExecution.h"

#include <gtest/gtest.h>

#include <set>

#include "core/Errors.h"
#include "core/grasp/ContactFinder.h"
#include "core/io/HandLoader.h"
#include "core/io/ResourceLocator.h"
#include "support/TestMeshes.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

// A closed cylinder along z, radius r, from z0 to z1, outward triangles.
TriangleMesh cylinder(double r, double z0, double z1, int segments = 96) {
  TriangleMesh m;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z0);
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z1);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, z0);
  m.vertices.emplace_back(0, 0, z1);
  for (int i = 0; i < segments; ++i) {
    const int a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * ((i + 1) % segments), b1 = b0 + 1;
    m.triangles.emplace_back(a0, b0, b1);
    m.triangles.emplace_back(a0, b1, a1);
    m.triangles.emplace_back(bottom, b0, a0);
    m.triangles.emplace_back(bottom + 1, a1, b1);
  }
  return m;
}

TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return test::boxMesh(lo, hi);
}

ObjectModel objectFrom(TriangleMesh mesh, const std::string& name) {
  ObjectModel o;
  o.name = name;
  o.mesh = std::move(mesh);
  o.material.name = "wood";
  o.cog = Eigen::Vector3d::Zero();
  o.max_radius = maxRadius(o.mesh, o.cog);
  return o;
}

HandModel barrett() {
  return io::loadHand(io::ResourceLocator({test::resourceDir()}).hand("barrett"));
}

// The hand's approach frame placed at `at`, approach axis along `dir` (object frame).
Eigen::Isometry3d aimed(const HandModel& hand, const Eigen::Vector3d& at,
                        const Eigen::Vector3d& dir) {
  Eigen::Isometry3d X_OA = Eigen::Isometry3d::Identity();
  X_OA.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir.normalized())
                      .toRotationMatrix();
  X_OA.translation() = at;
  return X_OA * hand.X_HA.inverse();
}

TEST(GraspExecution, BarrettClosingOnACylinderTouchesWithAllThreeFingers) {
  const GraspProblem p(barrett(), objectFrom(cylinder(30, -80, 80), "cylinder"));
  EvaluationScratch s(p);
  // Palm 45 mm from the cylinder's side, approaching along +y; the fingers' plane (the palm's
  // y axis) across the cylinder's axis, so they wrap around it.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 0, 1, 0, 0, 0, 1, 1, 0, 0;  // columns: palm x = +z, palm y = +x, palm z = +y
  X.translation() = Eigen::Vector3d(0, -75, 0);
  const Eigen::Vector4d open(0, 0.3, 0.3, 0.3);
  const ExecutedGrasp g = executeGrasp(p, X, open, GraspExecutionOptions{}, s);
  ASSERT_FALSE(g.pre_grasp_collides) << g.note;
  EXPECT_TRUE(g.approach_made_contact);
  const auto contacts = findContacts(p, g.X_OH, g.X_HL, ContactFinderOptions{});
  std::set<int> chains;
  for (const GraspContact& c : contacts) {
    if (c.link > 0) chains.insert(p.hand().links[static_cast<std::size_t>(c.link)].chain);
    EXPECT_NEAR(c.normal_O.norm(), 1.0, 1e-9);
    // Normals point into the cylinder: towards its axis.
    const Eigen::Vector2d radial(c.point_O.x(), c.point_O.y());
    EXPECT_LT(Eigen::Vector2d(c.normal_O.x(), c.normal_O.y()).dot(radial), 0.0);
    EXPECT_NEAR(radial.norm(), 30.0, 0.5);  // on the surface
  }
  EXPECT_EQ(chains.size(), 3u) << contacts.size() << " contacts";
  // The spread has no closing velocity: it neither moves nor is reported as moved.
  EXPECT_EQ(g.dofs[0], open[0]);
  // The final posture is legal: the hand touches, it does not interpenetrate.
  EXPECT_TRUE(p.collision().legal(g.X_OH, g.X_HL, p.distanceField(), s.collision));
}

TEST(GraspExecution, CollidingPreGraspIsReportedAndNotMoved) {
  const GraspProblem p(barrett(), objectFrom(cylinder(30, -80, 80), "cylinder"));
  EvaluationScratch s(p);
  const Eigen::Isometry3d X = aimed(p.hand(), {0, -10, 0}, {0, 1, 0});  // palm inside the wall
  const ExecutedGrasp g =
      executeGrasp(p, X, Eigen::Vector4d(0, 0.3, 0.3, 0.3), GraspExecutionOptions{}, s);
  EXPECT_TRUE(g.pre_grasp_collides);
  EXPECT_FALSE(g.note.empty());
  EXPECT_TRUE(g.X_OH.isApprox(X));
  EXPECT_TRUE(g.dofs.isApprox(Eigen::Vector4d(0, 0.3, 0.3, 0.3)));
}

TEST(GraspExecution, NothingWithinReachMeansBackToTheStart) {
  const GraspProblem p(barrett(), objectFrom(cylinder(30, -80, 80), "cylinder"));
  EvaluationScratch s(p);
  const Eigen::Isometry3d X = aimed(p.hand(), {0, -200, 0}, {0, 1, 0});  // 170 mm away
  GraspExecutionOptions o;
  o.close = false;
  const ExecutedGrasp g = executeGrasp(p, X, Eigen::Vector4d(0, 0.3, 0.3, 0.3), o, s);
  EXPECT_FALSE(g.approach_made_contact);
  EXPECT_TRUE(g.X_OH.isApprox(X));
}

TEST(GraspExecution, ApproachDoesNotTunnelThroughATwoMillimetreWall) {
  // A 2 mm plate 30 mm in front of the palm, then free space: the hand must stop at the plate.
  const GraspProblem p(barrett(), objectFrom(box({-100, -1, -100}, {100, 1, 100}), "plate"));
  EvaluationScratch s(p);
  const Eigen::Isometry3d X = aimed(p.hand(), {0, -40, 0}, {0, 1, 0});
  GraspExecutionOptions o;
  o.close = false;
  const ExecutedGrasp g = executeGrasp(p, X, Eigen::Vector4d(0, 0, 0, 0), o, s);
  ASSERT_FALSE(g.pre_grasp_collides);
  EXPECT_TRUE(g.approach_made_contact);
  EXPECT_LT(g.approach_mm, 40.0);
  // Stopped before the plate with the closest pair within the 0.1 mm gap (plus the distance
  // the approach direction makes with the plate normal: it is perpendicular here).
  EXPECT_TRUE(p.collision().legal(g.X_OH, g.X_HL, p.distanceField(), s.collision));
  Eigen::Isometry3d pushed = g.X_OH;
  pushed.translation() += g.X_OH.linear() * p.hand().approachDirection() * 0.15;
  EXPECT_FALSE(p.collision().legal(pushed, g.X_HL, p.distanceField(), s.collision));
}

TEST(GraspExecution, FingersDoNotTunnelThroughATwoMillimetreWallWhileClosing) {
  // Palm clear of a thin wall that the closing fingers sweep through: they must stop on it.
  const GraspProblem p(barrett(), objectFrom(box({-300, -300, 90}, {300, 300, 92}), "lid"));
  EvaluationScratch s(p);
  GraspExecutionOptions o;
  o.approach = false;
  const ExecutedGrasp g =
      executeGrasp(p, Eigen::Isometry3d::Identity(), Eigen::Vector4d(0, 0, 0, 0), o, s);
  ASSERT_FALSE(g.pre_grasp_collides);
  EXPECT_TRUE(p.collision().legal(g.X_OH, g.X_HL, p.distanceField(), s.collision));
  EXPECT_FALSE(g.stopped_links.empty());
  for (int l = 1; l < p.hand().linkCount(); ++l)
    for (const Eigen::Vector3d& v : p.hand().links[static_cast<std::size_t>(l)].mesh.vertices)
      ASSERT_LT((g.X_HL[static_cast<std::size_t>(l)] * v).z(), 92.0)
          << "link " << l << " went through";
}

TEST(GraspExecution, BreakawayKeepsTheDistalJointClosing) {
  // A post that blocks finger 1's proximal link: its distal joint must keep closing.
  HandModel hand = barrett();
  const GraspProblem p(std::move(hand), objectFrom(box({15, 60, 20}, {35, 75, 80}), "post"));
  EvaluationScratch s(p);
  GraspExecutionOptions o;
  o.approach = false;
  const ExecutedGrasp g =
      executeGrasp(p, Eigen::Isometry3d::Identity(), Eigen::Vector4d(0, 0, 0, 0), o, s);
  ASSERT_FALSE(g.pre_grasp_collides);
  const Chain& chain0 = p.hand().chains[0];
  const int proximal = chain0.first_joint + 1, distal = chain0.first_joint + 2;
  const double ratio = p.hand().joints[static_cast<std::size_t>(distal)].ratio;
  // Frozen proximal joint below the DOF; the distal joint followed the DOF further.
  EXPECT_LT(g.joint_values[proximal], g.dofs[1] - 0.05);
  EXPECT_NEAR(g.joint_values[distal], ratio * g.dofs[1], 1e-9);
  // So the closed grasp is its joint values: at them the blocked finger touches the post and is
  // legal; rebuilt from its DOFs alone, the frozen proximal link would swing on into the post.
  EXPECT_TRUE(evaluateJoints(p, g.X_OH, g.dofs, g.joint_values, s).legal);
  EXPECT_FALSE(evaluatePose(p, g.X_OH, g.dofs, s).legal);
  EXPECT_THROW(evaluateJoints(p, g.X_OH, g.dofs, g.dofs, s), InvalidArgument);
}

}  // namespace
}  // namespace evograsp
