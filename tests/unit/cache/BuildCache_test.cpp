// The build cache: a cached distance field equals a fresh build bit for bit, and a damaged,
// truncated or stale file is rebuilt with a note instead of being trusted.
#include "core/cache/BuildCache.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "core/Errors.h"
#include "core/cache/ByteStream.h"
#include "core/cache/CachedDistanceField.h"
#include "core/geometry/PrimitiveMeshes.h"
#include "core/parallel/ThreadPool.h"
#include "support/TempDir.h"

namespace evograsp {
namespace {

namespace fs = std::filesystem;

// A UV sphere of radius 30 mm off the origin: curved, so every grid holds real lists.
TriangleMesh sphereMesh() {
  TriangleMesh m = spherePrimitive(30.0, 20);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(5, -3, 40);
  transformMesh(m, X);
  return m;
}

MeshDistanceFieldOptions smallOptions() {
  MeshDistanceFieldOptions o;
  o.cell_mm = 3;
  o.margin_mm = 10;
  o.mid_margin_mm = 40;
  o.coarse_margin_mm = 150;
  return o;
}

std::vector<std::uint8_t> imageOf(const MeshDistanceField& field) {
  ByteWriter out;
  field.writeBytes(out);
  return out.bytes();
}

void expectSameAnswers(const MeshDistanceField& a, const MeshDistanceField& b) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-250, 250);
  for (int i = 0; i < 3000; ++i) {
    // Near the sphere for a third of the points, anywhere in the grids otherwise.
    const double scale = i % 3 == 0 ? 0.15 : 1.0;
    const Eigen::Vector3d p =
        Eigen::Vector3d(5, -3, 40) + scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const ClosestPointResult x = a.closest(p), y = b.closest(p);
    ASSERT_EQ(x.triangle, y.triangle) << i;
    ASSERT_EQ(x.distance, y.distance) << i;
    ASSERT_EQ(x.point, y.point) << i;
    ASSERT_EQ(a.distanceLowerBound(p), b.distanceLowerBound(p)) << i;
    ASSERT_EQ(a.tightLowerBound(p), b.tightLowerBound(p)) << i;
  }
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeAll(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
}

TEST(MeshDistanceFieldImage, RoundTripsBitForBit) {
  const TriangleMesh mesh = sphereMesh();
  const MeshDistanceField fresh(mesh, smallOptions());
  const std::vector<std::uint8_t> image = imageOf(fresh);
  ByteReader in(image.data(), image.size());
  const auto decoded = MeshDistanceField::fromBytes(in);
  EXPECT_EQ(imageOf(*decoded), image);
  expectSameAnswers(fresh, *decoded);
}

TEST(MeshDistanceFieldImage, DoesNotDependOnTheThreadCount) {
  const TriangleMesh mesh = sphereMesh();
  ThreadPool one(1), three(3);
  EXPECT_EQ(imageOf(MeshDistanceField(mesh, smallOptions(), &one)),
            imageOf(MeshDistanceField(mesh, smallOptions(), &three)));
}

// A brick filled on first query equals the same brick filled by the constructor, so a field
// filled on demand answers as the one filled at once, and is the same field once complete.
TEST(MeshDistanceFieldImage, FilledOnDemandEqualsFilledAtOnce) {
  const TriangleMesh mesh = sphereMesh();
  const MeshDistanceField now(mesh, smallOptions());
  const MeshDistanceField lazy(mesh, smallOptions(), nullptr, FieldFill::OnDemand);
  EXPECT_TRUE(now.complete());
  EXPECT_FALSE(lazy.complete());
  const std::size_t at_start = lazy.filledBrickCount();
  // Only the budget's sample of the middle and outer grids (27 bricks each at most).
  EXPECT_LE(at_start, 54u);
  expectSameAnswers(now, lazy);
  EXPECT_GT(lazy.filledBrickCount(), at_start);
  EXPECT_LT(lazy.filledBrickCount(), now.filledBrickCount());
  lazy.fillAll();
  EXPECT_TRUE(lazy.complete());
  EXPECT_EQ(imageOf(lazy), imageOf(now));
}

// An image of a partly filled field holds the bricks filled so far; the reader fills the rest
// on demand and ends with the whole field.
TEST(MeshDistanceFieldImage, PartlyFilledImagesRoundTripAndFillTheRest) {
  const TriangleMesh mesh = sphereMesh();
  const MeshDistanceField now(mesh, smallOptions());
  const MeshDistanceField lazy(mesh, smallOptions(), nullptr, FieldFill::OnDemand);
  for (int i = 0; i < 50; ++i) lazy.closest(Eigen::Vector3d(5 + i, -3, 40 + 0.5 * i));
  const std::vector<std::uint8_t> partial = imageOf(lazy);
  ByteReader in(partial.data(), partial.size());
  const auto decoded = MeshDistanceField::fromBytes(in);
  EXPECT_EQ(imageOf(*decoded), partial);
  EXPECT_EQ(decoded->filledBrickCount(), lazy.filledBrickCount());
  expectSameAnswers(now, *decoded);
  decoded->fillAll();
  EXPECT_EQ(imageOf(*decoded), imageOf(now));
}

TEST(MeshDistanceFieldImage, EveryTruncationIsRefused) {
  const std::vector<std::uint8_t> image = imageOf(MeshDistanceField(sphereMesh(), smallOptions()));
  for (std::size_t length = 0; length < image.size(); length += 1 + length / 3) {
    ByteReader in(image.data(), length);
    EXPECT_THROW(MeshDistanceField::fromBytes(in), CacheFormatError) << length;
  }
  // Trailing bytes are as wrong as missing ones.
  std::vector<std::uint8_t> bad = image;
  ByteWriter extra;
  extra.value(std::uint64_t{1});
  bad.insert(bad.end(), extra.bytes().begin(), extra.bytes().end());
  ByteReader trailing(bad.data(), bad.size());
  EXPECT_THROW(MeshDistanceField::fromBytes(trailing), CacheFormatError);
}

// The cache checks a payload's hash before decoding it, so only a crafted file gets this far;
// still, no single changed byte may make a field that reads out of bounds (the sanitizer build
// runs this too): each image is refused, or answers queries and fills its missing bricks.
TEST(MeshDistanceFieldImage, ChangedBytesAreRefusedOrStaySafe) {
  const MeshDistanceField lazy(sphereMesh(), smallOptions(), nullptr, FieldFill::OnDemand);
  for (int i = 0; i < 40; ++i) lazy.closest(Eigen::Vector3d(5 + 2 * i, -3, 40 + i));
  const std::vector<std::uint8_t> image = imageOf(lazy);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> at(0, image.size() - 1);
  std::uniform_int_distribution<int> bit(0, 7);
  int refused = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::uint8_t> bad = image;
    bad[at(rng)] ^= static_cast<std::uint8_t>(1 << bit(rng));
    ByteReader in(bad.data(), bad.size());
    std::unique_ptr<MeshDistanceField> field;
    try {
      field = MeshDistanceField::fromBytes(in);
    } catch (const CacheFormatError&) {
      ++refused;
      continue;
    }
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d p(5 + 7 * k - 70, -3 + 3 * k, 40 - 5 * k);
      try {
        const ClosestPointResult r = field->closest(p);
        EXPECT_TRUE(r.triangle >= -1);
        field->tightLowerBound(p);
      } catch (const InvalidArgument&) {
        // A changed geometry value may put a query outside everything (non-finite).
      }
    }
  }
  EXPECT_GT(refused, 0);
}

