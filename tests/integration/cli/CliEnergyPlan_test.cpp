// evograsp-cli energy and plan as scripts use them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

using test::cliPath;
using test::runCommand;

// The built-in pair: every test that is not a GraspIt! cross-check uses it.
std::string barrettGlass() {
  return " --hand barrett --object glass";
}

std::string graspitBarrettGlass() {
  const auto m = test::sharedModelsDir();
  return " --hand " + (m / "robots/Barrett/Barrett.xml").string() + " --object " +
         (m / "objects/glass.xml").string();
}

const char* kPose =
    " --pose '40.81822471 19.44539112 -29.52911126 0.5614527621 -0.3419140934 -0.2970556966 "
    "0.6925485267' --dofs '3.141592654 1.199224785 1.199224785 1.199224785'";

TEST(CliEnergy, ReproducesGraspItsEnergyForItsBestState) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const auto r = runCommand(cliPath().string() + " energy" + graspitBarrettGlass() + kPose);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["legal"].get<bool>());
  EXPECT_NEAR(j["energy"].get<double>(), 11.86151367, 0.01 * 11.86);
  EXPECT_TRUE(j["colliding_links"].empty());
  EXPECT_EQ(j["state"].size(), 8u);
  // The state it reports maps back to the same placement and energy.
  std::string state;
  for (const auto& v : j["state"]) state += std::to_string(v.get<double>()) + " ";
  const auto again = runCommand(cliPath().string() + " energy" + graspitBarrettGlass() +
                                " --state '" + state + "'");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto k = nlohmann::json::parse(again.out);
  EXPECT_NEAR(k["pose"]["t_mm"][0].get<double>(), 40.81822471, 1e-3);
}

