// The project's own hands and objects, by short name: counts, materials, closed meshes, and
// virtual contacts that sit on their links' surfaces.
#include <gtest/gtest.h>

#include <set>

#include "core/geometry/ClosestPoint.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"
#include "support/TestPaths.h"

namespace evograsp::io {
namespace {

ResourceLocator locator() {
  return ResourceLocator({test::resourceDir()});
}

void expectContactsOnSurface(const HandModel& hand) {
  for (std::size_t i = 0; i < hand.virtual_contacts.size(); ++i) {
    const VirtualContact& vc = hand.virtual_contacts[i];
    const auto closest = closestPointBruteForce(hand.links[vc.link].mesh, vc.p_L);
    EXPECT_LT(closest.distance, 0.5) << hand.name << " contact " << i;
    EXPECT_NEAR(vc.n_L.norm(), 1.0, 1e-9);
  }
}

TEST(BuiltinResources, NamesAreListed) {
  const auto l = locator();
  EXPECT_EQ(l.handNames(), (std::vector<std::string>{"barrett", "human"}));
  EXPECT_EQ(l.objectNames(), (std::vector<std::string>{"bottle", "box", "glass", "mug",
                                                       "spray_bottle", "tapered_box"}));
}

TEST(BuiltinResources, Barrett) {
  const HandModel hand = loadHand(locator().hand("barrett"));
  EXPECT_EQ(hand.dofCount(), 4);
  EXPECT_EQ(hand.eigengrasps.count(), 2);
  EXPECT_EQ(hand.linkCount(), 9);
  EXPECT_GE(hand.virtual_contacts.size(), 12u);
  EXPECT_EQ(hand.links[0].material.name, "plastic");
  for (int l = 1; l < hand.linkCount(); ++l) EXPECT_EQ(hand.links[l].material.name, "wood");
  EXPECT_EQ(hand.dofs[1].type, DofType::Breakaway);
  EXPECT_TRUE(hand.warnings.empty());
  // Contacts on the palm and on every finger's distal link, for power grasps.
  bool palm = false;
  std::set<int> fingers;
  for (const auto& vc : hand.virtual_contacts) {
    palm |= vc.link == 0;
    if (vc.link > 0) fingers.insert(hand.links[vc.link].chain);
  }
  EXPECT_TRUE(palm);
  EXPECT_EQ(fingers.size(), 3u);
  expectContactsOnSurface(hand);
  for (const Link& link : hand.links) {
    const auto report = checkTopology(link.mesh);
    EXPECT_TRUE(report.watertight()) << link.name << ": " << report.open_edges << " open edges";
    EXPECT_GT(signedVolume(link.mesh), 0) << link.name;
  }
}

TEST(BuiltinResources, Human) {
  const HandModel hand = loadHand(locator().hand("human"));
  EXPECT_EQ(hand.dofCount(), 20);
  EXPECT_EQ(hand.eigengrasps.count(), 6);
  EXPECT_EQ(hand.chains.size(), 5u);
  EXPECT_GE(hand.virtual_contacts.size(), 15u);
  int rubber = 0;
  for (const Link& link : hand.links) {
    if (link.material.name == "rubber") {
      ++rubber;
      EXPECT_TRUE(link.material.elastic());
      EXPECT_EQ(link.index, 2) << "rubber belongs on fingertips: " << link.name;
    } else {
      EXPECT_EQ(link.material.name, "plastic") << link.name;
    }
    EXPECT_TRUE(checkTopology(link.mesh).watertight()) << link.name;
  }
  EXPECT_EQ(rubber, 5);
  expectContactsOnSurface(hand);
}

TEST(BuiltinResources, ObjectsAreClosedWoodInRealisticSizes) {
  struct Case {
    const char* name;
    double min_height, max_height;  // mm, along +z
  } cases[] = {
      {"glass", 90, 160}, {"bottle", 200, 330}, {"mug", 80, 120}, {"spray_bottle", 200, 330}};
  for (const Case& c : cases) {
    const ObjectModel object = loadObject(locator().object(c.name));
    EXPECT_EQ(object.material.name, "wood") << c.name;
    const Aabb box = boundingBox(object.mesh);
    EXPECT_GT(box.size().z(), c.min_height) << c.name;
    EXPECT_LT(box.size().z(), c.max_height) << c.name;
    EXPECT_LT(box.size().y(), 0.9 * box.size().z()) << c.name;  // upright, round
    const auto report = checkTopology(object.mesh);
    EXPECT_TRUE(report.watertight()) << c.name << ": " << report.open_edges << " open, "
                                     << report.non_manifold_edges << " non-manifold edges";
    EXPECT_EQ(report.degenerate_triangles, 0u) << c.name;
    EXPECT_GT(signedVolume(object.mesh), 0) << c.name << " is inside out";
    std::cout << c.name << ": " << object.mesh.triangleCount() << " triangles, "
              << box.size().transpose() << " mm, watertight " << report.watertight() << "\n";
  }
}

}  // namespace
}  // namespace evograsp::io
