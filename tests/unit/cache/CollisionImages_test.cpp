// The collision structures' byte images (link sphere trees, triangle bins): a decoded image is
// the built structure bit for bit and answers the same, a damaged one is refused, and a hand
// collision model read from the cache decides every placement as a freshly built one does.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <sstream>

#include "core/cache/ByteStream.h"
#include "core/cache/CachedCollisionData.h"
#include "core/collision/HandCollisionModel.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/kinematics/HandState.h"
#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

namespace fs = std::filesystem;

template <class T>
std::vector<std::uint8_t> imageOf(const T& x) {
  ByteWriter out;
  x.writeBytes(out);
  return out.bytes();
}

template <class T>
T decoded(const std::vector<std::uint8_t>& image) {
  ByteReader in(image.data(), image.size());
  return T::fromBytes(in);
}

template <class T>
void expectEveryTruncationRefused(const std::vector<std::uint8_t>& image) {
  for (std::size_t length = 0; length < image.size(); length += 1 + length / 5) {
    ByteReader in(image.data(), length);
    EXPECT_THROW(T::fromBytes(in), CacheFormatError) << length;
  }
  std::vector<std::uint8_t> longer = image;
  longer.resize(image.size() + 8, 0);
  ByteReader in(longer.data(), longer.size());
  EXPECT_THROW(T::fromBytes(in), CacheFormatError);
}

Eigen::Isometry3d randomPoseNear(std::mt19937& rng, const Eigen::Vector3d& centre, double reach) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  X.translation() = centre + reach * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

// Coarse and without the outer grids: the tests need a valid field, not a fast one.
MeshDistanceFieldOptions quickField() {
  MeshDistanceFieldOptions o;
  o.cell_mm = 4;
  o.margin_mm = 8;
  o.coarse_margin_mm = 0;
  return o;
}

class CollisionImages : public ::testing::Test {
 protected:
  HandModel hand = io::loadHand(test::resourceDir() / "hands/barrett/barrett.xml");
  ObjectModel object = io::loadObject(test::resourceDir() / "objects/glass.xml");
  MeshDistanceField field{object.mesh, quickField()};
  TriangleBins bins{object.mesh};
  Eigen::Vector3d centre = boundingBox(object.mesh).center();
};

TEST_F(CollisionImages, SphereTreesRoundTripAndAnswerAlike) {
  std::mt19937 rng(3);
  int touching = 0, apart = 0;
  for (const Link& link : hand.links) {
    const SurfaceSphereTree built(link.mesh);
    const std::vector<std::uint8_t> image = imageOf(built);
    const SurfaceSphereTree read = decoded<SurfaceSphereTree>(image);
    ASSERT_EQ(imageOf(read), image) << link.name;
    EXPECT_EQ(read.nodeCount(), built.nodeCount());
    SphereTreeScratch a, b;
    for (int i = 0; i < 300; ++i) {
      const Eigen::Isometry3d X = randomPoseNear(rng, centre, 60);
      const bool t = built.touches(X, field, bins, a);
      ASSERT_EQ(read.touches(X, field, bins, b), t) << link.name << " " << i;
      ASSERT_EQ(read.distanceLowerBound(X, field), built.distanceLowerBound(X, field));
      (t ? touching : apart)++;
    }
  }
  // Both answers occur, so the comparison means something.
  EXPECT_GT(touching, 100);
  EXPECT_GT(apart, 100);
}

TEST_F(CollisionImages, TriangleBinsRoundTripAndAnswerAlike) {
  const std::vector<std::uint8_t> image = imageOf(bins);
  const TriangleBins read = decoded<TriangleBins>(image);
  ASSERT_EQ(imageOf(read), image);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-60, 60);
  int visited = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p0 = centre + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p1 = p0 + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p2 = p0 + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    std::vector<int> from_built, from_read;
    bins.forEachTouchable(p0, p1, p2, 0.0, [&](int t) { return from_built.push_back(t), true; });
    read.forEachTouchable(p0, p1, p2, 0.0, [&](int t) { return from_read.push_back(t), true; });
    ASSERT_EQ(from_read, from_built) << i;
    visited += static_cast<int>(from_built.size());
    const Eigen::Matrix3d axes = randomPoseNear(rng, centre, 0).linear();
    const Eigen::Vector3d half(1, 2, 0.5);
    ASSERT_EQ(read.boxClear(p0, axes, half, 27), bins.boxClear(p0, axes, half, 27)) << i;
  }
  EXPECT_GT(visited, 100);
}

TEST_F(CollisionImages, DamagedImagesAreRefused) {
  expectEveryTruncationRefused<TriangleBins>(imageOf(bins));
  const SurfaceSphereTree palm(hand.links.front().mesh);
  std::vector<std::uint8_t> image = imageOf(palm);
  expectEveryTruncationRefused<SurfaceSphereTree>(image);
  ASSERT_GT(palm.nodeCount(), 1u);
  // The root's left child pointed back at the root: a walk that would never end.
  constexpr std::size_t kRootFirst = 8 + 8 + 13 * sizeof(float);
  const std::int32_t self = 0;
  std::memcpy(image.data() + kRootFirst, &self, sizeof self);
  ByteReader in(image.data(), image.size());
  EXPECT_THROW(SurfaceSphereTree::fromBytes(in), CacheFormatError);
}

TEST_F(CollisionImages, ModelFromTheCacheDecidesLikeAFreshOne) {
  test::TempDir dir;
  std::ostringstream notes;
  const BuildCache cache(dir.path() / "evograsp", &notes);
  const HandCollisionModel fresh(hand, object.mesh);
  const HandCollisionModel storing(hand, object.mesh, {}, &cache);
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(cache.directory())) ++files;
  EXPECT_GE(files, 2);  // the object's bins and a tree per distinct link mesh, at least
  // The object's bins are built at the default 2 mm cell.
  const fs::path bins_file = cache.fileFor("triangle-bins", triangleBinsKey(object.mesh, 2.0));
  ASSERT_TRUE(fs::exists(bins_file));
  const auto written = fs::last_write_time(bins_file);
  const HandCollisionModel reading(hand, object.mesh, {}, &cache);
  EXPECT_EQ(notes.str(), "");

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  HandState state(hand);
  HandCollisionScratch s0, s1, s2;
  int legal = 0, illegal = 0;
  for (int i = 0; i < 400; ++i) {
    Eigen::VectorXd dofs(hand.dofCount());
    for (int d = 0; d < hand.dofCount(); ++d) {
      const Dof& dof = hand.dofs[static_cast<std::size_t>(d)];
      dofs[d] = dof.min + unit(rng) * (dof.max - dof.min);
    }
    setDofValues(hand, dofs, state);
    const Eigen::Isometry3d X_OH = randomPoseNear(rng, centre, 120);
    const bool expected = fresh.legal(X_OH, state.X_HL, field, s0);
    ASSERT_EQ(storing.legal(X_OH, state.X_HL, field, s1), expected) << i;
    ASSERT_EQ(reading.legal(X_OH, state.X_HL, field, s2), expected) << i;
    (expected ? legal : illegal)++;
  }
  EXPECT_GT(legal, 20);
  EXPECT_GT(illegal, 20);
  EXPECT_EQ(fs::last_write_time(bins_file), written);  // read, not rebuilt
}

}  // namespace
}  // namespace evograsp