TEST(CliEnergy, HandThroughTheGlassListsCollidingLinks) {
  const auto r = runCommand(cliPath().string() + " energy" + barrettGlass() +
                            " --pose '0 0 0 1 0 0 0' --dofs '0 0 0 0'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["legal"].get<bool>());
  EXPECT_TRUE(j["energy"].is_null());
  EXPECT_FALSE(j["colliding_links"].empty());
}

TEST(CliEnergy, BadInputIsRefusedWithAReason) {
  struct Case {
    std::string args, says;
  } cases[] = {
      {" --state '1 2 3'", "expected 8"},
      {" --state '0 0 0 nan 0 0 0 0'", "theta"},
      {" --state '0 0 400 0 0 1 0 0'", "Tz"},
      {" --pose '0 0 0 2 0 0 0' --dofs '0 0 0 0'", "not a unit quaternion"},
      {" --pose '0 0 0 1 0 0' --dofs '0 0 0 0'", "7 values"},
      {" --pose '0 0 0 1 0 0 0' --dofs '0 0 0'", "4 values"},
      {" --pose '0 0 0 1 0 0 0' --dofs '0 9 0 0'", "outside its range"},
  };
  for (const Case& c : cases) {
    const auto r = runCommand(cliPath().string() + " energy" + barrettGlass() + c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  // Close to unit: normalised silently.
  const auto ok = runCommand(cliPath().string() + " energy" + barrettGlass() +
                             " --pose '0 0 500 1.0002 0 0 0' --dofs '0 0 0 0'");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(CliPlan, SmallRunsReportTheContractFields) {
  test::TempDir dir;
  for (const std::string planner : {"ga", "sa", "random"}) {
    const auto out = dir.path() / (planner + ".json");
    const std::string limits = planner == "ga"   ? " --generations 20 --population 20"
                               : planner == "sa" ? " --steps 32000"
                                                 : " --evaluations 1000";
    const auto r = runCommand(cliPath().string() + " plan --planner " + planner + barrettGlass() +
                              limits + " --seed 3 --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* field : {"planner", "parameters", "seed", "evaluations", "illegal_repeats",
                              "seconds", "best", "curves"})
      EXPECT_TRUE(j.contains(field)) << planner << " lacks " << field;
    EXPECT_EQ(j["planner"], planner);
    ASSERT_FALSE(j["best"].empty());
    for (const char* field : {"energy", "state", "pose", "dofs"})
      EXPECT_TRUE(j["best"][0].contains(field)) << field;
    for (const char* curve : {"best", "online", "offline", "evaluations"})
      EXPECT_FALSE(j["curves"][curve].empty()) << curve;
    std::ifstream written(out);
    EXPECT_EQ(nlohmann::json::parse(written)["best"], j["best"]);
    // The best state's energy is what `energy` says for its pose and DOFs.
    std::string pose, dofs;
    for (const auto& v : j["best"][0]["pose"]["t_mm"])
      pose += std::to_string(v.get<double>()) + " ";
    for (const auto& v : j["best"][0]["pose"]["q_wxyz"])
      pose += std::to_string(v.get<double>()) + " ";
    std::ostringstream d;
    d.precision(17);
    for (const auto& v : j["best"][0]["dofs"]) d << v.get<double>() << " ";
    const auto e = runCommand(cliPath().string() + " energy" + barrettGlass() + " --pose '" + pose +
                              "' --dofs '" + d.str() + "'");
    ASSERT_EQ(e.exit_code, 0) << e.err;
    EXPECT_NEAR(nlohmann::json::parse(e.out)["energy"].get<double>(),
                j["best"][0]["energy"].get<double>(),
                1e-3 * j["best"][0]["energy"].get<double>() + 1e-3);
  }
}

TEST(CliPlan, ThreadCountDoesNotChangeTheResult) {
  std::string best[3];
  for (int t : {1, 2}) {
    const auto r =
        runCommand(cliPath().string() + " plan" + barrettGlass() +
                   " --generations 15 --population 30 --seed 9 --threads " + std::to_string(t));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    best[t] = nlohmann::json::parse(r.out)["best"].dump();
  }
  EXPECT_EQ(best[1], best[2]);
}

TEST(CliPlan, ImpossibleParametersAreRefused) {
  const char* bad[] = {" --planner ga --pc 1.5",
                       " --planner ga --pm -0.1",
                       " --planner ga --population 7",
                       " --sampling 9",
                       " --mutation clip",
                       " --planner ga --alpha -1",
                       " --planner hill",
                       " --range Tz=5:5",
                       " --range Q=0:1",
                       " --planner ga --k-sigma 0",
                       " --energy fancy",
                       " --chains 0",
                       " --final-grasps -1",
                       " --refine-steps -2",
                       " --epoch-steps 0"};
  for (const char* b : bad) {
    const auto r =
        runCommand(cliPath().string() + " plan" + barrettGlass() + " --generations 2" + b);
    EXPECT_NE(r.exit_code, 0) << b;
    EXPECT_FALSE(r.err.empty()) << b;
    EXPECT_TRUE(r.out.empty()) << b;
  }
}

}  // namespace
}  // namespace evograsp

namespace evograsp {
namespace {

// A short evo plan on the built-in models; its final grasps as the CLI prints them.
nlohmann::json builtInPlanWithFinalGrasps(const std::string& out) {
  const auto r = test::runCommand(test::cliPath().string() +
                                  " plan --hand barrett --object glass --seed 2 --chains 4"
                                  " --chain-steps 600 --threads 2 --final-grasps 4 --out " +
                                  out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(CliPlan, FinalGraspsAreRankedDistinctAndRescoredByQuality) {
  test::TempDir dir;
  const auto j = builtInPlanWithFinalGrasps((dir.path() / "plan.json").string());
  ASSERT_EQ(j["planner"], "evo");
  const auto& finals = j["final_grasps"];
  ASSERT_FALSE(finals.empty());
  EXPECT_LE(finals.size(), 4u);
  EXPECT_GE(j["seconds"].get<double>(), j["final_seconds"].get<double>());
  std::set<int> indices;
  for (std::size_t i = 0; i < finals.size(); ++i) {
    const auto& g = finals[i];
    for (const char* field : {"rank", "best_index", "pose", "dofs", "joints", "contacts", "epsilon",
                              "volume", "force_closure", "energy", "state"})
      ASSERT_TRUE(g.contains(field)) << field;
    EXPECT_EQ(g["rank"], static_cast<int>(i) + 1);
    if (i > 0) {
      EXPECT_LE(finals[i - 1]["energy"].get<double>(), g["energy"].get<double>());
    }
    const int index = g["best_index"];
    ASSERT_GE(index, 0);
    ASSERT_LT(index, static_cast<int>(j["best"].size()));
    EXPECT_TRUE(indices.insert(index).second) << "two final grasps from one best entry";
    // Force closure means ε > 0; anything else scores ε = −1.
    EXPECT_EQ(g["force_closure"].get<bool>(), g["epsilon"].get<double>() > 0);

    // `quality` of the same pre-grasp state scores the grasp identically.
    std::ostringstream state;
    state.precision(17);
    for (const auto& v : g["state"]) state << v.get<double>() << " ";
    const auto q =
        test::runCommand(test::cliPath().string() +
                         " quality --hand barrett --object glass --state '" + state.str() + "'");
    ASSERT_EQ(q.exit_code, 0) << q.err;
    const auto quality = nlohmann::json::parse(q.out);
    EXPECT_EQ(quality["epsilon"], g["epsilon"]);
    EXPECT_EQ(quality["volume"], g["volume"]);
    EXPECT_EQ(quality["force_closure"], g["force_closure"]);
    EXPECT_EQ(quality["energy"], g["energy"]);
    EXPECT_EQ(quality["contacts"].size(), g["contacts"].size());
    EXPECT_EQ(quality["pose"], g["pose"]);
    EXPECT_EQ(quality["joints"], g["joints"]);
    EXPECT_TRUE(quality["legal"].get<bool>());
  }
  // Distinct pre-grasps: every two differ by more than 10 mm or 10° in hand pose.
  for (std::size_t a = 0; a < finals.size(); ++a)
    for (std::size_t b = a + 1; b < finals.size(); ++b) {
      const auto pose = [&](std::size_t i) {
        return j["best"][finals[i]["best_index"].get<int>()]["pose"];
      };
      const auto ta = pose(a)["t_mm"], tb = pose(b)["t_mm"];
      double d2 = 0, dot = 0;
      for (int k = 0; k < 3; ++k) d2 += std::pow(ta[k].get<double>() - tb[k].get<double>(), 2);
      for (int k = 0; k < 4; ++k)
        dot += pose(a)["q_wxyz"][k].get<double>() * pose(b)["q_wxyz"][k].get<double>();
      const double angle = 2 * std::acos(std::min(1.0, std::abs(dot)));
      EXPECT_TRUE(std::sqrt(d2) > 10.0 || angle > 10.0 * M_PI / 180.0) << a << " " << b;
    }
}

// A closed grasp is legal at its own joint values ("joints"): its links touch the object, never
// enter it, in `energy` as in the GUI. The pose and DOFs alone lose breakaway joints that froze.
TEST(CliPlan, EveryFinalGraspIsLegalAtItsJointValues) {
  test::TempDir dir;
  const auto j = builtInPlanWithFinalGrasps((dir.path() / "plan.json").string());
  ASSERT_FALSE(j["final_grasps"].empty());
  const auto lines = dir.path() / "closed.jsonl";
  {
    std::ofstream out(lines);
    for (const auto& g : j["final_grasps"])
      out << nlohmann::json{{"pose", g["pose"]}, {"dofs", g["dofs"]}, {"joints", g["joints"]}}
                 .dump()
          << "\n";
  }
  const auto r =
      runCommand(cliPath().string() + " energy" + barrettGlass() + " --states " + lines.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::size_t n = 0;
  for (; std::getline(in, line); ++n) {
    const auto e = nlohmann::json::parse(line);
    EXPECT_TRUE(e["legal"].get<bool>()) << line;
    EXPECT_EQ(e["joints"], j["final_grasps"][n]["joints"]);
  }
  EXPECT_EQ(n, j["final_grasps"].size());

  // --joints on the command line: the same verdict; a wrong count is refused with a reason.
  const auto& g = j["final_grasps"][0];
  std::ostringstream pose, dofs, joints;
  pose.precision(17);
  dofs.precision(17);
  joints.precision(17);
  for (const auto& v : g["pose"]["t_mm"]) pose << v.get<double>() << " ";
  for (const auto& v : g["pose"]["q_wxyz"]) pose << v.get<double>() << " ";
  for (const auto& v : g["dofs"]) dofs << v.get<double>() << " ";
  for (const auto& v : g["joints"]) joints << v.get<double>() << " ";
  const std::string placed =
      " energy" + barrettGlass() + " --pose '" + pose.str() + "' --dofs '" + dofs.str() + "'";
  const auto one = runCommand(cliPath().string() + placed + " --joints '" + joints.str() + "'");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(nlohmann::json::parse(one.out)["legal"].get<bool>());
  const auto bad = runCommand(cliPath().string() + placed + " --joints '0 0'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("joint values"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace evograsp
