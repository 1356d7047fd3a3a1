// The README's set-up commands are a contract: .ci/run must run the test command verbatim.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/TestPaths.h"

namespace evograsp {
namespace {

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> shellBlocks(const std::string& markdown) {
  std::vector<std::string> blocks;
  std::istringstream in(markdown);
  std::string line, block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      if (inside) blocks.push_back(block);
      inside = !inside;
      block.clear();
    } else if (inside) {
      block += line;
    }
  }
  return blocks;
}

TEST(ReadmeCommands, CiRunsTheTestCommandVerbatim) {
  const auto root = test::resourceDir().parent_path();
  const auto blocks = shellBlocks(slurp(root / "README.md"));
  ASSERT_GE(blocks.size(), 2u);
  EXPECT_NE(blocks[0].find("install-deps.sh"), std::string::npos);
  EXPECT_NE(blocks[1].find("ctest"), std::string::npos);
  const std::string ci = slurp(root / ".ci/run");
  EXPECT_NE(ci.find(blocks[1]), std::string::npos) << "README test command: " << blocks[1];
}

}  // namespace
}  // namespace evograsp
