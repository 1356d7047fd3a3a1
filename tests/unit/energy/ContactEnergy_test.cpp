// The contact energy on analytic cases: a virtual contact above a large square plate.
#include "core/energy/ContactEnergy.h"

#include "core/Errors.h"

#include <gtest/gtest.h>

namespace evograsp {
namespace {

TriangleMesh plate(double half = 500.0) {
  TriangleMesh m;
  m.vertices = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

VirtualContact contactAt(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  VirtualContact c;
  c.link = 0;
  c.p_L = p;
  c.n_L = n.normalized();
  return c;
}

class PlateEnergy : public ::testing::Test {
 protected:
  MeshDistanceField field_{plate()};
  std::vector<Eigen::Isometry3d> links_{Eigen::Isometry3d::Identity()};
  double energy(const std::vector<VirtualContact>& c,
                const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity()) {
    return contactEnergy(c, X, links_, field_);
  }
};

TEST_F(PlateEnergy, FacingThePlateCostsOnlyTheDistance) {
  EXPECT_NEAR(energy({contactAt({3, 4, 12}, {0, 0, -1})}), 12.0, 1e-9);
}

TEST_F(PlateEnergy, FacingAwayAddsAHundred) {
  EXPECT_NEAR(energy({contactAt({0, 0, 7}, {0, 0, 1})}), 107.0, 1e-9);
}

TEST_F(PlateEnergy, SidewaysAddsFifty) {
  EXPECT_NEAR(energy({contactAt({0, 0, 7}, {1, 0, 0})}), 57.0, 1e-9);
}

TEST_F(PlateEnergy, OnTheSurfaceScoresFiftyAsInGraspIt) {
  EXPECT_NEAR(energy({contactAt({1, 2, 0}, {0, 0, -1})}), 50.0, 1e-9);
}

TEST_F(PlateEnergy, MeanOverContactsAndHandPose) {
  // 45° tilt: alignment cos 45°; the hand pose moves both contacts up by 10 mm.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation().z() = 10;
  const double e = energy({contactAt({0, 0, 0}, {0, 0, -1}), contactAt({5, 5, 5}, {1, 0, -1})}, X);
  const double expected = 0.5 * ((10 + 0) + (15 + 50 * (1 - std::sqrt(0.5))));
  EXPECT_NEAR(e, expected, 1e-9);
}

// A perfect 0 for a hand without contacts would end every search at once.
TEST_F(PlateEnergy, NoContactsAreAnError) {
  EXPECT_THROW(energy({}), InvalidArgument);
}

TEST(ContactTerm, MatchesTheFormula) {
  const ContactTerm t = contactTerm({0, 0, 2}, {0, 1, 0}, {0, 2, 0});
  EXPECT_NEAR(t.distance, std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(t.alignment, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(t.energy, std::sqrt(8.0) + 50 * (1 - std::sqrt(0.5)), 1e-12);
}

}  // namespace
}  // namespace evograsp