TEST(ContentHash, SeparatesInputsAndIsStable) {
  ContentHash a, b, c;
  a.text("abc");
  b.text("abc");
  c.text("abd");
  EXPECT_EQ(a.digest(), b.digest());
  EXPECT_NE(a.digest(), c.digest());
  EXPECT_EQ(a.digest().hex().size(), 32u);
  const TriangleMesh mesh = sphereMesh();
  MeshDistanceFieldOptions finer = smallOptions();
  finer.cell_mm = 2.5;
  EXPECT_NE(distanceFieldKey(mesh, smallOptions()), distanceFieldKey(mesh, finer));
  TriangleMesh moved = mesh;
  moved.vertices[3].x() += 1e-9;
  EXPECT_NE(distanceFieldKey(mesh, smallOptions()), distanceFieldKey(moved, smallOptions()));
}

class CachedField : public ::testing::Test {
 protected:
  test::TempDir dir;
  std::ostringstream notes;
  BuildCache cache{dir.path() / "evograsp", &notes};
  TriangleMesh mesh = sphereMesh();
  std::vector<std::uint8_t> fresh = imageOf(MeshDistanceField(mesh, smallOptions()));

  fs::path file() const {
    return cache.fileFor("distance-field", distanceFieldKey(mesh, smallOptions()));
  }
  std::vector<std::uint8_t> viaCache() {
    return imageOf(*cachedDistanceField(mesh, smallOptions(), &cache));
  }
};

