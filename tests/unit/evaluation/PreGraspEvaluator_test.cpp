// The evaluator's fast path (culling, distance field) against exact computations: FCL-style
// collision of every pair with no culling, and brute-force closest points.
#include "core/evaluation/PreGraspEvaluator.h"

#include <gtest/gtest.h>

#include <random>

#include "core/energy/ContactEnergy.h"
#include "core/evaluation/StateSampler.h"
#include "core/geometry/ClosestPoint.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/parallel/ThreadPool.h"
#include "support/JitteredStates.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

// Shared problems: building one takes a moment, and every test only reads it.
const GraspProblem& barrettGlass() {
  static const GraspProblem problem = [] {
    const auto models = test::resourceDir();
    return GraspProblem(io::loadHand(models / "hands/barrett/barrett.xml"),
                        io::loadObject(models / "objects/glass.xml"));
  }();
  return problem;
}

const GraspProblem& humanMug() {
  static const GraspProblem problem = [] {
    const auto models = test::resourceDir();
    return GraspProblem(io::loadHand(models / "hands/human/human.xml"),
                        io::loadObject(models / "objects/mug.xml"));
  }();
  return problem;
}

double bruteForceEnergy(const GraspProblem& p, const Eigen::Isometry3d& X_OH,
                        const std::vector<Eigen::Isometry3d>& X_HL) {
  double sum = 0;
  for (const VirtualContact& c : p.hand().virtual_contacts) {
    const Eigen::Isometry3d X_OL = X_OH * X_HL[static_cast<std::size_t>(c.link)];
    const Eigen::Vector3d point = X_OL * c.p_L;
    const Eigen::Vector3d normal = X_OL.linear() * c.n_L;
    const Eigen::Vector3d delta = closestPointBruteForce(p.object().mesh, point).point - point;
    const double d = delta.norm();
    sum += d + 50.0 * (1.0 - (d > 0 ? normal.dot(delta) / d : 0.0));
  }
  return sum / static_cast<double>(p.hand().virtual_contacts.size());
}

void crossCheck(const GraspProblem& p, std::size_t base, std::size_t copies) {
  // Copies nudged by up to a few mm / degrees, so that about half of them cross the surface:
  // the regime where culling is most likely to be wrong.
  const std::vector<double> states =
      test::jitteredNearStates(p, base, copies, 42, {1.5, 0.01, 0.05, false});
  const auto n = static_cast<std::size_t>(p.space().size());
  const std::size_t count = states.size() / n;
  EvaluationScratch scratch(p);
  std::size_t legal = 0;
  double worst = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double* s = states.data() + i * n;
    const Evaluation fast = evaluateState(p, s, scratch);
    const Eigen::Isometry3d X_OH = p.space().handPose(s);
    const CollisionReport exact = p.collision().report(X_OH, scratch.hand.X_HL, scratch.collision);
    ASSERT_EQ(fast.legal, !exact.any()) << "state " << i;
    if (!fast.legal) continue;
    ++legal;
    if (i % 4 == 0) {  // brute-force closest points are slow; a quarter is plenty
      const double reference = bruteForceEnergy(p, X_OH, scratch.hand.X_HL);
      ASSERT_NEAR(fast.energy, reference, 1e-3 * reference) << "state " << i;
      worst = std::max(worst, std::abs(fast.energy - reference) / reference);
    }
  }
  std::cout << p.hand().name << "/" << p.object().name << ": " << count << " states, " << legal
            << " legal, largest relative energy error " << worst << "\n";
  // Both outcomes must be well represented, or the check proves little.
  EXPECT_GT(legal, count / 5);
  EXPECT_LT(legal, count - count / 5);
}

TEST(PreGraspEvaluator, FastPathAgreesWithExactChecksNearTheObjectBarrett) {
  crossCheck(barrettGlass(), 1000, 5);
}

TEST(PreGraspEvaluator, FastPathAgreesWithExactChecksNearTheObjectHuman) {
  crossCheck(humanMug(), 1000, 5);
}

TEST(PreGraspEvaluator, FarAwayHandIsLegalWithLargeEnergy) {
  const GraspProblem& p = barrettGlass();
  EvaluationScratch scratch(p);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 1000);
  const Evaluation e = evaluatePose(p, X, Eigen::Vector4d(0, 0.5, 0.5, 0.5), scratch);
  EXPECT_TRUE(e.legal);
  EXPECT_GT(e.energy, 800.0);  // ~ distance to the glass, plus alignment terms
  EXPECT_NEAR(e.energy, bruteForceEnergy(p, X, scratch.hand.X_HL), 1e-6);
}

TEST(PreGraspEvaluator, HandThroughTheObjectIsIllegal) {
  const GraspProblem& p = barrettGlass();
  EvaluationScratch scratch(p);
  // The palm centred on the glass wall: its mesh must cross the surface.
  const Aabb box = boundingBox(p.object().mesh);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(box.max.x(), box.center().y(), box.center().z());
  const Evaluation e = evaluatePose(p, X, Eigen::Vector4d::Zero(), scratch);
  EXPECT_FALSE(e.legal);
  EXPECT_TRUE(std::isinf(e.energy));
  const CollisionReport r = p.collision().report(X, scratch.hand.X_HL, scratch.collision);
  EXPECT_TRUE(r.with_object & 1u) << "the palm should be reported";
}

