// evograsp-cli render with no display: the PNG it writes is read back and looked at.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/TempDir.h"
#include "support/TestPaths.h"
#include "unit/render/PngDecode.h"

namespace evograsp {
namespace {

using test::runCommand;

// Headless for real: no X server could be reached even if the test runner has one.
std::string cli() {
  return "env -u DISPLAY -u XAUTHORITY " + test::cliPath().string() + " render";
}

std::string graspitBarrettGlass() {
  const auto m = test::sharedModelsDir();
  return " --hand " + (m / "robots/Barrett/Barrett.xml").string() + " --object " +
         (m / "objects/glass.xml").string();
}

// GraspIt!'s best pre-grasp of the Barrett on the glass (reference run, energy 11.86).
const char* kGraspItPose =
    " --pose '40.81822471 19.44539112 -29.52911126 0.5614527621 -0.3419140934 -0.2970556966 "
    "0.6925485267' --dofs '3.141592654 1.199224785 1.199224785 1.199224785'";

// A real picture: the right size, many shades (lit surfaces), and a good share of the frame.
void expectPicture(const std::string& path, int width, int height) {
  const auto png = test::readPngFile(path);
  ASSERT_EQ(png.error, "") << path;
  EXPECT_EQ(png.width, width);
  EXPECT_EQ(png.height, height);
  EXPECT_GT(png.distinctColours(), 100u);
  EXPECT_GT(png.foregroundFraction(), 0.05);
  EXPECT_LT(png.foregroundFraction(), 0.9);
}

TEST(CliRender, BuiltInBarrettOnGlassHeadless) {
  const test::TempDir dir;
  const std::string out = (dir.path() / "default.png").string();
  const auto r = runCommand(cli() + " --hand barrett --object glass --size 320x240 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["out"], out);
  EXPECT_EQ(j["width"], 320);
  EXPECT_EQ(j["height"], 240);
  EXPECT_EQ(j["hand"], "Barrett");
  EXPECT_EQ(j["object"], "glass");
  EXPECT_EQ(j["placement"], "default");
  EXPECT_FALSE(j["colliding"].get<bool>());
  // The default placement: 300 mm above the object, palm facing down.
  EXPECT_GT(j["pose"]["t_mm"][2].get<double>(), 200.0);
  expectPicture(out, 320, 240);
}

TEST(CliRender, GraspItBarrettOnGlassAtItsBestPreGrasp) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const test::TempDir dir;
  const std::string out = (dir.path() / "graspit.png").string();
  const auto r = runCommand(cli() + graspitBarrettGlass() + kGraspItPose +
                            " --virtual-contacts --label 'ε 0.21 ν 0.03' --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["width"], 800);
  EXPECT_EQ(j["height"], 600);
  EXPECT_EQ(j["placement"], "pose");
  EXPECT_FALSE(j["colliding"].get<bool>());
  expectPicture(out, 800, 600);
}

TEST(CliRender, ShowsTheBestPreGraspOfAPlanSession) {
  const test::TempDir dir;
  const std::string plan = (dir.path() / "plan.json").string();
  const auto p = runCommand(test::cliPath().string() +
                            " plan --hand barrett --object glass --population 10 --evaluations "
                            "100 --seed 3 --out " +
                            plan);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const auto best = nlohmann::json::parse(p.out)["best"][0];

  const std::string out = (dir.path() / "session.png").string();
  const auto r = runCommand(cli() + " --hand barrett --object glass --size 200x150 --session " +
                            plan + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["placement"], "session");
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(j["pose"]["t_mm"][k].get<double>(), best["pose"]["t_mm"][k].get<double>(), 1e-6);
  EXPECT_EQ(j["dofs"].size(), best["dofs"].size());
  expectPicture(out, 200, 150);
}

TEST(CliRender, BadRequestsFailWithAReason) {
  const test::TempDir dir;
  const std::string out = " --out " + (dir.path() / "x.png").string();
  const auto not_json = dir.write("not.json", "{ this is not json");
  const auto no_best = dir.write("nobest.json", R"({"planner": "ga"})");
  const auto short_dofs = dir.write(
      "short.json",
      R"({"best": [{"pose": {"t_mm": [0, 0, 300], "q_wxyz": [0, 1, 0, 0]}, "dofs": [0, 0]}]})");
  struct Case {
    std::string args, says;
    int exit_code;
  } cases[] = {
      {" --hand barrett --object glass --size 0x10" + out, "--size", 2},
      {" --hand barrett --object glass --size big" + out, "WIDTHxHEIGHT", 2},
      {" --hand barrett --object glass --size 99999x10" + out, "--size", 2},
      {" --hand barrett --object glass --out /nonexistent-dir/x.png", "does not exist", 1},
      {" --hand barrett --object glass" + out + " --session " + not_json.string(), "not a JSON", 1},
      {" --hand barrett --object glass" + out + " --session " + no_best.string(), "best", 1},
      {" --hand barrett --object glass" + out + " --session " + short_dofs.string(), "dofs", 1},
      {" --hand barrett --object glass" + out + " --session /no/such/plan.json", "cannot read", 1},
      {" --hand barrett --object glass" + out + " --state '1 2' --session x", "one of", 2},
      {" --hand barrett --object glass", "--out", 2},
  };
  for (const Case& c : cases) {
    const auto r = runCommand(cli() + c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

}  // namespace
}  // namespace evograsp
