// The motion bound behind the self-collision cells: no vertex of a link (hence, the motion being
// rigid and the displacement convex in the point, no point of it) moves farther than the bound
// while the DOFs range over a box, whatever the hand.
#include "core/collision/LinkMotionBound.h"

#include <gtest/gtest.h>

#include <random>

#include "core/io/HandLoader.h"
#include "core/io/ResourceLocator.h"
#include "support/TestMeshes.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Sphere> linkSpheres(const HandModel& hand) {
  std::vector<Sphere> spheres;
  for (const Link& link : hand.links) spheres.push_back(boundingSphere(link.mesh));
  return spheres;
}

// Random DOF boxes (full range, thin, single values), a reference posture in each and postures
// at its corners and inside; returns the largest measured displacement over bound (-1 after a
// failure).
double checkBounds(const HandModel& hand, std::uint64_t seed, int boxes) {
  const std::vector<Sphere> spheres = linkSpheres(hand);
  const int D = hand.dofCount();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  HandState reference(hand), moved(hand);
  Eigen::VectorXd lo(D), hi(D), q(D), qbar(D);
  std::vector<double> bound;
  double tightest = 0.0;
  for (int box = 0; box < boxes; ++box) {
    for (int d = 0; d < D; ++d) {
      const Dof& dof = hand.dofs[static_cast<std::size_t>(d)];
      const double x = dof.min + unit(rng) * (dof.max - dof.min);
      const double y = box % 4 == 0   ? x
                       : box % 4 == 1 ? x + 0.01 * unit(rng)
                       : box % 4 == 2 ? dof.min + unit(rng) * (dof.max - dof.min)
                                      : (unit(rng) < 0.5 ? dof.min : dof.max);
      lo[d] = std::min(x, y);
      hi[d] = std::max(x, y);
      qbar[d] = lo[d] + unit(rng) * (hi[d] - lo[d]);
    }
    setDofValues(hand, qbar, reference);
    linkMotionBounds(hand, reference, spheres, lo, hi, bound);
    if (bound.size() != hand.links.size()) {
      ADD_FAILURE() << "one bound per link expected";
      return -1.0;
    }
    EXPECT_EQ(bound[0], 0.0);  // the palm is the frame
    const int corners = D <= 6 ? 1 << D : 64;
    for (int sample = 0; sample < corners + 40; ++sample) {
      for (int d = 0; d < D; ++d)
        q[d] = sample < corners ? (((sample >> (d % 6)) & 1) ? hi[d] : lo[d])
                                : lo[d] + unit(rng) * (hi[d] - lo[d]);
      setDofValues(hand, q, moved);
      for (std::size_t l = 0; l < hand.links.size(); ++l) {
        double worst = 0.0;
        for (const Eigen::Vector3d& v : hand.links[l].mesh.vertices)
          worst = std::max(worst, (moved.X_HL[l] * v - reference.X_HL[l] * v).norm());
        if (worst > bound[l] + 1e-9) {
          ADD_FAILURE() << hand.name << ": link " << l << " moved " << worst << " mm, bound "
                        << bound[l] << ", box " << box << ", sample " << sample;
          return -1.0;
        }
        if (bound[l] > 1e-6) tightest = std::max(tightest, worst / bound[l]);
      }
    }
  }
  return tightest;
}

TEST(LinkMotionBound, HoldsForTheBuiltInBarrett) {
  const HandModel hand = io::loadHand(io::ResourceLocator({test::resourceDir()}).hand("barrett"));
  // Not loose by orders of magnitude either: some motion comes close to the bound.
  EXPECT_GT(checkBounds(hand, 1, 400), 0.4);
}

TEST(LinkMotionBound, HoldsForGraspItHands) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const auto models = test::sharedModelsDir();
  EXPECT_GT(checkBounds(io::loadHand(models / "robots/Barrett/Barrett.xml"), 2, 300), 0.4);
  EXPECT_GT(checkBounds(io::loadHand(models / "robots/HumanHand/HumanHand20DOF.xml"), 3, 100), 0.2);
}

// A chain with offsets, twisted axes, a coupled joint and a prismatic joint between revolute
// ones, which no GraspIt! hand above has.
HandModel prismaticHand() {
  HandModel hand;
  hand.name = "prismatic";
  auto addLink = [&](int chain, int index, int last_joint, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
    Link link;
    link.name = "link";
    link.chain = chain;
    link.index = index;
    link.last_joint = last_joint;
    link.mesh = test::boxMesh(lo, hi);
    hand.links.push_back(link);
  };
  addLink(-1, 0, -1, {-30, -30, -10}, {30, 30, 0});
  Chain chain;
  chain.X_HB.translation() = Eigen::Vector3d(20, 0, 5);
  chain.X_HB.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  chain.first_joint = 0;
  chain.joint_count = 3;
  Joint j0;  // revolute, DOF 0
  j0.dof = 0;
  j0.a = 30;
  j0.d = 4;
  j0.alpha = kPi / 2;
  Joint j1;  // prismatic, DOF 1
  j1.type = JointType::Prismatic;
  j1.dof = 1;
  j1.theta = 0.3;
  j1.a = 10;
  j1.alpha = -0.7;
  Joint j2;  // revolute, DOF 0 again at half the rate, backwards
  j2.dof = 0;
  j2.ratio = -0.5;
  j2.a = 25;
  j2.offset = 0.2;
  hand.joints = {j0, j1, j2};
  addLink(0, 0, 0, {-30, -5, -5}, {0, 5, 5});
  addLink(0, 1, 2, {-25, -4, -4}, {5, 4, 4});
  chain.links = {1, 2};
  hand.chains = {chain};
  Dof spin, slide;
  spin.min = -1.0;
  spin.max = 2.0;
  spin.joints = {0, 2};
  slide.min = 0.0;
  slide.max = 40.0;  // mm
  slide.joints = {1};
  hand.dofs = {spin, slide};
  return hand;
}

TEST(LinkMotionBound, HoldsForPrismaticAndCoupledJoints) {
  EXPECT_GT(checkBounds(prismaticHand(), 4, 2000), 0.4);
}

}  // namespace
}  // namespace evograsp