TEST(PreGraspEvaluator, FingersClosedIntoEachOtherCollide) {
  const GraspProblem& p = barrettGlass();
  EvaluationScratch scratch(p);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(0, 0, 2000);
  // Spread 0 puts fingers 1 and 2 opposite the thumb; fully closed, the distal links meet.
  const Evaluation closed = evaluatePose(p, far, Eigen::Vector4d(0, 2.5, 2.5, 2.5), scratch);
  const CollisionReport r = p.collision().report(far, scratch.hand.X_HL, scratch.collision);
  EXPECT_EQ(closed.legal, !r.any());
  EXPECT_EQ(r.with_object, 0u);
  EXPECT_TRUE(evaluatePose(p, far, Eigen::Vector4d(0, 0, 0, 0), scratch).legal);
}

// legal() answers self-collision pairs through the culled grid path; it must give the tree
// walk's answer for every pair, on uniform DOFs (many fingers closed into each other) and on
// those same DOFs nudged so that touching pairs straddle contact.
void crossCheckSelfPairs(const GraspProblem& p, std::size_t count) {
  const std::vector<double> states = sampleUniformStates(p.space(), count, 23);
  const auto n = static_cast<std::size_t>(p.space().size());
  EvaluationScratch scratch(p);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.02);
  std::size_t hits = 0, checked = 0;
  std::vector<double> state(n);
  for (std::size_t i = 0; i < count; ++i) {
    for (int copy = 0; copy < 3; ++copy) {
      for (std::size_t v = 0; v < n; ++v)
        state[v] = states[i * n + v] + (copy == 0 || v < 6 ? 0.0 : g(rng));
      p.space().dofValues(state.data(), scratch.hand.dof_values);
      computeJointValues(p.hand(), scratch.hand.dof_values, scratch.hand.joint_values);
      forwardKinematics(p.hand(), scratch.hand);
      const auto& pairs = p.collision().selfPairs();
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        const bool exact = p.collision().linksCollide(pairs[k].first, pairs[k].second,
                                                      scratch.hand.X_HL, scratch.collision);
        ASSERT_EQ(p.collision().selfPairTouches(k, scratch.hand.X_HL, scratch.collision), exact)
            << "state " << i << " copy " << copy << " pair " << pairs[k].first << "-"
            << pairs[k].second;
        hits += exact;
        ++checked;
      }
    }
  }
  std::cout << p.hand().name << ": " << checked << " pair checks, " << hits << " colliding\n";
  EXPECT_GT(hits, checked / 200);
}

TEST(PreGraspEvaluator, SelfCollisionFastPathAgreesWithTreeWalkBarrett) {
  crossCheckSelfPairs(barrettGlass(), 2000);
}

TEST(PreGraspEvaluator, SelfCollisionFastPathAgreesWithTreeWalkHuman) {
  crossCheckSelfPairs(humanMug(), 1000);
}

TEST(PreGraspEvaluator, BatchIsBitIdenticalToSerial) {
  const GraspProblem& p = humanMug();
  const std::vector<double> states = sampleUniformStates(p.space(), 3000, 5);
  const auto n = static_cast<std::size_t>(p.space().size());
  const std::size_t count = states.size() / n;
  std::vector<Evaluation> serial(count);
  EvaluationScratch scratch(p);
  for (std::size_t i = 0; i < count; ++i)
    serial[i] = evaluateState(p, states.data() + i * n, scratch);
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    auto per_worker = makeScratch(p, pool.size());
    std::vector<Evaluation> batch(count);
    evaluateBatch(p, states.data(), count, batch.data(), pool, per_worker);
    for (std::size_t i = 0; i < count; ++i) {
      ASSERT_EQ(batch[i].legal, serial[i].legal) << i;
      ASSERT_EQ(std::memcmp(&batch[i].energy, &serial[i].energy, sizeof(double)), 0) << i;
    }
  }
}

TEST(PreGraspEvaluator, HandBuiltConfigurationMatchesDirectComputation) {
  const GraspProblem& p = barrettGlass();
  EvaluationScratch scratch(p);
  // Palm 60 mm above the glass axis, approach direction (+z of the palm) pointing down at it.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0, 150, 0);
  X.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector4d dofs(0.3, 0.6, 0.6, 0.6);
  const Evaluation e = evaluatePose(p, X, dofs, scratch);
  ASSERT_TRUE(e.legal);
  EXPECT_NEAR(e.energy, bruteForceEnergy(p, X, scratch.hand.X_HL), 1e-9 * e.energy);
  // And through the state encoding: same pose, DOFs re-derived from the amplitudes.
  std::vector<double> state(static_cast<std::size_t>(p.space().size()));
  p.space().stateFromPose(X, dofs, state.data());
  EXPECT_TRUE(p.space().handPose(state.data()).isApprox(X, 1e-9));
}

}  // namespace
}  // namespace evograsp
