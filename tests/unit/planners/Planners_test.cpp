// The three planners on a synthetic objective with an illegal region, where the answer is
// known and runs take milliseconds.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "core/Errors.h"
#include "core/planners/AnnealingPlanner.h"
#include "core/planners/GeneticPlanner.h"
#include "core/planners/RandomPlanner.h"
#include "support/SyntheticPlanning.h"

namespace evograsp {
namespace {

using test::BowlObjective;
using test::syntheticSpace;

class Recorder final : public PlanObserver {
 public:
  explicit Recorder(const BowlObjective* objective = nullptr) : objective_(objective) {}
  void onSnapshot(const PlanSnapshot& s) override {
    best.push_back(s.best_energy);
    if (s.elitists.size() == 2) {
      const double worst_elite = std::max(s.energies[static_cast<std::size_t>(s.elitists[0])],
                                          s.energies[static_cast<std::size_t>(s.elitists[1])]);
      for (std::size_t i = 0; i + 2 < s.energies.size(); ++i)
        elitists_ok &= worst_elite <= s.energies[i] ||
                       s.energies[static_cast<std::size_t>(s.elitists[0])] <= s.energies[i];
      elitists_ok &= s.energies[static_cast<std::size_t>(s.elitists[0])] == s.best_energy;
    }
    if (objective_)
      for (std::size_t i = 0; i < s.energies.size(); ++i)
        all_legal &=
            objective_->legal(s.population.data() + i * static_cast<std::size_t>(s.dimension));
    ++count;
  }
  std::vector<double> best;
  bool elitists_ok = true;
  bool all_legal = true;
  int count = 0;

