// Complete final-grasp evaluations per second (approach + close + contacts + GWS + ε + ν) from
// legal near-object pre-grasps, for the Barrett and the human hand on glass and mug, one thread.
// GraspIt! does about 57 per second on this machine (graspit-results/autograsp_quality.json).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>

#include "core/evaluation/StateSampler.h"
#include "core/grasp/FinalGrasp.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/planners/FinalGraspObjective.h"

namespace fs = std::filesystem;
using namespace evograsp;

namespace {

struct Workload {
  std::unique_ptr<GraspProblem> problem;
  std::vector<double> near;

  std::size_t count() const { return near.size() / dimension(); }
  // The k-th pre-grasp, cycling.
  const double* state(std::size_t k) const { return near.data() + (k % count()) * dimension(); }

 private:
  std::size_t dimension() const { return static_cast<std::size_t>(problem->space().size()); }
};

Workload& workload(const fs::path& hand, const fs::path& object) {
  static std::map<std::string, std::unique_ptr<Workload>> cache;
  auto& slot = cache[hand.string() + "|" + object.string()];
  if (!slot) {
    slot = std::make_unique<Workload>();
    slot->problem = std::make_unique<GraspProblem>(io::loadHand(hand), io::loadObject(object));
    slot->near = sampleNearStates(*slot->problem, 200, 7);
  }
  return *slot;
}

void run(benchmark::State& bench, const fs::path& hand, const fs::path& object) {
  Workload& w = workload(hand, object);
  FinalGraspObjective objective(*w.problem);
  objective.prepare(1);
  std::size_t i = 0;
  long fc = 0;
  for (auto _ : bench) {
    const Evaluation e = objective.evaluate(w.state(i++), 0);
    fc += e.legal && e.energy < 0;
    benchmark::DoNotOptimize(e);
  }
  bench.SetItemsProcessed(static_cast<int64_t>(i));
  bench.counters["force_closure_fraction"] =
      i ? static_cast<double>(fc) / static_cast<double>(i) : 0;
}

// The phases alone, on the same pre-grasps: where the time of a complete evaluation goes.
void executePhase(benchmark::State& bench, const fs::path& hand, const fs::path& object) {
  Workload& w = workload(hand, object);
  const GraspProblem& p = *w.problem;
  EvaluationScratch scratch(p);
  Eigen::VectorXd dofs(p.hand().dofCount());
  std::size_t i = 0;
  for (auto _ : bench) {
    const double* state = w.state(i++);
    p.space().dofValues(state, dofs);
    benchmark::DoNotOptimize(
        executeGrasp(p, p.space().handPose(state), dofs, GraspExecutionOptions{}, scratch));
  }
  bench.SetItemsProcessed(static_cast<int64_t>(i));
}

void contactAndHullPhases(benchmark::State& bench, const fs::path& hand, const fs::path& object,
                          bool hull) {
  Workload& w = workload(hand, object);
  const GraspProblem& p = *w.problem;
  EvaluationScratch scratch(p);
  const std::size_t count = w.count();
  Eigen::VectorXd dofs(p.hand().dofCount());
  std::vector<ExecutedGrasp> grasps;
  std::vector<std::vector<GraspContact>> contacts;
  for (std::size_t k = 0; k < count; ++k) {
    const double* state = w.state(k);
    p.space().dofValues(state, dofs);
    grasps.push_back(
        executeGrasp(p, p.space().handPose(state), dofs, GraspExecutionOptions{}, scratch));
    contacts.push_back(findContacts(p, grasps.back().X_OH, grasps.back().X_HL, {}));
  }
  GraspWrenchSpace gws;
  const FinalGraspOptions planner = FinalGraspObjective::plannerOptions();
  std::size_t i = 0;
  double contact_sum = 0, facet_sum = 0, hull_count = 0, fc_count = 0;
  for (auto _ : bench) {
    const std::size_t k = i++ % count;
    contact_sum += static_cast<double>(contacts[k].size());
    if (hull) {
      const GraspQuality q =
          gws.evaluate(contacts[k], p.object().cog, p.object().max_radius, planner.volume);
      facet_sum += q.facet_count;
      hull_count += q.facet_count > 0;
      fc_count += q.force_closure;
      benchmark::DoNotOptimize(q);
    } else {
      benchmark::DoNotOptimize(findContacts(p, grasps[k].X_OH, grasps[k].X_HL, {}));
    }
  }
  bench.SetItemsProcessed(static_cast<int64_t>(i));
  const double runs = std::max<double>(1, static_cast<double>(i));
  bench.counters["contacts"] = contact_sum / runs;
  if (hull) {
    bench.counters["hull_fraction"] = hull_count / runs;
    bench.counters["fc_fraction"] = fc_count / runs;
    bench.counters["facets_per_hull"] = facet_sum / std::max(1.0, hull_count);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path shared = fs::path(EVOGRASP_BENCH_SHARED_DIR) / "graspit-models" / "models";
  const fs::path own = EVOGRASP_BENCH_RESOURCE_DIR;
  std::vector<std::tuple<std::string, fs::path, fs::path>> cases;
  if (fs::is_directory(shared))
    for (const char* o : {"glass", "mug"}) {
      cases.emplace_back(std::string("Barrett/") + o, shared / "robots/Barrett/Barrett.xml",
                         shared / "objects" / (std::string(o) + ".xml"));
      cases.emplace_back(std::string("HumanHand20DOF/") + o,
                         shared / "robots/HumanHand/HumanHand20DOF.xml",
                         shared / "objects" / (std::string(o) + ".xml"));
    }
  for (const char* o : {"glass", "mug"}) {
    cases.emplace_back(std::string("barrett/") + o, own / "hands/barrett/barrett.xml",
                       own / "objects" / (std::string(o) + ".xml"));
    cases.emplace_back(std::string("human/") + o, own / "hands/human/human.xml",
                       own / "objects" / (std::string(o) + ".xml"));
  }
  for (const auto& [name, hand, object] : cases)
    benchmark::RegisterBenchmark(
        ("FinalGrasp/" + name).c_str(),
        [hand = hand, object = object](benchmark::State& s) { run(s, hand, object); })
        ->UseRealTime()
        ->MinTime(2.0);
  for (const auto& [name, hand, object] : cases) {
    benchmark::RegisterBenchmark(("Phase/execute/" + name).c_str(), [hand = hand, object = object](
                                                                        benchmark::State& s) {
      executePhase(s, hand, object);
    })->MinTime(1.0);
    benchmark::RegisterBenchmark(("Phase/contacts/" + name).c_str(), [hand = hand, object = object](
                                                                         benchmark::State& s) {
      contactAndHullPhases(s, hand, object, false);
    })->MinTime(1.0);
    benchmark::RegisterBenchmark(("Phase/wrench_space/" + name).c_str(), [hand = hand,
                                                                          object = object](
                                                                             benchmark::State& s) {
      contactAndHullPhases(s, hand, object, true);
    })->MinTime(1.0);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
