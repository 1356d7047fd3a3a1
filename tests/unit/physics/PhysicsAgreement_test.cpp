// The physics check against GraspIt!'s ε on 20 of its own autoGrasp references
// (graspit-results/autograsp_quality.json): each pre-grasp is driven to GraspIt!'s final DOFs,
// squeezed and pushed, with the links' friction from GraspIt!'s table (--friction graspit) so both
// judges see the same μ. The 20: round robin over the six hand/object pairs, each pair's next
// force-closure and next non-force-closure reference, until ten of each.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/physics/PhysicsBatch.h"
#include "support/GraspItJson.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

struct Reference {
  std::size_t pair = 0;
  std::string source;
  bool force_closure = false;
  PhysicsGrasp grasp;
};

Eigen::VectorXd vectorOf(const nlohmann::json& j) {
  const auto v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<Reference> pickReferences(const nlohmann::json& combinations) {
  std::vector<std::array<std::vector<const nlohmann::json*>, 2>> queues(combinations.size());
  for (std::size_t p = 0; p < combinations.size(); ++p)
    for (const auto& g : combinations[p]["grasps"])
      if (g["pre_collision_free"].get<bool>())
        queues[p][g["force_closure"].get<bool>() ? 1 : 0].push_back(&g);
  std::vector<Reference> picked;
  int count[2] = {0, 0};
  for (std::size_t k = 0; (count[0] < 10 || count[1] < 10) && k < 50; ++k)
    for (std::size_t p = 0; p < queues.size(); ++p)
      for (const int fc : {1, 0}) {
        if (count[fc] >= 10 || k >= queues[p][static_cast<std::size_t>(fc)].size()) continue;
        const nlohmann::json& g = *queues[p][static_cast<std::size_t>(fc)][k];
        picked.push_back(
            {p,
             g["source"].get<std::string>(),
             fc == 1,
             {test::poseFromJson(g["pre_palm_pose_in_object"]), vectorOf(g["pre_dof_rad"]),
              vectorOf(g["final_dof_rad"]), std::nullopt}});
        ++count[fc];
      }
  return picked;
}

TEST(PhysicsAgreement, VerdictsAgreeWithEpsilonOnGraspItReferences) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  EVOGRASP_REQUIRE_GRASPIT_RESULTS();
  std::ifstream in(test::graspitResultsDir() / "autograsp_quality.json");
  const auto data = nlohmann::json::parse(in);
  const auto root = test::sharedModelsDir().parent_path();
  const std::vector<Reference> references = pickReferences(data["combinations"]);
  ASSERT_EQ(references.size(), 20u);
  // What this check said when the test was written (2026-12-24, MuJoCo 2.2.2): the two
  // disagreements are Barrett force-closure grasps of the flask with small ε (0.0075, 0.011)
  // that slip under the 1 N pushes.
  const std::map<std::string, std::vector<bool>> recorded = {
      {"Barrett/glass", {true, false, true, false}},
      {"Barrett/mug", {true, false, true, false}},
      {"Barrett/flask", {false, false, false, false}},
      {"Human/glass", {true, false, true, false}},
      {"Human/mug", {true, false}},
      {"Human/flask", {true, false}},
  };
  PhysicsParameters parameters;
  parameters.graspit_friction = true;
  ThreadPool pool(2);
  int agree = 0, matches_record = 0;
  std::map<std::string, std::size_t> seen;
  for (std::size_t p = 0; p < data["combinations"].size(); ++p) {
    const auto& c = data["combinations"][p];
    const HandModel hand = io::loadHand(root / c["hand"].get<std::string>());
    const ObjectModel object = io::loadObject(root / c["object"].get<std::string>());
    const std::string pair = hand.name + "/" + object.name;
    std::vector<PhysicsGrasp> grasps;
    std::vector<const Reference*> of_pair;
    for (const Reference& r : references)
      if (r.pair == p) {
        grasps.push_back(r.grasp);
        of_pair.push_back(&r);
      }
    const PhysicsScene scene(hand, object, parameters);
    const std::vector<PhysicsResult> results = simulateGrasps(scene, grasps, pool);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const bool held = results[i].held;
      agree += held == of_pair[i]->force_closure;
      const auto it = recorded.find(pair);
      ASSERT_NE(it, recorded.end()) << pair;
      ASSERT_LT(seen[pair], it->second.size()) << pair;
      matches_record += held == it->second[seen[pair]++];
      std::cout << pair << " " << of_pair[i]->source << ": GraspIt! "
                << (of_pair[i]->force_closure ? "force closure" : "no force closure")
                << ", physics " << (held ? "held" : "not held: " + results[i].failure) << "\n";
    }
  }
  EXPECT_GE(agree, 16) << "the physics check agrees with ε on " << agree << " of 20";
  // A verdict at the edge may flip with the floating point of another machine; not more.
  EXPECT_GE(matches_record, 19) << matches_record << " of 20 verdicts as recorded";
}

}  // namespace
}  // namespace evograsp
