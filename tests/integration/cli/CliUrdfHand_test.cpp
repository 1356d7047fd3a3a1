// URDF and MJCF hands from the command line: info says where they came from, and the default
// planner closes the test grippers on the built-in box and on a cube in force closure.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/TempDir.h"
#include "support/TestMeshes.h"
#include "support/TestMjcf.h"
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

int forceClosureGraspsOnACube(const std::string& name, const std::string& text) {
  const test::TempDir dir;
  const auto hand = dir.write(name, text);
  const auto cube = dir.write("cube.off", test::boxOff(Eigen::Vector3d::Constant(50)));
  const auto plan = test::runCommand(test::cliPath().string() + " plan --hand " + hand.string() +
                                     " --object " + cube.string() +
                                     " --contacts auto --seed 2 --chains 8 --chain-steps 1500"
                                     " --final-grasps 3");
  EXPECT_EQ(plan.exit_code, 0) << plan.err;
  if (plan.exit_code != 0) return 0;
  int force_closure = 0;
  const auto result = nlohmann::json::parse(plan.out);
  for (const auto& grasp : result["final_grasps"])
    if (grasp["force_closure"].get<bool>()) {
      ++force_closure;
      EXPECT_GT(grasp["epsilon"].get<double>(), 0.0);
    }
  EXPECT_GE(force_closure, 1) << name << ": " << plan.err;
  return force_closure;
}

TEST(CliRobotFileHands, UrdfAndMjcfGrippersPlanToForceClosureOnACube) {
  EXPECT_GE(forceClosureGraspsOnACube("gripper.urdf", test::kParallelGripperUrdf), 1);
  EXPECT_GE(forceClosureGraspsOnACube("gripper.xml", test::kParallelGripperMjcf), 1);
}

TEST(CliRobotFileHands, InfoReportsAnMjcfHand) {
  const test::TempDir dir;
  const auto hand = dir.write("gripper.xml", test::kParallelGripperMjcf);
  const auto info = test::runCommand(test::cliPath().string() + " info --hand " + hand.string());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto summary = nlohmann::json::parse(info.out)["hand"];
  EXPECT_EQ(summary["source_format"], "mjcf");
  EXPECT_EQ(summary["contact_mode"], "live");
  EXPECT_EQ(summary["dof_count"], 1);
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
