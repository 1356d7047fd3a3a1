// The one planner interface: the factory, the request, the snapshots' curve points, the evo
// planner on a synthetic problem, and the guided final energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "core/Errors.h"
#include "core/planners/EvoPlanner.h"
#include "core/planners/FinalGraspObjective.h"
#include "core/planners/Planning.h"
#include "support/SyntheticPlanning.h"

namespace evograsp {
namespace {

using test::BowlObjective;
using test::syntheticSpace;

// Collects every snapshot's curve points, so they can be compared with the result's curves.
class CurveCollector final : public PlanObserver {
 public:
  void onSnapshot(const PlanSnapshot& s) override {
    for (const CurvePoint& p : s.new_points) curves.append(p);
    ++snapshots;
    best_sizes_ok &= !s.best.empty() && s.best.front().energy == s.best_energy;
    for (std::size_t i = 1; i < s.best.size(); ++i)
      best_sizes_ok &= s.best[i - 1].energy <= s.best[i].energy;
  }
  PerformanceCurves curves;
  int snapshots = 0;
  bool best_sizes_ok = true;
};

// A small budget for each planner, so that every one runs in milliseconds.
PlanRequest smallRequest(const std::string& planner) {
  PlanRequest r;
  r.planner = planner;
  r.seed = 5;
  r.genetic.population = 20;
  r.termination.max_generations = 15;
  r.annealing.max_steps = r.annealing.k0 + 3000;
  r.random_search.samples = 2000;
  r.evo.chains = 8;
  r.evo.steps = 400;
  r.evo.epoch_steps = 50;
  if (planner == "evo") r.termination.max_generations = 0;
  return r;
}

TEST(PlannerFactory, EveryPlannerRunsThroughIt) {
  const SearchSpace space = syntheticSpace();
  for (const std::string& name : plannerNames()) {
    BowlObjective bowl(space);
    const auto planner = makePlanner(smallRequest(name), space, bowl, 100.0);
    CurveCollector observer;
    const PlanResult r = planner->run(5, &observer);
    EXPECT_EQ(r.planner, name);
    ASSERT_FALSE(r.best.empty()) << name;
    for (const ScoredState& s : r.best) EXPECT_TRUE(bowl.legal(s.state.data())) << name;
    EXPECT_GT(r.evaluations, 0) << name;
    EXPECT_GT(observer.snapshots, 1) << name;
    EXPECT_TRUE(observer.best_sizes_ok) << name;
    // The snapshots carry exactly the curves the planner records, nothing rebuilt.
    EXPECT_EQ(observer.curves.evaluations, r.curves.evaluations) << name;
    EXPECT_EQ(observer.curves.best, r.curves.best) << name;
    EXPECT_EQ(observer.curves.online, r.curves.online) << name;
    EXPECT_EQ(observer.curves.offline, r.curves.offline) << name;
  }
  EXPECT_EQ(plannerNames().front(), "evo");
}

TEST(PlannerFactory, SameAsConstructingThePlannerDirectly) {
  const SearchSpace space = syntheticSpace();
  BowlObjective a(space), b(space);
  PlanRequest request = smallRequest("ga");
  const PlanResult through = makePlanner(request, space, a, 100.0)->run(request.seed);
  GeneticParameters p;
  p.population = 20;
  Termination t;
  t.max_generations = 15;
  const PlanResult direct = GeneticPlanner(space, b, p, t, 100.0).run(request.seed);
  ASSERT_EQ(through.best.size(), direct.best.size());
  for (std::size_t i = 0; i < direct.best.size(); ++i) {
    EXPECT_EQ(through.best[i].energy, direct.best[i].energy);
    EXPECT_EQ(through.best[i].state, direct.best[i].state);
  }
  EXPECT_EQ(through.curves.best, direct.curves.best);
}

TEST(PlannerFactory, UnknownNamesAndImpossibleValuesAreRefusedByName) {
  const SearchSpace space = syntheticSpace();
  BowlObjective bowl(space);
  const auto message = [&](PlanRequest r) {
    try {
      makePlanner(r, space, bowl, 100.0);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  PlanRequest r;
  r.planner = "hill";
  EXPECT_NE(message(r).find("'hill'"), std::string::npos) << message(r);
  r = PlanRequest{};
  r.energy = "fancy";
  EXPECT_NE(message(r).find("'fancy'"), std::string::npos);
  r = PlanRequest{};
  r.evo.chains = 0;
  EXPECT_NE(message(r).find("chain"), std::string::npos);
  r = PlanRequest{};
  r.evo.selection_fraction = 0.9;
  EXPECT_NE(message(r).find("selection fraction"), std::string::npos);
  r = PlanRequest{};
  r.final_stage.count = -1;
  EXPECT_NE(message(r).find("final grasps"), std::string::npos);
  r = PlanRequest{};
  r.termination.time_limit_s = -1;
  EXPECT_NE(message(r).find("negative"), std::string::npos);
}

TEST(EvoPlanner, FindsTheBowlsMinimumBesideTheIllegalBox) {
  const SearchSpace space = syntheticSpace();
  BowlObjective bowl(space);
  const EvoParameters p;  // 16 chains of 5,000 steps
  const PlanResult r = EvoPlanner(space, bowl, p, {}, 100.0).run(3);
  ASSERT_FALSE(r.best.empty());
  EXPECT_LT(r.best.front().energy, 0.5);  // SA's own test asks for 5 on this bowl
  EXPECT_EQ(r.stop_reason, StopReason::Steps);
  EXPECT_EQ(r.generations, 50);  // 5,000 steps in epochs of 100
  // The best so far never rises.
  for (std::size_t i = 1; i < r.curves.best.size(); ++i)
    EXPECT_LE(r.curves.best[i], r.curves.best[i - 1]);
}

// The bowl's minimum sits beside the illegal box, where about one in twenty of GraspIt!'s steps
// collides; chains asked for 99 % legal neighbours shrink their steps in the second half, collide
// far less there and still find the minimum.
TEST(EvoPlanner, AdaptedStepsCollideLessNearTheIllegalRegion) {
  const SearchSpace space = syntheticSpace();
  PlanResult runs[2];
  for (const bool adapt : {false, true}) {
    BowlObjective bowl(space);
    EvoParameters p;
    p.legal_target = adapt ? 0.99 : 0.0;
    runs[adapt] = EvoPlanner(space, bowl, p, {}, 100.0).run(3);
  }
  const PlanResult &fixed = runs[0], &adapted = runs[1];
  EXPECT_EQ(adapted.generations, fixed.generations);
  EXPECT_LT(adapted.illegal_repeats, fixed.illegal_repeats * 3 / 4)
      << "fixed " << fixed.illegal_repeats << ", adapted " << adapted.illegal_repeats;
  ASSERT_FALSE(adapted.best.empty());
  EXPECT_LT(adapted.best.front().energy, 0.5);
  // Adaptation only starts half-way: the first half of both runs is the same run.
  const std::size_t half = fixed.curves.best.size() / 2;
  for (std::size_t i = 0; i < half; ++i)
    EXPECT_EQ(adapted.curves.best[i], fixed.curves.best[i]) << "curve point " << i;
}

TEST(EvoPlanner, SameSeedSameResultAtOneAndTwoThreads) {
  const SearchSpace space = syntheticSpace();
  PlanResult runs[3];
  for (int threads : {1, 2}) {
    BowlObjective bowl(space);
    EvoParameters p;
    p.chains = 6;
    p.steps = 300;
    p.epoch_steps = 40;
    p.threads = threads;
    runs[threads] = EvoPlanner(space, bowl, p, {}, 100.0).run(11);
  }
  ASSERT_EQ(runs[1].best.size(), runs[2].best.size());
  for (std::size_t i = 0; i < runs[1].best.size(); ++i) {
    EXPECT_EQ(runs[1].best[i].energy, runs[2].best[i].energy);
    EXPECT_EQ(runs[1].best[i].state, runs[2].best[i].state);
  }
  EXPECT_EQ(runs[1].evaluations, runs[2].evaluations);
  EXPECT_EQ(runs[1].illegal_repeats, runs[2].illegal_repeats);
  EXPECT_EQ(runs[1].curves.best, runs[2].curves.best);
}

// After each selection the worst chains stand where the best ones stood.
TEST(EvoPlanner, SelectionMovesTheWorstChainsOntoTheBest) {
  const SearchSpace space = syntheticSpace();
  BowlObjective bowl(space);
  EvoParameters p;
  p.chains = 8;
  p.steps = 200;
  p.epoch_steps = 50;
  p.selection_fraction = 0.25;
  p.selection_start = 0.0;
  struct Check final : PlanObserver {
    void onSnapshot(const PlanSnapshot& s) override {
      if (s.generation == 0) return;
      // Two of eight chains were copied: every state of the worst two appears twice.
      std::vector<double> e = s.energies;
      std::sort(e.begin(), e.end());
      int duplicated = 0;
      for (std::size_t i = 1; i < e.size(); ++i) duplicated += e[i] == e[i - 1];
      ok &= duplicated >= 2;
      ok &= s.elitists.size() == 2 &&
            s.energies[static_cast<std::size_t>(s.elitists[0])] == e.front();
    }
    bool ok = true;
  } check;
  EvoPlanner(space, bowl, p, {}, 100.0).run(2, &check);
  EXPECT_TRUE(check.ok);

  // With no selection the chains are independent annealers: no copies at all.
  BowlObjective again(space);
  p.selection_fraction = 0;
  struct NoCopies final : PlanObserver {
    void onSnapshot(const PlanSnapshot& s) override {
      std::vector<double> e = s.energies;
      std::sort(e.begin(), e.end());
      ok &= std::adjacent_find(e.begin(), e.end()) == e.end();
    }
    bool ok = true;
  } independent;
  EvoPlanner(space, again, p, {}, 100.0).run(2, &independent);
  EXPECT_TRUE(independent.ok);
}

// From the start of selection only `late_chains` chains go on.
TEST(EvoPlanner, LateChainsAreTheBestOnesAndOnlyThey) {
  const SearchSpace space = syntheticSpace();
  BowlObjective bowl(space);
  EvoParameters p;
  p.chains = 8;
  p.late_chains = 3;
  p.steps = 400;
  p.epoch_steps = 50;
  p.selection_start = 0.5;
  struct Sizes final : PlanObserver {
    void onSnapshot(const PlanSnapshot& s) override { sizes.push_back(s.energies.size()); }
    std::vector<std::size_t> sizes;
  } observer;
  const PlanResult r = EvoPlanner(space, bowl, p, {}, 100.0).run(4, &observer);
  ASSERT_EQ(observer.sizes.size(), 9u);  // the start and 8 epochs
  for (std::size_t e = 0; e < observer.sizes.size(); ++e)
    EXPECT_EQ(observer.sizes[e], e < 4 ? 8u : 3u) << "epoch " << e;
  // Fewer chains take fewer steps: 8 × 200 + 3 × 200 legal steps at most, plus the starts.
  EXPECT_LE(r.evaluations, 8 + 8 * 200 + 3 * 200);
  p.late_chains = 9;
  EXPECT_THROW(EvoPlanner(space, bowl, p, {}, 100.0), InvalidArgument);
}

TEST(EvoPlanner, StopRequestAndLimitsKeepWhatWasFound) {
  const SearchSpace space = syntheticSpace();
  BowlObjective slow(space, 50.0);
  EvoParameters p;
  p.chains = 4;
  p.steps = 1000000;
  StopToken stop;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop.requestStop();
  });
  const PlanResult r = EvoPlanner(space, slow, p, {}, 100.0).run(1, nullptr, &stop);
  stopper.join();
  EXPECT_EQ(r.stop_reason, StopReason::StopRequested);
  EXPECT_FALSE(r.best.empty());

  BowlObjective bowl(space);
  Termination t;
  t.max_generations = 3;
  const PlanResult epochs = EvoPlanner(space, bowl, EvoParameters{}, t, 100.0).run(1);
  EXPECT_EQ(epochs.generations, 3);
  EXPECT_EQ(epochs.stop_reason, StopReason::Generations);
}

TEST(EvoPlanner, NoLegalStateIsAnErrorNotAHang) {
  const SearchSpace space = syntheticSpace();
  test::NeverLegalObjective never;
  EvoParameters p;
  p.max_initial_attempts = 500;
  try {
    EvoPlanner(space, never, p, {}, 100.0).run(1);
    FAIL() << "expected an error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("no legal state"), std::string::npos) << e.what();
  }
}

TEST(GuidedFinalEnergy, EveryForceClosureGraspRanksBeforeEveryOther) {
  GraspQuality closure;
  closure.force_closure = true;
  GraspQuality open;  // ε = −1
  // The weakest force closure against the best possible open grasp.
  closure.epsilon = 1e-9;
  closure.volume = 1e-12;
  EXPECT_LT(guidedFinalEnergy(closure, 1000.0, 0.0), guidedFinalEnergy(open, 0.0, 0.0));
  closure.epsilon = 0.3;
  closure.volume = 0.2;
  EXPECT_DOUBLE_EQ(guidedFinalEnergy(closure, 5.0, 0.0), -(100 * 0.3 + 30 * 0.2));
  // Open grasps: less contact energy and a smaller closure gap both score better, and a grasp
  // that touches (any finite gap) never scores worse than one that touches nothing.
  EXPECT_LT(guidedFinalEnergy(open, 10.0, 0.5), guidedFinalEnergy(open, 20.0, 0.5));
  EXPECT_LT(guidedFinalEnergy(open, 10.0, 0.1), guidedFinalEnergy(open, 10.0, 0.5));
  EXPECT_LE(guidedFinalEnergy(open, 10.0, 50.0),
            guidedFinalEnergy(open, 10.0, std::numeric_limits<double>::infinity()));
  EXPECT_GE(guidedFinalEnergy(open, 0.0, 0.0), 0.0);
}

TEST(GuidedFinalEnergy, ClosureGapIsTheDistanceToTheWrenchHull) {
  // Unit wrenches along ±x1..±x6 surround the origin; shifted by 0.5 along x0 they miss it by
  // exactly 0.5 minus nothing: the hull's nearest point is the face centre (0.5, 0, ...).
  std::vector<Vector6d> around;
  for (int k = 0; k < 6; ++k)
    for (double sign : {-1.0, 1.0}) around.push_back(sign * Vector6d::Unit(k));
  EXPECT_EQ(closureGap(around), 0.0);
  std::vector<Vector6d> shifted;
  for (const Vector6d& w : around) shifted.push_back(w + 1.5 * Vector6d::Unit(0));
  EXPECT_NEAR(closureGap(shifted), 0.5, 1e-9);
  EXPECT_EQ(closureGap({}), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace evograsp
