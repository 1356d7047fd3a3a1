// The physics check from the command line: plan --simulate adds a verdict to each final grasp,
// simulate --plan gives the same verdicts on the saved plan, and bad arguments are refused.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/TempDir.h"
#include "support/TestMeshes.h"
#include "support/TestMjcf.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

// A 50 mm cube as a bare mesh.
const std::string kCubeOff = test::boxOff(Eigen::Vector3d::Constant(50));

TEST(CliSimulate, PlanAndSimulateGiveTheSameVerdicts) {
  const test::TempDir dir;
  const auto hand = dir.write("gripper.xml", test::kParallelGripperMjcf).string();
  const auto cube = dir.write("cube.off", kCubeOff).string();
  const auto plan_file = (dir.path() / "plan.json").string();
  const std::string cli = test::cliPath().string();
  const auto plan = test::runCommand(cli + " plan --hand " + hand + " --object " + cube +
                                     " --contacts auto --seed 2 --chains 8 --chain-steps 1500"
                                     " --final-grasps 2 --simulate --out " +
                                     plan_file);
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const auto planned = nlohmann::json::parse(plan.out);
  ASSERT_FALSE(planned["final_grasps"].empty());
  int held = 0;
  for (const auto& g : planned["final_grasps"]) {
    const auto& physics = g.at("physics");
    EXPECT_EQ(physics["directions"].size(), 6u);
    held += physics["held"].get<bool>();
  }
  EXPECT_GE(held, 1) << plan.err;  // the gripper holds the cube it closes on
  EXPECT_EQ(planned["physics_parameters"]["mass-kg"], 0.1);

  const auto again = test::runCommand(cli + " simulate --hand " + hand + " --object " + cube +
                                      " --plan " + plan_file);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto simulated = nlohmann::json::parse(again.out);
  ASSERT_EQ(simulated["grasps"].size(), planned["final_grasps"].size());
  for (std::size_t i = 0; i < simulated["grasps"].size(); ++i) {
    const auto& a = planned["final_grasps"][i]["physics"];
    const auto& b = simulated["grasps"][i]["physics"];
    // The same verdict. Not the same digits: the saved pose's quaternion gives back a rotation a
    // rounding away, and contact dynamics magnify that.
    EXPECT_EQ(a["held"], b["held"]) << i;
    for (std::size_t d = 0; d < 6; ++d)
      EXPECT_EQ(a["directions"][d]["held"], b["directions"][d]["held"]) << i << ", push " << d;
  }
}

TEST(CliSimulate, CompareReportsTheGraspsHeldInPhysics) {
  const test::TempDir dir;
  const auto hand = dir.write("gripper.xml", test::kParallelGripperMjcf).string();
  const auto cube = dir.write("cube.off", kCubeOff).string();
  const auto pairs = dir.write("pairs.txt", hand + " " + cube + "\n");
  const auto out = dir.path() / "out";
  const auto r = test::runCommand("env -u DISPLAY " + test::cliPath().string() +
                                  " compare --pairs " + pairs.string() +
                                  " --planners evo --seeds 1-2 --contacts auto --chains 8"
                                  " --chain-steps 1500 --final-grasps 2 --simulate --out-dir " +
                                  out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  const auto& row = summary["summary"][0];
  ASSERT_FALSE(row["physics_held_of_force_closure"].is_null()) << summary.dump(2);
  EXPECT_GE(row["physics_held_of_force_closure"].get<double>(), 0.0);
  EXPECT_LE(row["physics_held_of_force_closure"].get<double>(), 1.0);
  EXPECT_GT(row["mean_physics_held"].get<double>(), 0.0);  // the gripper holds the cube
  std::ifstream runs(out / "runs.jsonl");
  int lines = 0;
  for (std::string line; std::getline(runs, line); ++lines) {
    const auto run = nlohmann::json::parse(line);
    EXPECT_LE(run["physics_held"].get<int>(), run["final_grasps"].get<int>());
    EXPECT_LE(run["physics_force_closure_held"].get<int>(), run["physics_held"].get<int>());
  }
  EXPECT_EQ(lines, 2);
}

TEST(CliSimulate, BadArgumentsAreRefused) {
  const test::TempDir dir;
  const auto hand = dir.write("gripper.xml", test::kParallelGripperMjcf).string();
  const auto cube = dir.write("cube.off", kCubeOff).string();
  const std::string base =
      test::cliPath().string() + " simulate --hand " + hand + " --object " + cube;
  const auto both = test::runCommand(base + " --plan p.json --pose \"0 0 0 1 0 0 0\" --dofs 40");
  EXPECT_EQ(both.exit_code, 2) << both.err;
  const auto mass = test::runCommand(base + " --pose \"0 0 -50 1 0 0 0\" --dofs 40 --mass-kg 0");
  EXPECT_EQ(mass.exit_code, 1);
  EXPECT_NE(mass.err.find("object mass"), std::string::npos) << mass.err;
  const auto friction =
      test::runCommand(base + " --pose \"0 0 -50 1 0 0 0\" --dofs 40 --friction sticky");
  EXPECT_EQ(friction.exit_code, 2) << friction.err;
  const auto no_flag = test::runCommand(test::cliPath().string() + " plan --hand " + hand +
                                        " --object " + cube + " --mass-kg 0.2");
  EXPECT_EQ(no_flag.exit_code, 2);
  EXPECT_NE(no_flag.err.find("--simulate"), std::string::npos) << no_flag.err;
}

}  // namespace
}  // namespace evograsp
