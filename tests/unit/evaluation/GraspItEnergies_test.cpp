// GraspIt!'s own simulated-annealing results (graspit-results/sa_runs.json): 30 best states with
// their pose, DOFs and GraspIt!'s contact energy. With GraspIt!'s hand and object files, our
// evaluation must find each state legal and reproduce its energy within 1%.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/evaluation/PreGraspEvaluator.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "support/GraspItJson.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

TEST(GraspItEnergies, BestStatesOfGraspItsAnnealerAreReproduced) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  EVOGRASP_REQUIRE_GRASPIT_RESULTS();
  std::ifstream in(test::graspitResultsDir() / "sa_runs.json");
  const auto runs = nlohmann::json::parse(in);
  const auto root = test::sharedModelsDir().parent_path();  // paths in the file start at models/

  int checked = 0;
  double worst = 0.0;
  for (const auto& combination : runs["combinations"]) {
    const GraspProblem problem(io::loadHand(root / combination["hand"].get<std::string>()),
                               io::loadObject(root / combination["object"].get<std::string>()));
    EvaluationScratch scratch(problem);
    for (const auto& run : combination["runs"]) {
      const auto& best = run["best_state"];
      const Eigen::Isometry3d X_OH = test::poseFromJson(best["palm_pose_in_object"]);
      const auto dofs = best["dof_rad"].get<std::vector<double>>();
      const Eigen::Map<const Eigen::VectorXd> q(dofs.data(), static_cast<Eigen::Index>(dofs.size()));
      const Evaluation e = evaluatePose(problem, X_OH, q, scratch);
      const double expected = best["energy"].get<double>();
      SCOPED_TRACE(combination["hand"].get<std::string>() + " on " +
                   combination["object"].get<std::string>() + ", seed " +
                   std::to_string(run["seed"].get<int>()));
      EXPECT_TRUE(e.legal);
      EXPECT_NEAR(e.energy, expected, 0.01 * std::abs(expected));
      worst = std::max(worst, std::abs(e.energy - expected) / std::abs(expected));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 30);
  std::cout << "largest relative energy difference to GraspIt!: " << worst << "\n";
}

}  // namespace
}  // namespace evograsp
