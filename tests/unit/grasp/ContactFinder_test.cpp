// Contact finding on bodies built in the test, where the contact regions are known: a rounded
// body gives one contact per region however wide the region within the threshold is; a flat face
// on a flat face gives the corners of the patch.
#include "core/grasp/ContactFinder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/TestMeshes.h"

namespace evograsp {
namespace {

// A UV sphere of radius r about the origin, outward triangles.
TriangleMesh sphere(double r, int rings, int segments) {
  TriangleMesh m;
  m.vertices.emplace_back(0, 0, r);
  for (int i = 1; i < rings; ++i) {
    const double polar = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * M_PI * j / segments;
      m.vertices.emplace_back(r * std::sin(polar) * std::cos(a), r * std::sin(polar) * std::sin(a),
                              r * std::cos(polar));
    }
  }
  m.vertices.emplace_back(0, 0, -r);
  const int south = static_cast<int>(m.vertices.size()) - 1;
  const auto at = [&](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) {
    m.triangles.emplace_back(0, at(1, j), at(1, j + 1));
    for (int i = 1; i + 1 < rings; ++i) {
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
    m.triangles.emplace_back(south, at(rings - 1, j + 1), at(rings - 1, j));
  }
  return m;
}

// A slab whose top face z = 0 is a fine grid of triangles (so candidates come from many object
// faces), side `size`, 10 mm thick.
TriangleMesh gridSlab(double size, int cells) {
  TriangleMesh m = test::boxMesh(Eigen::Vector3d(-size / 2, -size / 2, -10),
                                 Eigen::Vector3d(size / 2, size / 2, -1e-3));
  const int base = static_cast<int>(m.vertices.size());
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j)
      m.vertices.emplace_back(-size / 2 + size * i / cells, -size / 2 + size * j / cells, 0);
  const auto at = [&](int i, int j) { return base + i * (cells + 1) + j; };
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// A hand that is only a palm with the given mesh, and no joints.
HandModel palmOnly(TriangleMesh mesh) {
  HandModel hand;
  hand.name = "palm-only";
  Link palm;
  palm.name = "palm";
  palm.mesh = std::move(mesh);
  palm.material.name = "rubber";
  hand.links.push_back(std::move(palm));
  return hand;
}

ObjectModel objectFrom(TriangleMesh mesh) {
  ObjectModel o;
  o.name = "slab";
  o.mesh = std::move(mesh);
  o.material.name = "wood";
  o.max_radius = maxRadius(o.mesh, o.cog);
  return o;
}

std::vector<GraspContact> contactsAt(const GraspProblem& p, double height,
                                     const ContactFinderOptions& options = {},
                                     double tilt_rad = 0) {
  Eigen::Isometry3d X_OH(Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d(1, 2, 0).normalized()));
  X_OH.translation() = Eigen::Vector3d(0.3, -0.2, height);
  return findContacts(p, X_OH, {Eigen::Isometry3d::Identity()}, options);
}

TEST(ContactFinder, ARoundedBodyTouchesInOneContactPerRegion) {
  // Radius 60 mm, 0.05 mm above the slab: everything within 0.2 mm of the slab lies in a disc
  // of radius √(2·60·0.15) ≈ 4.2 mm, wider than the 3 mm duplicate distance, so candidates more
  // than 3 mm apart touch. Only the lowest one is a contact.
  const GraspProblem p(palmOnly(sphere(60, 120, 240)), objectFrom(gridSlab(60, 60)));
  const auto contacts = contactsAt(p, 60.05);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].point_O.x(), 0.3, 1.2);
  EXPECT_NEAR(contacts[0].point_O.y(), -0.2, 1.2);
  EXPECT_NEAR(contacts[0].point_O.z(), 0.0, 1e-9);
  EXPECT_NEAR(contacts[0].normal_O.z(), -1.0, 1e-6);  // into the object
  // Keeping every candidate that no kept one is near (the reading this replaced) gives several.
  ContactFinderOptions greedy;
  greedy.equal_gap_mm = std::numeric_limits<double>::infinity();
  EXPECT_GT(contactsAt(p, 60.05, greedy).size(), 1u);
}

TEST(ContactFinder, AFlatFaceOnAFlatFaceGivesThePatchOutline) {
  // A 20 × 12 mm block resting 0.05 mm above the slab, tilted by 1e-5 rad so that its gaps
  // differ by up to 2e-4 mm: still one flat patch, represented by the outline of its 3 mm
  // samples, not by the single candidate that is closest.
  const GraspProblem p(
      palmOnly(test::boxMesh(Eigen::Vector3d(-10, -6, 0), Eigen::Vector3d(10, 6, 8))),
      objectFrom(gridSlab(60, 60)));
  const auto contacts = contactsAt(p, 0.05, {}, 1e-5);
  ASSERT_GE(contacts.size(), 4u);
  EXPECT_LE(contacts.size(), 12u);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const GraspContact& c : contacts) {
    const Eigen::Vector2d in_block(c.point_O.x() - 0.3, c.point_O.y() + 0.2);
    EXPECT_LE(in_block.cwiseAbs().x(), 10 + 1e-6);
    EXPECT_LE(in_block.cwiseAbs().y(), 6 + 1e-6);
    // On the outline: within a sample spacing of the block's edge.
    EXPECT_LT(std::min(10 - std::abs(in_block.x()), 6 - std::abs(in_block.y())), 3.0);
    EXPECT_NEAR(c.point_O.z(), 0.0, 1e-9);
    EXPECT_NEAR(c.normal_O.z(), -1.0, 1e-6);
    lo = lo.cwiseMin(in_block);
    hi = hi.cwiseMax(in_block);
  }
  // The outline spans the patch.
  EXPECT_GT(hi.x() - lo.x(), 14);
  EXPECT_GT(hi.y() - lo.y(), 6);
}

TEST(ContactFinder, NothingWithinTheThresholdGivesNoContact) {
  const GraspProblem p(palmOnly(sphere(60, 90, 180)), objectFrom(gridSlab(60, 60)));
  EXPECT_TRUE(contactsAt(p, 60.3).empty());
  EXPECT_FALSE(contactsAt(p, 60.15).empty());
}

TEST(ContactFinder, AnInsideOutObjectKeepsItsNormalsPointingIn) {
  // Touching (gap 0, where the normal is the object's face normal) and 0.05 mm above (the normal
  // joins the closest points): the same contacts on the slab and on its copy with every triangle
  // wound the other way, normals into the object both times.
  const TriangleMesh slab = gridSlab(60, 60);
  TriangleMesh inside_out = slab;
  for (Eigen::Vector3i& t : inside_out.triangles) std::swap(t[1], t[2]);
  const GraspProblem p(palmOnly(sphere(60, 120, 240)), objectFrom(slab));
  const GraspProblem q(palmOnly(sphere(60, 120, 240)), objectFrom(inside_out));
  EXPECT_FALSE(p.objectInverted());
  EXPECT_TRUE(q.objectInverted());
  for (const double height : {60.0, 60.05}) {
    const auto a = contactsAt(p, height);
    const auto b = contactsAt(q, height);
    ASSERT_FALSE(a.empty()) << height;
    ASSERT_EQ(a.size(), b.size()) << height;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(a[i].normal_O.z(), -1.0, 1e-6) << height;
      EXPECT_NEAR(b[i].normal_O.z(), -1.0, 1e-6) << height;
      EXPECT_NEAR((a[i].point_O - b[i].point_O).norm(), 0.0, 1e-9) << height;
    }
  }
}

}  // namespace
}  // namespace evograsp