 private:
  const BowlObjective* objective_;
};

Termination generations(long g) {
  Termination t;
  t.max_generations = g;
  return t;
}

TEST(GeneticPlanner, ConvergesWithElitismAndOnlyLegalIndividuals) {
  const SearchSpace space = syntheticSpace();
  BowlObjective objective(space);
  GeneticPlanner ga(space, objective, GeneticParameters{}, generations(300), 100.0);
  Recorder recorder(&objective);
  const PlanResult r = ga.run(3, &recorder);
  ASSERT_EQ(recorder.count, 301);
  for (std::size_t i = 1; i < recorder.best.size(); ++i)
    ASSERT_LE(recorder.best[i], recorder.best[i - 1]) << "generation " << i;
  EXPECT_TRUE(recorder.elitists_ok);
  EXPECT_TRUE(recorder.all_legal);
  EXPECT_LT(r.best.front().energy, 0.05 * recorder.best.front());
  EXPECT_LT(r.best.front().energy, 0.5);
  EXPECT_EQ(r.evaluations, 102 + 300 * 100);
  EXPECT_GT(r.illegal_repeats, 0);  // the optimum borders the forbidden box
  EXPECT_EQ(r.generations, 300);
  EXPECT_EQ(r.stop_reason, StopReason::Generations);
  ASSERT_EQ(r.curves.best.size(), 301u);
  for (std::size_t i = 0; i < r.curves.best.size(); ++i) {
    EXPECT_GE(r.curves.online[i], r.curves.offline[i] - 1e-9);  // generation best ≥ best so far
  }
  for (std::size_t i = 1; i < r.best.size(); ++i) EXPECT_LE(r.best[i - 1].energy, r.best[i].energy);
}

TEST(GeneticPlanner, SameSeedSameResultAtOneAndTwoThreads) {
  const SearchSpace space = syntheticSpace();
  BowlObjective objective(space);
  PlanResult runs[3];
  for (int t : {1, 2}) {
    GeneticParameters p;
    p.threads = t;
    runs[t] = GeneticPlanner(space, objective, p, generations(60), 100.0).run(17);
  }
  ASSERT_EQ(runs[1].best.size(), runs[2].best.size());
  for (std::size_t i = 0; i < runs[1].best.size(); ++i) {
    EXPECT_EQ(runs[1].best[i].energy, runs[2].best[i].energy);
    EXPECT_EQ(runs[1].best[i].state, runs[2].best[i].state);
  }
  EXPECT_EQ(runs[1].illegal_repeats, runs[2].illegal_repeats);
  EXPECT_EQ(runs[1].curves.online, runs[2].curves.online);
  const PlanResult other =
      GeneticPlanner(space, objective, GeneticParameters{}, generations(60), 100.0).run(18);
  EXPECT_NE(other.best.front().energy, runs[1].best.front().energy);
}

// A child that is bit for bit its parent takes the parent's energy: the objective is a function
// of the state, so evaluating it again could only give the same number. Every other child, and
// every illegal draw, is a call.
TEST(GeneticPlanner, ChildrenIdenticalToTheirParentAreNotEvaluatedAgain) {
  const SearchSpace space = syntheticSpace();
  {
    BowlObjective objective(space);
    GeneticParameters p;
    p.crossover_probability = 0;
    p.mutation_probability = 0;
    const PlanResult r = GeneticPlanner(space, objective, p, generations(50), 100.0).run(5);
    EXPECT_EQ(r.evaluations, 102 + 50 * 100);
    EXPECT_EQ(r.parent_copies, 50 * 100);
    EXPECT_EQ(objective.calls(), 102 + r.illegal_repeats);  // the initial population only
  }
  {
    BowlObjective objective(space);
    const PlanResult r =
        GeneticPlanner(space, objective, GeneticParameters{}, generations(200), 100.0).run(5);
    // With p_c = 0.8 and p_m = 0.1 on 8 genes, 0.2 * 0.9^8 = 8.6 % of children copy their
    // parent outright, and BLX-α of two equal parents adds more once the population converges.
    EXPECT_GT(r.parent_copies, 200 * 100 * 0.086 * 0.8);
    EXPECT_LT(r.parent_copies, 200 * 100 / 2);
    EXPECT_EQ(objective.calls(),
              r.evaluations - r.parent_copies - r.capped_repeats + r.illegal_repeats);
  }
}

TEST(GeneticPlanner, EvaluationBudgetIsHonoured) {
  const SearchSpace space = syntheticSpace();
  BowlObjective objective(space);
  Termination t;
  t.max_evaluations = 5000;
  const PlanResult r = GeneticPlanner(space, objective, GeneticParameters{}, t, 100.0).run(1);
  EXPECT_GE(r.evaluations, 5000);
  EXPECT_LT(r.evaluations, 5000 + 100);
  EXPECT_EQ(r.stop_reason, StopReason::Evaluations);
}

// Requests a stop from inside its own evaluations, after `stop_after` calls: how promptly a
// planner honours it is then a count, free of timing.
class StoppingObjective final : public Objective {
 public:
  StoppingObjective(const SearchSpace& space, StopToken& stop, long stop_after)
      : bowl_(space), stop_(stop), stop_after_(stop_after) {}
  const char* name() const override { return "stopping bowl"; }
  void prepare(int threads) override { bowl_.prepare(threads); }
  Evaluation evaluate(const double* s, int worker) override {
    if (bowl_.calls() + 1 == stop_after_) stop_.requestStop();
    return bowl_.evaluate(s, worker);
  }
  long calls() const { return bowl_.calls(); }

