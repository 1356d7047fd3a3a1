// Inputs the fuzz targets (fuzz/, scripts/fuzz.sh) found to crash a loader or trip a
// sanitizer, byte for byte. Each now ends in a LoadError naming the file, and in an error exit
// of evograsp-cli with the message on stderr, not a signal.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/Errors.h"
#include "core/io/MeshLoader.h"
#include "core/io/ObjectLoader.h"
#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp::io {
namespace {

struct Finding {
  const char* name;  // the file name the input is written to; its extension picks the reader
  std::string bytes;
  const char* message;  // part of the expected error
};

class FuzzFinding : public ::testing::TestWithParam<Finding> {};

TEST_P(FuzzFinding, EndsInAnErrorNamingTheFile) {
  test::TempDir dir;
  const std::filesystem::path file = dir.path() / GetParam().name;
  std::ofstream(file, std::ios::binary) << GetParam().bytes;
  try {
    loadMesh(file);
    ADD_FAILURE() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().name), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
  const auto r =
      test::runCommand(test::cliPath().string() + " info --object '" + file.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
}

// mesh_off, 60 s: a face's corner count of 102 digits overflowed the digit accumulator
// (UBSan: signed integer overflow in parseWhole).
const Finding kOffCornerCountOverflow{
    "corner_count.off",
    std::string(
        "COFF 8 12 0\n"
        "0 0 0 1 55 0\n"
        "1 4 5 6 0 255 0\n"
        "3 4 6 79a\000\000\300`\000\0001L0\n"
        "3 2 3 7 0 255 0\n"
        "3 20  0 1\n"
        "10 10 10 1 0 0 1\n"
        "0 10 10 1 0 0 1\n"
        "3 0 2 \n"
        "344444444444444444444444444444444444444444444444444444444444444444444444444444444444"
        "444444444444444444 3 0 4 0 255 ?0\n"
        "3 3 4 7 0 255 0\n"
        " 12 0\n"
        "0 0 0",
        271),
    "line 10: face 0: corner count '3444444444444444444444444444444444444444...'"};

INSTANTIATE_TEST_SUITE_P(Fuzz, FuzzFinding, ::testing::Values(kOffCornerCountOverflow),
                         [](const ::testing::TestParamInfo<Finding>& param) {
                           std::string n = param.param.name;
                           for (char& c : n)
                             if (c == '.') c = '_';
                           return n;
                         });

// object_xml, 20 s: a geometry file name of 250 bytes, too long for the system to look up, made
// std::filesystem::exists throw filesystem_error out of the loader (std::terminate).
TEST(FuzzFindingObjectXml, AGeometryNameTooLongToLookUpEndsInALoadError) {
  test::TempDir dir;
  const std::string bytes =
      std::string("<?xml version=\"1.0\" ?>\n<root><geometryFile type=\"off\">spray_b") +
      std::string(56, '\xff') + std::string(124, '\xe5') + std::string(64, '\xff') +
      "ottLe.off</geometryFile>\n</root>\n";
  const auto file = dir.write("fuzz.xml", bytes);
  try {
    loadObject(file);
    ADD_FAILURE() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh file not found (File name too long)"),
              std::string::npos)
        << e.what();
  }
  const auto r = test::runCommand(test::cliPath().string() + " info --object " + file.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("File name too long"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace evograsp::io
