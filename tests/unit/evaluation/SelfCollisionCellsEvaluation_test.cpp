// Skipping the self pairs that the cells prove apart must leave every evaluation as it was:
// the same legality and bit for bit the same energy, for uniform states (many fingers closed into
// each other) and near-object ones, whatever the number of threads filling the cells.
#include <gtest/gtest.h>

#include <cstring>
#include <iostream>
#include <random>

#include "core/evaluation/PreGraspEvaluator.h"
#include "core/evaluation/StateSampler.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/parallel/ThreadPool.h"
#include "support/JitteredStates.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

// max_cells 0 keeps the default; visits_before_split < 0 too.
std::unique_ptr<GraspProblem> barrettGlass(bool cells, std::size_t max_cells = 0,
                                           int visits_before_split = -1) {
  const auto models = test::resourceDir();
  GraspProblemOptions options;
  if (!cells) options.self_cells_max_amplitudes = 0;
  if (max_cells > 0) options.self_cells.max_cells = max_cells;
  if (visits_before_split >= 0) options.self_cells.visits_before_split = visits_before_split;
  auto problem =
      std::make_unique<GraspProblem>(io::loadHand(models / "hands/barrett/barrett.xml"),
                                     io::loadObject(models / "objects/glass.xml"), options);
  EXPECT_EQ(problem->selfCollisionCells() != nullptr, cells);
  return problem;
}

std::vector<Evaluation> evaluateAll(const GraspProblem& problem,
                                    const std::vector<double>& states) {
  const auto n = static_cast<std::size_t>(problem.space().size());
  std::vector<Evaluation> out(states.size() / n);
  EvaluationScratch scratch(problem);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = evaluateState(problem, states.data() + i * n, scratch);
  return out;
}

void expectIdentical(const std::vector<Evaluation>& a, const std::vector<Evaluation>& b,
                     const char* what) {
  ASSERT_EQ(a.size(), b.size());
  std::size_t legal = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].legal, b[i].legal) << what << " state " << i;
    ASSERT_EQ(std::memcmp(&a[i].energy, &b[i].energy, sizeof(double)), 0) << what << " state " << i;
    legal += a[i].legal;
  }
  std::cout << what << ": " << a.size() << " states, " << legal << " legal\n";
  EXPECT_GT(legal, a.size() / 10);
  EXPECT_LT(legal, a.size());
}

TEST(SelfCollisionCellsEvaluation, SameResultsWithAndWithoutCells) {
  const auto without = barrettGlass(false);
  const std::vector<double> uniform = sampleUniformStates(without->space(), 10000, 31);
  const std::vector<Evaluation> reference = evaluateAll(*without, uniform);
  // Near-object states with three nudged copies each, so that both self pairs and object
  // contacts straddle touching.
  const std::vector<double> near =
      test::jitteredNearStates(*without, 1000, 4, 32, {1.0, 0.005, 0.1, true});
  const std::vector<Evaluation> near_reference = evaluateAll(*without, near);
  // The default cells, and cells that split on first use (the deepest, most skipping ones).
  for (int visits : {-1, 0}) {
    SCOPED_TRACE(visits < 0 ? "default cells" : "cells split on first use");
    const auto with = barrettGlass(true, 0, visits);
    expectIdentical(evaluateAll(*with, uniform), reference, "uniform, cells filling");
    expectIdentical(evaluateAll(*with, uniform), reference, "uniform, cells filled");
    expectIdentical(evaluateAll(*with, near), near_reference, "near");
  }
}

TEST(SelfCollisionCellsEvaluation, SameResultsFromOneAndTwoThreads) {
  const auto reference_problem = barrettGlass(false);
  const std::vector<double> states = sampleUniformStates(reference_problem->space(), 20000, 33);
  const std::vector<Evaluation> reference = evaluateAll(*reference_problem, states);
  const auto n = static_cast<std::size_t>(reference_problem->space().size());
  // Fresh cells for every run, so that the threads race to fill and split them; the small
  // store also makes them race for its last cells.
  const struct {
    std::size_t max_cells;
    int visits_before_split;
    const char* name;
  } configurations[] = {{0, -1, "default cells"},
                        {0, 0, "cells split on first use"},
                        {300, 0, "300 cells split on first use"}};
  for (const auto& c : configurations) {
    for (int threads : {1, 2}) {
      const auto problem = barrettGlass(true, c.max_cells, c.visits_before_split);
      ThreadPool pool(threads);
      auto scratch = makeScratch(*problem, pool.size());
      std::vector<Evaluation> batch(states.size() / n);
      evaluateBatch(*problem, states.data(), batch.size(), batch.data(), pool, scratch);
      const std::string what = std::to_string(threads) + " thread(s), " + c.name;
      expectIdentical(batch, reference, what.c_str());
    }
  }
}

TEST(SelfCollisionCellsEvaluation, EvaluatePoseTestsEverySelfPair) {
  // Random DOFs, mostly off the eigengrasp plane (each finger on its own): evaluatePose has no
  // amplitudes, so it must not borrow a cell's proofs (say, from the DOFs' projection).
  const auto with = barrettGlass(true);
  const auto without = barrettGlass(false);
  EvaluationScratch a(*with), b(*without);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(0, 0, 2000);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int illegal = 0;
  for (int i = 0; i < 2000; ++i) {
    Eigen::VectorXd dofs(4);
    for (int d = 0; d < 4; ++d)
      dofs[d] = with->space().dofMin()[d] +
                u(rng) * (with->space().dofMax()[d] - with->space().dofMin()[d]);
    const Evaluation x = evaluatePose(*with, far, dofs, a),
                     y = evaluatePose(*without, far, dofs, b);
    ASSERT_EQ(x.legal, y.legal) << i;
    illegal += !x.legal;
  }
  EXPECT_GT(illegal, 100);
}

}  // namespace
}  // namespace evograsp