 private:
  BowlObjective bowl_;
  StopToken& stop_;
  long stop_after_;
};

TEST(GeneticPlanner, TimeLimitAndStopRequestKeepResults) {
  const SearchSpace space = syntheticSpace();
  BowlObjective slow(space, 200.0);  // 0.2 ms per evaluation: ~20 ms per generation
  Termination t;
  t.time_limit_s = 0.3;
  const PlanResult timed = GeneticPlanner(space, slow, GeneticParameters{}, t, 100.0).run(1);
  EXPECT_EQ(timed.stop_reason, StopReason::TimeLimit);
  EXPECT_GE(timed.seconds, 0.3);
  // No upper bound on the time (a loaded machine stretches it); the counts must fit the time
  // reported: every call takes at least 0.2 ms.
  EXPECT_LE(static_cast<double>(slow.calls()) * 0.2e-3, timed.seconds);
  EXPECT_FALSE(timed.best.empty());

  // A stop requested during generation g ends the run at the end of that generation at the
  // latest: far fewer calls than the 100,000 generations asked for.
  StopToken stop;
  const long stop_after = 2000;
  StoppingObjective stopping(space, stop, stop_after);
  const PlanResult stopped =
      GeneticPlanner(space, stopping, GeneticParameters{}, generations(100000), 100.0)
          .run(1, nullptr, &stop);
  EXPECT_EQ(stopped.stop_reason, StopReason::StopRequested);
  EXPECT_GE(stopping.calls(), stop_after);
  EXPECT_LT(stopping.calls(), stop_after + 1000);
  EXPECT_FALSE(stopped.best.empty());
  EXPECT_GT(stopped.generations, 0);
}

TEST(GeneticPlanner, ImpossibleParametersAreRefused) {
  const SearchSpace space = syntheticSpace();
  BowlObjective objective(space);
  const auto refuses = [&](auto&& change) {
    GeneticParameters p;
    change(p);
    EXPECT_THROW(GeneticPlanner(space, objective, p, generations(1), 100.0), InvalidArgument);
  };
  refuses([](GeneticParameters& p) { p.crossover_probability = 1.5; });
  refuses([](GeneticParameters& p) { p.mutation_probability = -0.1; });
  refuses([](GeneticParameters& p) { p.population = 101; });
  refuses([](GeneticParameters& p) { p.population = 0; });
  refuses([](GeneticParameters& p) { p.alpha = -0.5; });
  refuses([](GeneticParameters& p) { p.k_sigma = 0; });
  refuses([](GeneticParameters& p) { p.tournament_size = 4; });  // 102 is not divisible by 4
  SearchSpace narrow = syntheticSpace();
  EXPECT_THROW(narrow.setRange(0, 5, 5), InvalidArgument);
}

TEST(GeneticPlanner, NoLegalStateIsAnErrorNotAHang) {
  SearchSpace space = syntheticSpace();
  space.setRange(0, -40, 40);
  space.setRange(1, -40, 40);  // everything inside the forbidden box
  BowlObjective objective(space);
  GeneticParameters p;
  p.max_initial_attempts = 2000;
  EXPECT_THROW(GeneticPlanner(space, objective, p, generations(10), 100.0).run(1), InvalidArgument);
}

TEST(AnnealingSchedule, MatchesGraspItsDefaults) {
  // graspit-notes §7.2: T at k = 30000 and 70000, and the acceptance of ΔE = +1.
  EXPECT_NEAR(annealingTemperature(1e6, 7, 8, 30000), 9.36e-6, 0.01e-6);
  EXPECT_NEAR(annealingTemperature(1e6, 7, 8, 70000), 5.49e-7, 0.01e-7);
  EXPECT_NEAR(std::exp(-1e-6 / annealingTemperature(1e6, 7, 8, 30000)), 0.899, 1e-3);
  // Neighbour steps: median |y| 0.0031 and 90th percentile 0.31 at the start.
  Rng rng(5);
  std::vector<double> y(200001);
  const double T = annealingTemperature(1e6, 7, 8, 30000);
  for (double& v : y) {
    v = std::abs(ingberStep(T, rng));
    ASSERT_LE(v, 1.0);
  }
  std::sort(y.begin(), y.end());
  EXPECT_NEAR(y[y.size() / 2], 0.0031, 0.0003);
  EXPECT_NEAR(y[y.size() * 9 / 10], 0.31, 0.02);
}

TEST(AnnealingPlanner, RunsGraspItsStepBudgetAndImproves) {
  const SearchSpace space = syntheticSpace();
  BowlObjective objective(space);
  Recorder recorder;
  const PlanResult r =
      AnnealingPlanner(space, objective, AnnealingParameters{}, Termination{}, 100.0)
          .run(2, &recorder);
  EXPECT_EQ(r.generations, 40000);  // 70,000 − K0 = 30,000
  // GraspIt!'s start (Tx = Ty = 0) lies in the bowl's illegal box, so the run starts from the
  // first legal uniform state instead: one evaluation more than the 40,000 steps.
  EXPECT_EQ(r.evaluations, 40001);
  EXPECT_EQ(r.stop_reason, StopReason::Steps);
  EXPECT_LT(r.best.front().energy, 5.0);
  for (std::size_t i = 1; i < recorder.best.size(); ++i)
    ASSERT_LE(recorder.best[i], recorder.best[i - 1]);
  for (const ScoredState& s : r.best)
    for (int k = 0; k < space.size(); ++k) {
      ASSERT_GE(s.state[static_cast<std::size_t>(k)], space.range(k).min);
      ASSERT_LE(s.state[static_cast<std::size_t>(k)], space.range(k).max);
    }
  const PlanResult again =
      AnnealingPlanner(space, objective, AnnealingParameters{}, Termination{}, 100.0).run(2);
  EXPECT_EQ(again.best.front().state, r.best.front().state);
}

TEST(AnnealingPlanner, NeverStartsFromAStateThatCollides) {
  const SearchSpace space = syntheticSpace();
  test::NeverLegalObjective never;
  AnnealingParameters p;
  p.max_consecutive_failures = 300;
  try {
    AnnealingPlanner(space, never, p, Termination{}, 100.0).run(1);
    FAIL() << "expected an error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("start state collides"), std::string::npos) << e.what();
  }
}

TEST(AnnealingPlanner, StartsAtGraspItsDialogDefaults) {
  const SearchSpace space = syntheticSpace();
  const auto s = AnnealingPlanner::initialState(space);
  EXPECT_EQ(s[2], 350.0);
  EXPECT_EQ(s[5], M_PI / 2);
  EXPECT_EQ(s[6], -4.0);
  const auto j = AnnealingPlanner::jumps(space);
  EXPECT_EQ(j[0], 150.0);
  EXPECT_NEAR(j[3], M_PI / 5, 1e-15);
  EXPECT_EQ(j[6], 2.0);
}

TEST(RandomPlanner, EvaluatesExactlyTheSamplesAndIsThreadIndependent) {
  const SearchSpace space = syntheticSpace();
  BowlObjective objective(space);
  PlanResult runs[3];
  for (int t : {1, 2}) {
    RandomSearchParameters p;
    p.samples = 3000;
    p.threads = t;
    runs[t] = RandomPlanner(space, objective, p, Termination{}, 100.0).run(4);
  }
  EXPECT_EQ(runs[1].evaluations, 3000);
  EXPECT_GT(runs[1].illegal_repeats, 0);
  EXPECT_EQ(runs[1].best.front().state, runs[2].best.front().state);
  EXPECT_EQ(runs[1].curves.offline, runs[2].curves.offline);
}

TEST(BestList, KeepsDistinctStatesSortedAndBounded) {
  const SearchSpace space = syntheticSpace();
  BestList list(space, 100.0, 3, 0.2);
  std::vector<double> a = {100, 0, 0, 0, 0, 0, 0, 0}, near = {101, 0, 0, 0, 0, 0, 0, 0},
                      far = {-100, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(list.offer(5.0, a.data()));
  EXPECT_FALSE(list.offer(6.0, near.data()));  // close and worse
  EXPECT_TRUE(list.offer(4.0, near.data()));   // close and better: replaces
  EXPECT_EQ(list.entries().size(), 1u);
  EXPECT_TRUE(list.offer(7.0, far.data()));
  EXPECT_EQ(list.entries().size(), 2u);
  EXPECT_EQ(list.entries().front().energy, 4.0);
}

}  // namespace
}  // namespace evograsp