TEST_F(CachedField, MissBuildsAndStoresThenHitReadsTheSameField) {
  EXPECT_FALSE(fs::exists(file()));
  EXPECT_EQ(viaCache(), fresh);
  ASSERT_TRUE(fs::exists(file()));
  const auto written = fs::last_write_time(file());
  EXPECT_EQ(viaCache(), fresh);
  EXPECT_EQ(fs::last_write_time(file()), written);  // read, not rebuilt
  EXPECT_EQ(notes.str(), "");
  // No temporary files left behind.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(cache.directory())) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST_F(CachedField, DamagedFilesAreRebuiltWithANote) {
  viaCache();
  const std::string good = readAll(file());
  struct Damage {
    const char* what;
    std::string bytes;
    const char* note;
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  std::string stale = good;
  stale[16] = static_cast<char>(stale[16] + 1);  // the format version after the magic
  std::string other_key = good;
  other_key[24] = static_cast<char>(other_key[24] ^ 1);
  const Damage damages[] = {
      {"empty", "", "shorter than its header"},
      {"garbage", std::string(200, 'x'), "not an EvoGrasp cache file"},
      {"truncated", good.substr(0, good.size() - 100), "truncated"},
      {"half", good.substr(0, good.size() / 2), "truncated"},
      {"flipped bit", flipped, "hash mismatch"},
      {"older version", stale, "format version"},
      {"another key", other_key, "another key"},
  };
  for (const Damage& d : damages) {
    writeAll(file(), d.bytes);
    notes.str("");
    EXPECT_EQ(viaCache(), fresh) << d.what;
    EXPECT_NE(notes.str().find(d.note), std::string::npos) << d.what << ": " << notes.str();
    EXPECT_NE(notes.str().find("rebuilding"), std::string::npos) << d.what;
    EXPECT_EQ(readAll(file()), good) << d.what << ": the rebuild replaces the file";
  }
}

// A field filled on demand is never stored (that would fill it), but reads a stored one.
TEST_F(CachedField, OnDemandReadsTheCacheButDoesNotWriteIt) {
  const auto lazy = cachedDistanceField(mesh, smallOptions(), &cache, nullptr, FieldFill::OnDemand);
  EXPECT_FALSE(lazy->complete());
  EXPECT_FALSE(fs::exists(file()));
  EXPECT_EQ(viaCache(), fresh);
  const auto read = cachedDistanceField(mesh, smallOptions(), &cache, nullptr, FieldFill::OnDemand);
  EXPECT_TRUE(read->complete());
  EXPECT_EQ(imageOf(*read), fresh);
}

TEST_F(CachedField, ADisabledCacheWritesNothing) {
  const BuildCache off{fs::path(), &notes};
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(imageOf(*cachedDistanceField(mesh, smallOptions(), &off)), fresh);
  EXPECT_EQ(imageOf(*cachedDistanceField(mesh, smallOptions(), nullptr)), fresh);
  EXPECT_FALSE(fs::exists(cache.directory()));
}

TEST_F(CachedField, AnUnwritableDirectoryIsANoteNotAFailure) {
  writeAll(dir.path() / "file", "x");
  const BuildCache blocked{dir.path() / "file" / "evograsp", &notes};
  EXPECT_EQ(imageOf(*cachedDistanceField(mesh, smallOptions(), &blocked)), fresh);
  EXPECT_NE(notes.str().find("not caching"), std::string::npos) << notes.str();
}

TEST(BuildCacheDirectory, FollowsXdg) {
  const char* old = std::getenv("XDG_CACHE_HOME");
  const std::string saved = old ? old : "";
  setenv("XDG_CACHE_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(BuildCache::defaultDirectory(), fs::path("/tmp/xdg-test/evograsp"));
  setenv("XDG_CACHE_HOME", "relative/is/ignored", 1);
  if (const char* home = std::getenv("HOME")) {
    EXPECT_EQ(BuildCache::defaultDirectory(), fs::path(home) / ".cache" / "evograsp");
  }
  if (old)
    setenv("XDG_CACHE_HOME", saved.c_str(), 1);
  else
    unsetenv("XDG_CACHE_HOME");
}

}  // namespace
}  // namespace evograsp
