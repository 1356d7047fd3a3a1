// The self-collision cells: what evaluations and GA runs gain from them (versus_none, A/B runs
// from fresh problems), and on their own what filling them costs (per cell, from
// empty) and what a lookup costs once they are filled, with how many of the self pairs they let
// legality skip. States are bench_energy's (20,000 uniform, 500 near the object); fill and lookup
// use those clear of the object, since only those look their cell up.
//
//   bench_self_cells [--benchmark_filter=versus_none]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <bitset>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "core/evaluation/PreGraspEvaluator.h"
#include "core/evaluation/StateSampler.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/planners/GeneticPlanner.h"
#include "support/ThreeAmplitudeBarrett.h"

namespace fs = std::filesystem;
using namespace evograsp;

namespace {

struct Workload {
  std::unique_ptr<GraspProblem> problem;
  std::vector<double> uniform_amplitudes, near_amplitudes;  // of states clear of the object
  // Split on first use and filled by one pass over the states (uniform, then near), for lookups.
  std::unique_ptr<SelfCollisionCells> filled;
};

std::vector<double> clearOfObject(const GraspProblem& problem, const std::vector<double>& states) {
  const auto n = static_cast<std::size_t>(problem.space().size());
  const auto b = static_cast<std::size_t>(problem.space().amplitudeCount());
  EvaluationScratch scratch(problem);
  std::vector<double> out;
  for (std::size_t i = 0; i < states.size() / n; ++i) {
    const double* state = states.data() + i * n;
    problem.space().dofValues(state, scratch.hand.dof_values);
    computeJointValues(problem.hand(), scratch.hand.dof_values, scratch.hand.joint_values);
    forwardKinematics(problem.hand(), scratch.hand);
    if (problem.collision().clearOfObject(problem.space().handPose(state), scratch.hand.X_HL,
                                          problem.distanceField(), scratch.collision))
      out.insert(out.end(), state + SearchSpace::kFirstAmplitude,
                 state + SearchSpace::kFirstAmplitude + b);
  }
  return out;
}

Workload& workload(const std::string& name, const fs::path& hand, const fs::path& object,
                   int amplitudes) {
  static std::map<std::string, std::unique_ptr<Workload>> cache;
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<Workload>();
    HandModel model = io::loadHand(hand);
    GraspProblemOptions options;
    if (amplitudes == 3) options.space = test::threeAmplitudeBarrettSpace(model);
    slot->problem =
        std::make_unique<GraspProblem>(std::move(model), io::loadObject(object), options);
    slot->uniform_amplitudes =
        clearOfObject(*slot->problem, sampleUniformStates(slot->problem->space(), 20000, 11));
    slot->near_amplitudes = clearOfObject(*slot->problem, sampleNearStates(*slot->problem, 500, 7));
    const GraspProblem& p = *slot->problem;
    SelfCollisionCellsOptions split_at_once;
    split_at_once.visits_before_split = 0;
    slot->filled =
        std::make_unique<SelfCollisionCells>(p.hand(), p.space(), p.collision(), split_at_once);
    SelfCollisionCellsScratch scratch(p.hand());
    const auto b = static_cast<std::size_t>(p.space().amplitudeCount());
    for (const auto* states : {&slot->uniform_amplitudes, &slot->near_amplitudes})
      for (std::size_t i = 0; i < states->size() / b; ++i)
        slot->filled->clearPairs(states->data() + i * b, scratch);
  }
  return *slot;
}

const std::vector<double>& amplitudesOf(const Workload& w, bool near) {
  return near ? w.near_amplitudes : w.uniform_amplitudes;
}

