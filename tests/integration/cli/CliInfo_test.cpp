// evograsp-cli info as a user runs it: JSON on stdout, errors on stderr, exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/TestPaths.h"

namespace evograsp {
namespace {

using test::cliPath;
using test::runCommand;

TEST(CliInfo, GraspItModelsReportTheirCounts) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const auto models = test::sharedModelsDir();
  struct Case {
    std::string hand;
    int dofs, eigengrasps, contacts;
  } cases[] = {{"robots/Barrett/Barrett.xml", 4, 2, 19},
               {"robots/HumanHand/HumanHand20DOF.xml", 20, 6, 18}};
  for (const auto& c : cases) {
    const auto r = runCommand(cliPath().string() + " info --hand " + (models / c.hand).string() +
                              " --object " + (models / "objects/mug.xml").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["hand"]["dof_count"], c.dofs);
    EXPECT_EQ(j["hand"]["eigengrasp_count"], c.eigengrasps);
    EXPECT_EQ(j["hand"]["virtual_contact_count"], c.contacts);
    EXPECT_FALSE(j["hand"]["links"].empty());
    EXPECT_TRUE(j["hand"]["links"][0].contains("triangle_count"));
    EXPECT_EQ(j["object"]["triangle_count"], 3450);
    EXPECT_EQ(j["object"]["material"], "glass");
    EXPECT_EQ(j["object"]["bbox_mm"]["min"].size(), 3u);
  }
}

TEST(CliInfo, SaysWhereTheHandCameFrom) {
  const auto r = runCommand(cliPath().string() + " info --hand barrett --object glass");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hand"]["source_format"], "graspit");
  const std::string eigen = j["hand"]["eigengrasp_source"];
  EXPECT_NE(eigen.find("barrett_eigen.xml"), std::string::npos) << eigen;
  EXPECT_EQ(j["hand"]["contact_mode"], "preset");
  EXPECT_TRUE(j["object"]["warnings"].empty());
}

TEST(CliInfo, UnknownBuiltInNameFails) {
  const auto r = runCommand(cliPath().string() + " info --hand no_such_hand");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("no_such_hand"), std::string::npos) << r.err;
}

TEST(CliInfo, MissingFileFails) {
  const auto r = runCommand(cliPath().string() + " info --object /nonexistent/cup.obj");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/cup.obj"), std::string::npos) << r.err;
}

TEST(CliInfo, UsageErrors) {
  EXPECT_EQ(runCommand(cliPath().string() + " info").exit_code, 2);
  EXPECT_EQ(runCommand(cliPath().string() + " info --hand barrett --colour red").exit_code, 2);
  EXPECT_EQ(runCommand(cliPath().string() + " frobnicate").exit_code, 2);
}

}  // namespace
}  // namespace evograsp
