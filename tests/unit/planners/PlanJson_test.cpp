// The one JSON spelling of poses, best lists and plan results: what is written reads back.
#include "core/planners/PlanJson.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/Errors.h"
#include "support/SyntheticPlanning.h"

namespace evograsp {
namespace {

Eigen::Isometry3d randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = 300 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

TEST(PlanJson, PosesRoundTrip) {
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Isometry3d X = randomPose(rng);
    const nlohmann::json j = poseJson(X);
    EXPECT_GE(j["q_wxyz"][0].get<double>(), 0.0);  // one spelling per rotation
    const Eigen::Isometry3d back = poseFromJson(j);
    EXPECT_TRUE(back.isApprox(X, 1e-12)) << i;
    // The array form reads the same numbers.
    std::vector<double> v;
    for (const auto& x : j["t_mm"]) v.push_back(x.get<double>());
    for (const auto& x : j["q_wxyz"]) v.push_back(x.get<double>());
    EXPECT_TRUE(poseFromJson(nlohmann::json(v)).isApprox(back, 1e-15)) << i;
  }
}

TEST(PlanJson, BadPosesAreNamed) {
  const auto says = [](const nlohmann::json& j, const std::string& what) {
    try {
      poseFromJson(j);
      ADD_FAILURE() << j.dump() << " was accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  says(nlohmann::json::parse(R"({"t_mm": [0, 0, 0], "q_wxyz": [2, 0, 0, 0]})"), "unit quaternion");
  says(nlohmann::json::parse(R"({"t_mm": [0, 0], "q_wxyz": [1, 0, 0, 0]})"), "t_mm");
  says(nlohmann::json::parse(R"({"t_mm": [0, 0, "x"], "q_wxyz": [1, 0, 0, 0]})"), "t_mm");
  says(nlohmann::json::parse(R"({"q_wxyz": [1, 0, 0, 0]})"), "t_mm");
  says(nlohmann::json::parse(R"([0, 0, 0, 1, 0, 0])"), "7 values");
  says(nlohmann::json::parse(R"("pose")"), "pose");
}

TEST(PlanJson, PlanResultsRoundTrip) {
  const SearchSpace space = test::syntheticSpace();
  PlanResult r;
  r.evaluations = 1234;
  r.illegal_repeats = 56;
  r.capped_repeats = 7;
  r.parent_copies = 8;
  r.generations = 9;
  r.seconds = 1.5;
  r.best = {{2.5, {60, 0, 40, 1.0, 0.5, 1.5, 0.2, -0.3}},
            {std::numeric_limits<double>::infinity(), {61, 1, 41, 1.1, 0.6, 1.6, 0.3, -0.2}}};
  r.curves.record(100, 9.0, 9.0);
  r.curves.record(200, 7.0, 7.0);
  r.curves.record(300, 8.0, 7.0);
  nlohmann::json j;
  writePlanResults(r, space, j);
  EXPECT_EQ(j["best_energy"], 2.5);
  EXPECT_TRUE(j["best"][1]["energy"].is_null());  // never finite: null, read back as +inf
  ASSERT_TRUE(j["best"][0].contains("pose"));
  EXPECT_TRUE(
      poseFromJson(j["best"][0]["pose"]).isApprox(space.handPose(r.best[0].state.data()), 1e-12));
  // Through text, as a file would hold it.
  const PlanResult back = planResultsFromJson(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(back.evaluations, r.evaluations);
  EXPECT_EQ(back.illegal_repeats, r.illegal_repeats);
  EXPECT_EQ(back.capped_repeats, r.capped_repeats);
  EXPECT_EQ(back.parent_copies, r.parent_copies);
  EXPECT_EQ(back.generations, r.generations);
  EXPECT_EQ(back.seconds, r.seconds);
  ASSERT_EQ(back.best.size(), 2u);
  EXPECT_EQ(back.best[0].energy, 2.5);
  EXPECT_EQ(back.best[0].state, r.best[0].state);
  EXPECT_TRUE(std::isinf(back.best[1].energy));
  EXPECT_EQ(back.curves.evaluations, r.curves.evaluations);
  EXPECT_EQ(back.curves.best, r.curves.best);
  EXPECT_EQ(back.curves.online, r.curves.online);
  EXPECT_EQ(back.curves.offline, r.curves.offline);
}

TEST(PlanJson, BadBestListsAreNamed) {
  EXPECT_THROW(bestListFromJson(nlohmann::json::parse(R"({"energy": 1})")), InvalidArgument);
  try {
    bestListFromJson(nlohmann::json::parse(R"([{"energy": 1, "state": [1]}, {"energy": 2}])"));
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("best[1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(planResultsFromJson(nlohmann::json::parse(R"({"evaluations": "many"})")),
               InvalidArgument);
}

}  // namespace
}  // namespace evograsp
