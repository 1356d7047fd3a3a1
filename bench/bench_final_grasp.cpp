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

namespace fs = std::filesystem;
using namespace evograsp;

namespace {

struct Workload {
  std::unique_ptr<GraspProblem> problem;
  std::vector<double> near;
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
  const auto n = static_cast<std::size_t>(w.problem->space().size());
  const std::size_t count = w.near.size() / n;
  std::size_t i = 0;
  long fc = 0;
  for (auto _ : bench) {
    const Evaluation e = objective.evaluate(w.near.data() + (i++ % count) * n, 0);
    fc += e.legal && e.energy < 0;
    benchmark::DoNotOptimize(e);
  }
  bench.SetItemsProcessed(static_cast<int64_t>(i));
  bench.counters["force_closure_fraction"] = i ? static_cast<double>(fc) / static_cast<double>(i) : 0;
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
    benchmark::RegisterBenchmark(("FinalGrasp/" + name).c_str(),
                                 [hand = hand, object = object](benchmark::State& s) { run(s, hand, object); })
        ->UseRealTime()
        ->MinTime(2.0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
