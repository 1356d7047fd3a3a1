// Planner throughput: GA generations (population 100, thesis defaults) at 1 and 2 threads on
// Barrett + glass, to show how the parallel population evaluation scales. Each iteration runs
// a fresh 20-generation plan from the same seed, so the work is identical at every thread count.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <thread>

#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/planners/GeneticPlanner.h"

namespace fs = std::filesystem;
using namespace evograsp;

namespace {

const GraspProblem& problem() {
  static const std::unique_ptr<GraspProblem> p = [] {
    const fs::path shared = fs::path(EVOGRASP_BENCH_SHARED_DIR) / "graspit-models" / "models";
    const fs::path resources = EVOGRASP_BENCH_RESOURCE_DIR;
    const bool graspit = fs::is_directory(shared);
    return std::make_unique<GraspProblem>(
        io::loadHand(graspit ? shared / "robots/Barrett/Barrett.xml"
                             : resources / "hands/barrett/barrett.xml"),
        io::loadObject(graspit ? shared / "objects/glass.xml" : resources / "objects/glass.xml"));
  }();
  return *p;
}

void GeneticPlan(benchmark::State& state) {
  const GraspProblem& p = problem();
  ContactEnergyObjective objective(p);
  GeneticParameters params;
  params.threads = static_cast<int>(state.range(0));
  Termination t;
  t.max_generations = 20;
  long evaluations = 0, generations = 0;
  for (auto _ : state) {
    const PlanResult r = GeneticPlanner(p.space(), objective, params, t, p.object().max_radius).run(5);
    evaluations += r.evaluations;
    generations += r.generations;
  }
  state.SetItemsProcessed(evaluations);
  state.counters["generations_per_s"] =
      benchmark::Counter(static_cast<double>(generations), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(GeneticPlan)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_MAIN();
