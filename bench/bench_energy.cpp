// Evaluations per second of the planner's inner loop (pose + FK + legality + Q_pre), for
// uniform random states and for legal states touching the object, on one thread and on all;
// near_blocks16 repeats the near rate with the data in cache (see docs/evaluation-speed.md).
// EnergyLive/... are the same rates with live contacts (one per link at its closest point to the
// object, GraspIt!'s CONTACT_LIVE) instead of the hand file's virtual contacts.
// GraspIt!'s own rates on this machine are in graspit-results/throughput.json.
//
//   bench_energy [--benchmark_filter=Barrett/glass]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "core/evaluation/PreGraspEvaluator.h"
#include "core/evaluation/StateSampler.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/parallel/ThreadPool.h"

namespace fs = std::filesystem;
using namespace evograsp;

namespace {

struct Workload {
  std::unique_ptr<GraspProblem> problem;
  std::vector<double> uniform;  // 20,000 states, as in throughput.json
  std::vector<double> near;     // 500 legal near-object states, cycled
};

// Problems are expensive to build; each (hand, object) is built once for all its benchmarks.
Workload& workload(const fs::path& hand, const fs::path& object, ContactMode contacts) {
  static std::map<std::string, std::unique_ptr<Workload>> cache;
  auto& slot = cache[hand.string() + "|" + object.string() + "|" + contactModeName(contacts)];
  if (!slot) {
    slot = std::make_unique<Workload>();
    GraspProblemOptions options;
    options.contacts = contacts;
    slot->problem =
        std::make_unique<GraspProblem>(io::loadHand(hand), io::loadObject(object), options);
    slot->uniform = sampleUniformStates(slot->problem->space(), 20000, 11);
    slot->near = sampleNearStates(*slot->problem, 500, 7);
  }
  return *slot;
}

// `block` > 0 (one thread only) cycles through `block` consecutive states 32 times before moving
// on to the next `block`: few enough that what their evaluations read stays in the core's 1 MB
// L2. Every state is still evaluated as often, and each evaluation is of another state than the
// one before, so the work is the same as in the full cycle; the difference is the time spent
// waiting for memory, which near contact is most of it.
void run(benchmark::State& bench, const fs::path& hand, const fs::path& object, bool near,
         int threads, std::size_t block = 0, ContactMode contacts = ContactMode::Preset) {
  Workload& w = workload(hand, object, contacts);
  const GraspProblem& problem = *w.problem;
  const std::vector<double>& states = near ? w.near : w.uniform;
  const auto stride = static_cast<std::size_t>(problem.space().size());
  const std::size_t count = states.size() / stride;
  constexpr std::size_t kPasses = 32;
  std::size_t legal = 0, evaluated = 0;
  double checksum = 0;
  if (threads == 1) {
    EvaluationScratch scratch(problem);
    std::size_t i = 0;
    for (auto _ : bench) {
      const std::size_t k =
          block > 0 ? (i / (kPasses * block) * block + i % block) % count : i % count;
      const Evaluation e = evaluateState(problem, states.data() + k * stride, scratch);
      legal += e.legal;
      if (e.legal) checksum += e.energy;
      ++i;
    }
    evaluated = i;
  } else {
    ThreadPool pool(threads);
    auto scratch = makeScratch(problem, pool.size());
    std::vector<Evaluation> results(count);
    for (auto _ : bench) {
      evaluateBatch(problem, states.data(), count, results.data(), pool, scratch);
      for (const Evaluation& e : results) legal += e.legal;
      evaluated += count;
    }
  }
  benchmark::DoNotOptimize(checksum);
  bench.SetItemsProcessed(static_cast<int64_t>(evaluated));
  bench.counters["legal_fraction"] = evaluated ? static_cast<double>(legal) / evaluated : 0.0;
  bench.counters["threads"] = threads;
}

void registerAll() {
  const fs::path shared = fs::path(EVOGRASP_BENCH_SHARED_DIR) / "graspit-models" / "models";
  const fs::path resources = EVOGRASP_BENCH_RESOURCE_DIR;
  struct Hand {
    std::string name;
    fs::path file;
  };
  std::vector<std::pair<Hand, std::vector<fs::path>>> cases;
  if (fs::is_directory(shared)) {
    const std::vector<fs::path> objects = {shared / "objects/glass.xml", shared / "objects/mug.xml",
                                           shared / "objects/flask.xml"};
    cases.push_back({{"Barrett", shared / "robots/Barrett/Barrett.xml"}, objects});
    cases.push_back({{"HumanHand20DOF", shared / "robots/HumanHand/HumanHand20DOF.xml"}, objects});
  } else {
    std::cerr << "GraspIt! models not found beside the checkout; benchmarking built-ins only\n";
  }
  const std::vector<fs::path> own = {resources / "objects/glass.xml",
                                     resources / "objects/mug.xml"};
  cases.push_back({{"barrett", resources / "hands/barrett/barrett.xml"}, own});
  cases.push_back({{"human", resources / "hands/human/human.xml"}, own});

  const int all = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (const auto& [hand, objects] : cases)
    for (const auto& object : objects)
      for (bool near : {false, true})
        for (int threads : all > 1 ? std::vector<int>{1, all} : std::vector<int>{1}) {
          const std::string name = "Energy/" + hand.name + "/" + object.stem().string() + "/" +
                                   (near ? "near" : "uniform") +
                                   "/threads:" + std::to_string(threads);
          benchmark::RegisterBenchmark(
              name.c_str(), [=](benchmark::State& s) { run(s, hand.file, object, near, threads); })
              ->UseRealTime()
              ->MinTime(threads == 1 ? 1.0 : 2.0);
        }
  for (const auto& [hand, objects] : cases)
    for (const auto& object : objects)
      for (bool near : {false, true})
        for (int threads : all > 1 ? std::vector<int>{1, all} : std::vector<int>{1}) {
          const std::string name = "EnergyLive/" + hand.name + "/" + object.stem().string() + "/" +
                                   (near ? "near" : "uniform") +
                                   "/threads:" + std::to_string(threads);
          benchmark::RegisterBenchmark(name.c_str(),
                                       [=](benchmark::State& s) {
                                         run(s, hand.file, object, near, threads, 0,
                                             ContactMode::Live);
                                       })
              ->UseRealTime()
              ->MinTime(threads == 1 ? 1.0 : 2.0);
        }
  // The cache-warm counterpart of the near rates, for the hands the targets name.
  for (const auto& [hand, objects] : cases) {
    if (hand.name != "Barrett" && hand.name != "HumanHand20DOF") continue;
    const fs::path glass = objects.front();
    if (glass.stem() != "glass") continue;
    const std::string name = "Energy/" + hand.name + "/glass/near_blocks16/threads:1";
    benchmark::RegisterBenchmark(
        name.c_str(), [=](benchmark::State& s) { run(s, hand.file, glass, true, 1, 16); })
        ->UseRealTime()
        ->MinTime(1.0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
