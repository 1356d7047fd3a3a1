// GraspIt!'s own autoGrasp + quality on 300 pre-grasps (graspit-results/autograsp_quality.json):
// closing from the same pre-grasps with GraspIt!'s files must agree on force closure for at
// least 90% of them and on ε within 15% (median) where both are force closure.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/grasp/FinalGrasp.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "support/GraspItJson.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

TEST(GraspItAutoGrasp, ForceClosureAndEpsilonAgree) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  EVOGRASP_REQUIRE_GRASPIT_RESULTS();
  std::ifstream in(test::graspitResultsDir() / "autograsp_quality.json");
  const auto data = nlohmann::json::parse(in);
  const auto root = test::sharedModelsDir().parent_path();

  // GraspIt!'s run: no approach (autoGrasp from the pre-grasp), 8-edge point contacts.
  FinalGraspOptions options;
  options.execution.approach = false;
  options.contacts.soft_fingers = true;

  int compared = 0, agree = 0, both_fc = 0, ours_fc = 0, theirs_fc = 0;
  long our_contacts = 0, their_contacts = 0;
  std::vector<double> eps_error, dof_error;
  for (const auto& combination : data["combinations"]) {
    const GraspProblem problem(io::loadHand(root / combination["hand"].get<std::string>()),
                               io::loadObject(root / combination["object"].get<std::string>()));
    EvaluationScratch scratch(problem);
    GraspWrenchSpace gws;
    int local_agree = 0, local = 0;
    for (const auto& g : combination["grasps"]) {
      if (!g["pre_collision_free"].get<bool>()) continue;
      const auto pre = g["pre_dof_rad"].get<std::vector<double>>();
      const Eigen::Map<const Eigen::VectorXd> dofs(pre.data(),
                                                   static_cast<Eigen::Index>(pre.size()));
      const FinalGrasp f = evaluateFinalGrasp(
          problem, test::poseFromJson(g["pre_palm_pose_in_object"]), dofs, options, scratch, gws);
      const bool theirs = g["force_closure"].get<bool>();
      ++compared;
      ++local;
      ours_fc += f.quality.force_closure;
      our_contacts += static_cast<long>(f.contacts.size());
      their_contacts += g["num_contacts"].get<long>();
      theirs_fc += theirs;
      if (f.quality.force_closure == theirs) {
        ++agree;
        ++local_agree;
      }
      if (f.quality.force_closure && theirs) {
        ++both_fc;
        const double e = g["epsilon"].get<double>();
        eps_error.push_back(std::abs(f.quality.epsilon - e) / e);
      }
      const auto final_dofs = g["final_dof_rad"].get<std::vector<double>>();
      for (std::size_t d = 0; d < final_dofs.size(); ++d) {
        // DOFs autoGrasp never drives (the spread, abductions) end where they started.
        if (problem.hand().dofs[d].default_velocity == 0.0) {
          EXPECT_EQ(f.grasp.dofs[static_cast<Eigen::Index>(d)], pre[d]) << "DOF " << d;
        }
        dof_error.push_back(std::abs(f.grasp.dofs[static_cast<Eigen::Index>(d)] - final_dofs[d]));
      }
    }
    std::cout << combination["hand"].get<std::string>() << " / "
              << combination["object"].get<std::string>() << ": force closure agrees on "
              << local_agree << " of " << local << "\n";
  }
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  std::cout << "force closure: ours " << ours_fc << ", GraspIt! " << theirs_fc << ", agree "
            << agree << " of " << compared << "; median relative epsilon error over " << both_fc
            << " shared FC grasps " << median(eps_error) << "; median final-DOF difference "
            << median(dof_error) << " rad; contacts per grasp: ours "
            << static_cast<double>(our_contacts) / compared << ", GraspIt! "
            << static_cast<double>(their_contacts) / compared << "\n";
  ASSERT_GT(compared, 250);
  EXPECT_GE(agree, 0.9 * compared);
  ASSERT_GT(both_fc, 10);
  EXPECT_LE(median(eps_error), 0.15);
}

}  // namespace
}  // namespace evograsp
