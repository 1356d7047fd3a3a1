// A URDF hand from the command line: info says where it came from, and the default planner
// closes the test gripper on the built-in box in force closure.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/TempDir.h"
#include "support/TestPaths.h"
#include "support/TestUrdf.h"

namespace evograsp {
namespace {

TEST(CliUrdfHand, PlansTheGripperOnABoxToForceClosure) {
  const test::TempDir dir;
  const auto urdf = dir.path() / "gripper.urdf";
  std::ofstream(urdf) << test::kParallelGripperUrdf;

  const auto info = test::runCommand(test::cliPath().string() + " info --hand " + urdf.string());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto summary = nlohmann::json::parse(info.out)["hand"];
  EXPECT_EQ(summary["source_format"], "urdf");
  EXPECT_EQ(summary["eigengrasp_source"], "identity");
  EXPECT_EQ(summary["contact_mode"], "live");  // no virtual contacts
  EXPECT_EQ(summary["dof_count"], 1);

  // Generated contacts keep the run short; a smaller budget than the default's.
  const auto plan = test::runCommand(test::cliPath().string() + " plan --hand " + urdf.string() +
                                     " --object box --contacts auto --seed 1 --chains 8"
                                     " --chain-steps 1500 --final-grasps 3");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const auto result = nlohmann::json::parse(plan.out);
  int force_closure = 0;
  for (const auto& grasp : result["final_grasps"]) {
    if (!grasp["force_closure"].get<bool>()) continue;
    ++force_closure;
    EXPECT_GT(grasp["epsilon"].get<double>(), 0.0);
    EXPECT_GE(grasp["contacts"].size(), 4u);  // both fingers' faces on the box
  }
  EXPECT_GE(force_closure, 1) << plan.err;
}

TEST(CliUrdfHand, BadApproachDirectionIsAUsageError) {
  const test::TempDir dir;
  const auto urdf = dir.path() / "gripper.urdf";
  std::ofstream(urdf) << test::kParallelGripperUrdf;
  const auto r = test::runCommand(test::cliPath().string() + " info --hand " + urdf.string() +
                                  " --approach-direction \"0 0 0\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--approach-direction"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace evograsp