// Fresh cells each iteration, every state looked up once: the cost of filling from empty. The
// cells split on first use, so this is the deepest (and costliest) the states can make them.
void fill(benchmark::State& bench, const Workload& w, bool near) {
  SelfCollisionCellsOptions options;
  options.visits_before_split = 0;
  const GraspProblem& p = *w.problem;
  const std::vector<double>& amplitudes = amplitudesOf(w, near);
  const auto b = static_cast<std::size_t>(p.space().amplitudeCount());
  const std::size_t count = amplitudes.size() / b;
  SelfCollisionCellsScratch scratch(p.hand());
  std::size_t cells = 0, fills = 0, skipped = 0, bytes = 0;
  double seconds = 0.0;
  for (auto _ : bench) {
    const auto start = std::chrono::steady_clock::now();
    const SelfCollisionCells fresh(p.hand(), p.space(), p.collision(), options);
    for (std::size_t i = 0; i < count; ++i)
      skipped += std::bitset<64>(fresh.clearPairs(amplitudes.data() + i * b, scratch)).count();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cells += fresh.cellsUsed();
    fills += fresh.fills();
    bytes = fresh.bytes();
  }
  const double iterations = static_cast<double>(bench.iterations());
  bench.SetItemsProcessed(static_cast<int64_t>(bench.iterations() * count));
  bench.counters["states"] = static_cast<double>(count);
  bench.counters["cells"] = static_cast<double>(cells) / iterations;
  bench.counters["filled"] = static_cast<double>(fills) / iterations;
  bench.counters["us_per_fill"] =
      1e6 * seconds / static_cast<double>(std::max<std::size_t>(1, fills));
  bench.counters["self_pairs"] = static_cast<double>(p.collision().selfPairs().size());
  bench.counters["skipped_per_state"] =
      static_cast<double>(skipped) / (iterations * static_cast<double>(count));
  bench.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

// Lookups in filled cells: what a state costs once its cell exists.
void lookup(benchmark::State& bench, const Workload& w, bool near) {
  const GraspProblem& p = *w.problem;
  const std::vector<double>& amplitudes = amplitudesOf(w, near);
  const auto b = static_cast<std::size_t>(p.space().amplitudeCount());
  const std::size_t count = amplitudes.size() / b;
  SelfCollisionCellsScratch scratch(p.hand());
  const SelfCollisionCells& cells = *w.filled;
  std::size_t i = 0, skipped = 0;
  for (auto _ : bench) {
    const std::uint64_t clear = cells.clearPairs(amplitudes.data() + (i % count) * b, scratch);
    skipped += std::bitset<64>(clear).count();
    ++i;
  }
  bench.SetItemsProcessed(static_cast<int64_t>(i));
  bench.counters["skipped_per_state"] = static_cast<double>(skipped) / static_cast<double>(i);
  bench.counters["cells"] = static_cast<double>(cells.cellsUsed());
}

// evaluateState with and without cells, from fresh problems, in alternating blocks of the same
// states so that the machine's drift hits both alike: the first pass (cells filling) and the
// second. Reports totals per evaluation and the median ratio of the paired blocks.
void versusNone(benchmark::State& bench, const fs::path& hand, const fs::path& object, bool near) {
  GraspProblemOptions off;
  off.self_cells_max_amplitudes = 0;
  const GraspProblem without(io::loadHand(hand), io::loadObject(object), off);
  const GraspProblem with(io::loadHand(hand), io::loadObject(object));
  const std::vector<double> states =
      near ? sampleNearStates(without, 500, 7) : sampleUniformStates(without.space(), 20000, 11);
  const auto n = static_cast<std::size_t>(without.space().size());
  const std::size_t count = states.size() / n, block = near ? 1000 : 5000;
  const std::size_t per_pass = near ? 30000 : 150000;  // about one bench_energy run
  EvaluationScratch scratch_without(without), scratch_with(with);
  double sink = 0.0;
  const auto time = [&](const GraspProblem& p, EvaluationScratch& s, std::size_t from) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = from; i < from + block; ++i)
      sink += evaluateState(p, states.data() + (i % count) * n, s).legal;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  for (auto _ : bench) {
    for (const char* pass : {"first", "second"}) {
      std::vector<double> ratios;
      double total_without = 0.0, total_with = 0.0;
      for (std::size_t from = 0; from < per_pass; from += block) {
        const double a = time(without, scratch_without, from);
        const double b = time(with, scratch_with, from);
        total_without += a;
        total_with += b;
        ratios.push_back(b / a);
      }
      std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
      const std::string prefix = pass;
      bench.counters[prefix + "_us_without"] = 1e6 * total_without / per_pass;
      bench.counters[prefix + "_us_with"] = 1e6 * total_with / per_pass;
      bench.counters[prefix + "_median_ratio"] = ratios[ratios.size() / 2];
    }
  }
  benchmark::DoNotOptimize(sink);
}

