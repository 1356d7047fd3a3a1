// Content hashes: the same mesh under another file name, or the same hand from another folder,
// is the same model; a changed vertex or joint is another.
#include "core/store/ModelIdentity.h"

#include <gtest/gtest.h>

#include "core/io/HandLoader.h"
#include "core/io/MeshWriter.h"
#include "core/io/ObjectLoader.h"
#include "support/TempDir.h"
#include "support/TestMeshes.h"
#include "support/TestUrdf.h"

namespace evograsp::store {
namespace {

TEST(ModelIdentity, ObjectsAreKnownByTheirContentNotTheirNames) {
  test::TempDir dir;
  const std::string box = test::boxOff(Eigen::Vector3d(40, 30, 20));
  const auto a = objectContentHash(io::loadObject(dir.write("a.off", box)));
  const auto b = objectContentHash(io::loadObject(dir.write("sub/other-name.off", box)));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.size(), 32u);
  const auto c = objectContentHash(
      io::loadObject(dir.write("c.off", test::boxOff(Eigen::Vector3d(40, 30, 21)))));
  EXPECT_NE(a, c);
}

TEST(ModelIdentity, HandsAreKnownByTheirContentNotTheirFolders) {
  test::TempDir dir;
  const HandModel a = io::loadHand(dir.write("one/gripper.urdf", test::kParallelGripperUrdf));
  const HandModel b = io::loadHand(dir.write("two/renamed.urdf", test::kParallelGripperUrdf));
  EXPECT_EQ(handContentHash(a), handContentHash(b));
  HandModel moved = a;
  moved.joints[0].max += 1.0;
  EXPECT_NE(handContentHash(a), handContentHash(moved));
  HandModel reshaped = a;
  reshaped.links.back().mesh.vertices[0].x() += 1e-9;
  EXPECT_NE(handContentHash(a), handContentHash(reshaped));
}

}  // namespace
}  // namespace evograsp::store
