// The guided final-grasp energy on real geometry: the built-in Barrett lowered onto the built-in
// box, palm first.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"
#include "core/planners/FinalGraspObjective.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

TEST(FinalGraspObjective, FallsAsTheHandComesDownOntoTheBox) {
  const io::ResourceLocator locator({test::resourceDir()});
  const GraspProblem problem(io::loadHand(locator.hand("barrett")),
                             io::loadObject(locator.object("box")));
  const SearchSpace& space = problem.space();
  FinalGraspObjective objective(problem);
  objective.prepare(1);
  // The approach direction turned from +z to −z (half a turn about x), above the box's top face
  // (z = 70 mm), the spread and the fingers at the middle of their amplitude ranges.
  std::vector<double> state(static_cast<std::size_t>(space.size()));
  state[SearchSpace::kTx] = 0;
  state[SearchSpace::kTy] = 0;
  state[SearchSpace::kTheta] = M_PI / 2;
  state[SearchSpace::kPhi] = 0;
  state[SearchSpace::kAlpha] = M_PI;
  for (int k = SearchSpace::kFirstAmplitude; k < space.size(); ++k)
    state[static_cast<std::size_t>(k)] = 0.5 * (space.range(k).min + space.range(k).max);

  std::vector<double> energies;
  for (double height = 300; height >= 70; height -= 10) {
    state[SearchSpace::kTz] = height;
    const Evaluation e = objective.evaluate(state.data(), 0);
    if (!e.legal) break;  // the fingers reached the box
    energies.push_back(e.energy);
  }
  ASSERT_GE(energies.size(), 10u);
  // Until the grasp closes into force closure (energy < 0) the energy never rises on the way
  // down; force closure comes on the way and then stays below every open grasp.
  const auto closure =
      std::find_if(energies.begin(), energies.end(), [](double e) { return e < 0; });
  ASSERT_NE(closure, energies.end()) << "lowering the open hand onto the box never closed it";
  ASSERT_GE(closure - energies.begin(), 5);
  for (auto it = energies.begin() + 1; it != closure; ++it)
    EXPECT_LE(*it, *(it - 1) + 1e-9) << "step " << (it - energies.begin());
  EXPECT_LT(*(closure - 1), energies.front() - 50);
  for (auto it = closure; it != energies.end(); ++it) EXPECT_LT(*it, 0.0);
}

}  // namespace
}  // namespace evograsp