// GA runs (thesis defaults, 1,500 generations, one thread) with and without cells, from fresh
// problems, alternating; the plans must be identical. Reports the median of the paired ratios.
void gaVersusNone(benchmark::State& bench, const fs::path& hand, const fs::path& object) {
  const auto plan = [&](bool cells, double& seconds) {
    GraspProblemOptions options;
    if (!cells) options.self_cells_max_amplitudes = 0;
    const GraspProblem problem(io::loadHand(hand), io::loadObject(object), options);
    ContactEnergyObjective objective(problem);
    Termination termination;
    termination.max_generations = 1500;
    GeneticPlanner planner(problem.space(), objective, GeneticParameters{}, termination,
                           problem.object().max_radius);
    const auto start = std::chrono::steady_clock::now();
    PlanResult result = planner.run(1);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  for (auto _ : bench) {
    std::vector<double> ratios;
    double total_without = 0.0, total_with = 0.0;
    for (int pair = 0; pair < 4; ++pair) {
      double without = 0.0, with = 0.0;
      const PlanResult a = plan(false, without), b = plan(true, with);
      bool same = a.evaluations == b.evaluations && a.best.size() == b.best.size();
      for (std::size_t i = 0; same && i < a.best.size(); ++i)
        same = a.best[i].energy == b.best[i].energy && a.best[i].state == b.best[i].state;
      if (!same) bench.SkipWithError("plans with and without cells differ");
      total_without += without;
      total_with += with;
      ratios.push_back(with / without);
    }
    std::sort(ratios.begin(), ratios.end());
    bench.counters["s_without"] = total_without / 4;
    bench.counters["s_with"] = total_with / 4;
    bench.counters["median_ratio"] = 0.5 * (ratios[1] + ratios[2]);
  }
}

void registerAll() {
  const fs::path shared = fs::path(EVOGRASP_BENCH_SHARED_DIR) / "graspit-models" / "models";
  if (!fs::is_directory(shared)) {
    std::cerr << "GraspIt! models not found beside the checkout; nothing to benchmark\n";
    return;
  }
  const fs::path hand = shared / "robots/Barrett/Barrett.xml";
  const fs::path object = shared / "objects/glass.xml";
  for (bool near : {false, true})
    benchmark::RegisterBenchmark(
        ("SelfCells/Barrett/glass" + std::string(near ? "/near" : "/uniform") + "/versus_none")
            .c_str(),
        [=](benchmark::State& s) { versusNone(s, hand, object, near); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
  benchmark::RegisterBenchmark("SelfCells/Barrett/glass/ga/versus_none",
                               [=](benchmark::State& s) { gaVersusNone(s, hand, object); })
      ->Iterations(1)
      ->Unit(benchmark::kSecond)
      ->UseRealTime();
  for (int amplitudes : {2, 3}) {
    const std::string name = "Barrett" + std::string(amplitudes == 3 ? "3EG" : "") + "/glass";
    for (bool near : {false, true}) {
      const std::string states = near ? "/near" : "/uniform";
      benchmark::RegisterBenchmark(
          ("SelfCells/" + name + states + "/fill").c_str(),
          [=](benchmark::State& s) { fill(s, workload(name, hand, object, amplitudes), near); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      benchmark::RegisterBenchmark(
          ("SelfCells/" + name + states + "/lookup").c_str(),
          [=](benchmark::State& s) { lookup(s, workload(name, hand, object, amplitudes), near); })
          ->UseRealTime();
    }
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
