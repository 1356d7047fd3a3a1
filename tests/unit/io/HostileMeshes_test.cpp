// Malformed meshes end in a LoadError naming the file and what is wrong, never a crash or a
// hang. Each case is an input that once crashed or hung the process (through assimp): a PLY with
// a negative face index (SEGV), an OFF or binary PLY cut at 50% or 90% (abort on an assimp
// assertion), headers claiming millions or billions of vertices in a tiny file (minutes).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Errors.h"
#include "core/io/MeshLoader.h"
#include "core/io/ObjectLoader.h"
#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp::io {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

std::string plyHeader(const std::string& format, std::size_t vertices, std::size_t faces) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

// The mesh as a binary little-endian PLY (floats, int indices), as scanners write it.
std::string binaryPly(const TriangleMesh& mesh) {
  std::string out = plyHeader("binary_little_endian", mesh.vertices.size(), mesh.triangles.size());
  for (const auto& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) {
      const float f = static_cast<float>(v[k]);
      out.append(reinterpret_cast<const char*>(&f), 4);
    }
  for (const auto& t : mesh.triangles) {
    out += '\3';
    out.append(reinterpret_cast<const char*>(t.data()), 12);
  }
  return out;
}

std::string asciiPly(const TriangleMesh& mesh) {
  std::ostringstream out;
  out << plyHeader("ascii", mesh.vertices.size(), mesh.triangles.size());
  for (const auto& v : mesh.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return out.str();
}

LoadError meshError(const fs::path& file) {
  try {
    loadMesh(file);
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "no LoadError for " << file;
  return LoadError("", "", "");
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// evograsp-cli info on the mesh: exit status 1 with the file named on stderr, not a signal.
void expectCliRefuses(const fs::path& mesh, const std::string& why) {
  const auto r =
      test::runCommand(test::cliPath().string() + " info --object '" + mesh.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, mesh.filename().string())) << r.err;
  EXPECT_TRUE(contains(r.err, why)) << r.err;
}

const fs::path kGlass = test::resourceDir() / "objects/glass.off";

TEST(HostileMeshes, PlyOfTheGlassReadsAsTheOffDoes) {
  // The baseline: text and binary PLY of the built-in glass give the OFF's very mesh.
  test::TempDir dir;
  const TriangleMesh off = loadMesh(kGlass);
  writeBytes(dir.path() / "glass.ply", binaryPly(off));
  writeBytes(dir.path() / "glass_text.ply", asciiPly(off));
  for (const char* name : {"glass.ply", "glass_text.ply"}) {
    const TriangleMesh ply = loadMesh(dir.path() / name);
    ASSERT_EQ(ply.vertices.size(), off.vertices.size()) << name;
    ASSERT_EQ(ply.triangles.size(), off.triangles.size()) << name;
    for (std::size_t i = 0; i < off.vertices.size(); ++i)
      ASSERT_EQ(ply.vertices[i], off.vertices[i]) << name << " vertex " << i;
    for (std::size_t i = 0; i < off.triangles.size(); ++i)
      ASSERT_EQ(ply.triangles[i], off.triangles[i]) << name << " triangle " << i;
  }
}

TEST(HostileMeshes, PlyWithANegativeFaceIndex) {
  // Through assimp this was a SEGV in post-processing.
  test::TempDir dir;
  TriangleMesh mesh = loadMesh(kGlass);
  mesh.triangles[5][1] = -1;
  writeBytes(dir.path() / "negative.ply", binaryPly(mesh));
  writeBytes(dir.path() / "negative_text.ply", asciiPly(mesh));
  const LoadError binary = meshError(dir.path() / "negative.ply");
  EXPECT_TRUE(contains(binary.what(), "negative.ply")) << binary.what();
  EXPECT_TRUE(contains(binary.what(), "face 5: vertex index -1")) << binary.what();
  const LoadError text = meshError(dir.path() / "negative_text.ply");
  // 9 header lines, 1406 vertex lines, then face 0.
  EXPECT_TRUE(contains(text.what(), "line " + std::to_string(9 + 1406 + 5 + 1))) << text.what();
  EXPECT_TRUE(contains(text.what(), "face 5: vertex index '-1'")) << text.what();
  expectCliRefuses(dir.path() / "negative.ply", "vertex index -1");
  expectCliRefuses(dir.path() / "negative_text.ply", "vertex index '-1'");
}

class Truncated : public ::testing::TestWithParam<double> {};

TEST_P(Truncated, OffEndsInAnErrorNamingTheLine) {
  // Through assimp: abort on TriangulateProcess.cpp(238): numOut != pMesh->mNumFaces.
  test::TempDir dir;
  const std::string whole = readText(kGlass);
  const fs::path cut = dir.path() / "cut.off";
  writeBytes(cut, whole.substr(0, static_cast<std::size_t>(whole.size() * GetParam())));
  const LoadError e = meshError(cut);
  EXPECT_TRUE(contains(e.what(), "cut.off: line ")) << e.what();
  EXPECT_TRUE(contains(e.what(), "the file ends") || contains(e.what(), "the line holds"))
      << e.what();
  expectCliRefuses(cut, "line ");
}

TEST_P(Truncated, BinaryPlyEndsInAnError) {
  test::TempDir dir;
  const std::string whole = binaryPly(loadMesh(kGlass));
  const fs::path cut = dir.path() / "cut.ply";
  writeBytes(cut, whole.substr(0, static_cast<std::size_t>(whole.size() * GetParam())));
  const LoadError e = meshError(cut);
  EXPECT_TRUE(contains(e.what(), "cut.ply")) << e.what();
  EXPECT_TRUE(contains(e.what(), "the file ends here")) << e.what();
  expectCliRefuses(cut, "the file ends here");
}

INSTANTIATE_TEST_SUITE_P(HalfAndNinetyPercent, Truncated, ::testing::Values(0.5, 0.9));

struct HugeHeader {
  const char* name;
  std::string bytes;
  const char* why;
};

class HugeHeaderClaim : public ::testing::TestWithParam<HugeHeader> {};

TEST_P(HugeHeaderClaim, IsRefusedBeforeReadingWithinASecond) {
  // Through assimp these ran for minutes. The header is checked against the file size first,
  // so the error names the claim, not a missing line deep into the parse.
  test::TempDir dir;
  const fs::path file = dir.path() / GetParam().name;
  writeBytes(file, GetParam().bytes);
  const auto start = std::chrono::steady_clock::now();
  const LoadError e = meshError(file);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 1.0);
  EXPECT_TRUE(contains(e.what(), GetParam().name)) << e.what();
  EXPECT_TRUE(contains(e.what(), GetParam().why)) << e.what();
  expectCliRefuses(file, GetParam().why);
}

const std::string kTriangle = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
const std::string kBinaryTriangle = std::string(36, '\0') + "\3" + std::string(12, '\0');

INSTANTIATE_TEST_SUITE_P(
    TenMillionAndFourBillion, HugeHeaderClaim,
    ::testing::Values(
        HugeHeader{"ten_million.off", "OFF\n10000000 1 0\n" + kTriangle,
                   "claims 10000000 vertices"},
        HugeHeader{"four_billion.off", "OFF\n4294967295 1 0\n" + kTriangle, "'4294967295'"},
        HugeHeader{"faces.off", "OFF\n3 2000000000 0\n" + kTriangle, "2000000000 faces"},
        HugeHeader{"ten_million.ply", plyHeader("ascii", 10000000, 1) + kTriangle,
                   "claims 10000000 vertex"},
        HugeHeader{"ten_million_binary.ply",
                   plyHeader("binary_little_endian", 10000000, 1) + kBinaryTriangle,
                   "claims 10000000 vertex"},
        HugeHeader{"two_billion_binary.ply",
                   plyHeader("binary_big_endian", 3, 2147483647) + kBinaryTriangle,
                   "claims 2147483647 face"},
        HugeHeader{"four_billion_binary.ply",
                   plyHeader("binary_little_endian", 4294967295u, 1) + kBinaryTriangle,
                   "'4294967295'"}),
    [](const ::testing::TestParamInfo<HugeHeader>& param) {
      std::string n = param.param.name;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(HostileMeshes, NonFiniteCoordinatesAreRefused) {
  test::TempDir dir;
  for (const char* value : {"nan", "inf", "1e39", "-1e999"}) {
    const fs::path file = dir.path() / "nan.off";
    writeBytes(file, std::string("OFF\n3 1 0\n0 0 0\n1 ") + value + " 0\n0 1 0\n3 0 1 2\n");
    const LoadError e = meshError(file);
    EXPECT_TRUE(contains(e.what(), "line 4: vertex 1")) << e.what();
    EXPECT_TRUE(contains(e.what(), value)) << e.what();
  }
  TriangleMesh mesh = loadMesh(kGlass);
  mesh.vertices[7].y() = std::nan("");
  writeBytes(dir.path() / "nan.ply", binaryPly(mesh));
  const LoadError e = meshError(dir.path() / "nan.ply");
  EXPECT_TRUE(contains(e.what(), "vertex 7: coordinate nan is not a finite number")) << e.what();
}

TEST(HostileMeshes, IndexBeyondTheVertexCountNamesTheRange) {
  test::TempDir dir;
  const fs::path file = dir.path() / "index.off";
  writeBytes(file, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  const LoadError e = meshError(file);
  EXPECT_TRUE(contains(e.what(), "line 6: face 0: vertex index '3' is not one of the 3 vertices"))
      << e.what();
}

TEST(HostileMeshes, OnlyDegenerateFacesLeaveNoTriangles) {
  test::TempDir dir;
  const fs::path file = dir.path() / "flat.off";
  writeBytes(file, "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n3 0 1 1\n3 1 2 3\n");
  const LoadError e = meshError(file);
  EXPECT_TRUE(contains(e.what(), "no triangles")) << e.what();
}

TEST(HostileMeshes, BodyBeyondAKilometreIsRefusedAfterScaling) {
  test::TempDir dir;
  const fs::path mesh = dir.path() / "cube.off";
  writeBytes(mesh, readText(test::resourceDir() / "objects/box.off"));
  ObjectLoadOptions options;
  options.bare_mesh_scale = 1e300;
  try {
    loadObject(mesh, options);
    ADD_FAILURE() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_TRUE(contains(e.what(), "cube.off")) << e.what();
    EXPECT_TRUE(contains(e.what(), "wrong units or scaling")) << e.what();
  }
}

}  // namespace
}  // namespace evograsp::io
