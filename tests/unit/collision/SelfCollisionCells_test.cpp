// The self-collision cells may only skip a pair with a proof: every pair a cell marks clear must
// keep a positive distance (FCL) and never collide (the tree walk) anywhere in the cell —
// corners, borders, clamped regions — and the motion bound behind the proof must hold there.
#include "core/collision/SelfCollisionCells.h"

#include <gtest/gtest.h>

#include <bitset>
#include <cmath>
#include <iostream>
#include <random>

#include "core/Errors.h"
#include "core/collision/LinkMotionBound.h"
#include "core/evaluation/GraspProblem.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "support/TestPaths.h"
#include "support/ThreeAmplitudeBarrett.h"

namespace evograsp {
namespace {

// Cells that split on first use, so that every lookup reaches the deepest cell: the proofs of
// every level get checked, and cellPath and clearPairs see the same cells.
GraspProblemOptions splitAtOnce(GraspProblemOptions options = {}) {
  options.self_cells.visits_before_split = 0;
  return options;
}

std::unique_ptr<GraspProblem> barrettGlass(GraspProblemOptions options = splitAtOnce()) {
  const auto models = test::resourceDir();
  return std::make_unique<GraspProblem>(io::loadHand(models / "hands/barrett/barrett.xml"),
                                        io::loadObject(models / "objects/glass.xml"), options);
}

// Barrett with three amplitudes: spread, the two opposed fingers, the thumb.
GraspProblemOptions threeAmplitudeBarrett(const HandModel& hand) {
  GraspProblemOptions options;
  options.space = test::threeAmplitudeBarrettSpace(hand);
  options.self_cells_max_amplitudes = 3;  // not built for three by default
  return options;
}

struct Soundness {
  int cells = 0, samples = 0, clear_pairs = 0, proofs = 0;
  double closest_clear_mm = HUGE_VAL;
  double tightest_proof = 0.0;  // largest (motion + slack) / centre distance of a proof
};

// Samples of a cell: its corners, points on and just inside its faces, and random points.
std::vector<Eigen::VectorXd> cellSamples(const SelfCollisionCells::Cell& cell, std::mt19937_64& rng,
                                         int random_count) {
  const auto b = cell.lo.size();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::VectorXd> out;
  for (int corner = 0; corner < (1 << b); ++corner) {
    Eigen::VectorXd a(b);
    for (Eigen::Index k = 0; k < b; ++k) a[k] = (corner >> k) & 1 ? cell.hi[k] : cell.lo[k];
    out.push_back(a);
  }
  for (int i = 0; i < 2 * random_count; ++i) {
    Eigen::VectorXd a(b);
    for (Eigen::Index k = 0; k < b; ++k) a[k] = cell.lo[k] + unit(rng) * (cell.hi[k] - cell.lo[k]);
    if (i < random_count) {  // on a face, or a rounding step inside it
      const auto k = static_cast<Eigen::Index>(i % b);
      const bool high = (i / b) % 2 == 1;
      a[k] = high ? cell.hi[k] : cell.lo[k];
      if ((i / (2 * b)) % 2 == 1) a[k] = std::nextafter(a[k], high ? -HUGE_VAL : HUGE_VAL);
    }
    out.push_back(a);
  }
  return out;
}

// Everything one needs about a cell's postures: the centre posture and the links' motion
// bounds over the cell, recomputed here from the cell's box.
struct CellMotion {
  explicit CellMotion(const HandModel& hand) : centre(hand) {}
  HandState centre;
  std::vector<double> bound;
};

// For `queries` amplitude vectors (uniform over the box, so many in clamped regions, and half of
// them pushed onto the border of the cell found for the previous one):
//  - each pair that becomes clear at some cell of the path must be proven there: its exact
//    distance in the cell's centre posture exceeds the two motion bounds plus the slack;
//  - in the deepest cell, at many postures, no link moves farther than its bound, and every
//    clear pair has a positive distance and does not collide.
Soundness checkSoundness(const GraspProblem& problem, int queries, int samples_per_cell,
                         std::uint64_t seed) {
  const SelfCollisionCells* cells = problem.selfCollisionCells();
  Soundness result;
  if (!cells) {
    ADD_FAILURE() << "no self-collision cells for " << problem.hand().name;
    return result;
  }
  const HandModel& hand = problem.hand();
  const SearchSpace& space = problem.space();
  const HandCollisionModel& collision = problem.collision();
  const auto& pairs = collision.selfPairs();
  const double slack = SelfCollisionCellsOptions().slack_mm;
  const int b = space.amplitudeCount();
  SelfCollisionCellsScratch scratch(hand);
  HandCollisionScratch walk;
  HandState posture(hand);
  CellMotion motion(hand);
  std::vector<Sphere> spheres;
  for (int l = 0; l < hand.linkCount(); ++l) spheres.push_back(collision.linkBound(l));
  std::vector<double> state(static_cast<std::size_t>(space.size()), 0.0);
  double* amplitudes = state.data() + SearchSpace::kFirstAmplitude;
  Eigen::VectorXd dof_lo(hand.dofCount()), dof_hi(hand.dofCount());
  const auto cellMotion = [&](const SelfCollisionCells::Cell& cell) {
    const Eigen::VectorXd mid = 0.5 * (cell.lo + cell.hi);
    std::copy(mid.data(), mid.data() + b, amplitudes);
    space.dofValues(state.data(), motion.centre.dof_values);
    setDofValues(hand, motion.centre.dof_values, motion.centre);
    space.dofBounds(cell.lo.data(), cell.hi.data(), dof_lo, dof_hi);
    linkMotionBounds(hand, motion.centre, spheres, dof_lo, dof_hi, motion.bound);
  };
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SelfCollisionCells::Cell previous;
  for (int query = 0; query < queries; ++query) {
    for (int k = 0; k < b; ++k) {
      const VariableRange& r = space.range(SearchSpace::kFirstAmplitude + k);
      amplitudes[k] = r.min + unit(rng) * r.width();
    }
    if (query % 2 == 1 && previous.lo.size() == b) {  // on the previous cell's border
      const int k = query % (2 * b) / 2;
      amplitudes[k] = (query / 2) % 2 ? previous.hi[k] : previous.lo[k];
    }
    const Eigen::VectorXd query_amplitudes = Eigen::Map<const Eigen::VectorXd>(amplitudes, b);
    const std::vector<SelfCollisionCells::Cell> path = cells->cellPath(amplitudes, scratch);
    if (path.empty()) {
      ADD_FAILURE() << "query " << query << " fell outside the amplitude box";
      continue;
    }
    EXPECT_EQ(cells->clearPairs(query_amplitudes.data(), scratch), path.back().clear);
    std::uint64_t inherited = 0;
    for (const SelfCollisionCells::Cell& cell : path) {
      for (int k = 0; k < b; ++k) {
        EXPECT_GE(query_amplitudes[k], cell.lo[k]);
        EXPECT_LE(query_amplitudes[k], cell.hi[k]);
      }
      EXPECT_EQ(cell.clear & inherited, inherited) << "a cell lost its parent's proofs";
      const std::uint64_t proven_here = cell.clear & ~inherited;
      inherited = cell.clear;
      if (proven_here == 0) continue;
      cellMotion(cell);
      for (std::size_t p = 0; p < pairs.size(); ++p) {
        if (!((proven_here >> p) & 1u)) continue;
        const auto [x, y] = pairs[p];
        const auto ix = static_cast<std::size_t>(x), iy = static_cast<std::size_t>(y);
        const double room = motion.bound[ix] + motion.bound[iy] + slack;
        const double centre_gap = meshDistance(collision.linkMesh(x), motion.centre.X_HL[ix],
                                               collision.linkMesh(y), motion.centre.X_HL[iy]);
        ++result.proofs;
        result.tightest_proof = std::max(result.tightest_proof, room / centre_gap);
        if (!(centre_gap > room - 1e-9)) {
          ADD_FAILURE() << "pair " << x << "-" << y << " marked clear with " << centre_gap
                        << " mm between them and " << room << " mm of motion";
          return result;
        }
      }
    }
    ++result.cells;

    const SelfCollisionCells::Cell& cell = path.back();
    previous = cell;
    cellMotion(cell);
    for (const Eigen::VectorXd& a : cellSamples(cell, rng, samples_per_cell)) {
      std::copy(a.data(), a.data() + b, amplitudes);
      space.dofValues(state.data(), posture.dof_values);
      setDofValues(hand, posture.dof_values, posture);
      ++result.samples;
      for (int l = 0; l < hand.linkCount(); ++l) {
        const auto i = static_cast<std::size_t>(l);
        double moved = 0.0;
        for (const Eigen::Vector3d& v : hand.links[i].mesh.vertices)
          moved = std::max(moved, (posture.X_HL[i] * v - motion.centre.X_HL[i] * v).norm());
        if (moved > motion.bound[i] + 1e-9) {
          ADD_FAILURE() << "link " << l << " moved " << moved << " mm in a cell, bound "
                        << motion.bound[i];
          return result;
        }
      }
      for (std::size_t p = 0; p < pairs.size(); ++p) {
        if (!((cell.clear >> p) & 1u)) continue;
        ++result.clear_pairs;
        const auto [x, y] = pairs[p];
        const auto ix = static_cast<std::size_t>(x), iy = static_cast<std::size_t>(y);
        if (collision.linksCollide(x, y, posture.X_HL, walk)) {
          ADD_FAILURE() << "pair " << x << "-" << y << " marked clear but collides at amplitudes "
                        << a.transpose() << " (cell depth " << path.size() - 1 << ")";
          return result;
        }
        // Most clear pairs are far apart; the exact distance is worth it for the close ones.
        const double sphere_gap =
            (posture.X_HL[ix] * spheres[ix].center - posture.X_HL[iy] * spheres[iy].center).norm() -
            spheres[ix].radius - spheres[iy].radius;
        const double gap = sphere_gap > 5.0 ? sphere_gap
                                            : meshDistance(collision.linkMesh(x), posture.X_HL[ix],
                                                           collision.linkMesh(y), posture.X_HL[iy]);
        result.closest_clear_mm = std::min(result.closest_clear_mm, gap);
        if (!(gap > 0.0)) {
          ADD_FAILURE() << "pair " << x << "-" << y << " marked clear at distance " << gap;
          return result;
        }
      }
    }
  }
  return result;
}

void report(const Soundness& s) {
  std::cout << s.cells << " cell paths, " << s.proofs << " proofs (tightest: motion "
            << 100 * s.tightest_proof << "% of the gap), " << s.samples << " postures, "
            << s.clear_pairs << " clear pairs checked, closest " << s.closest_clear_mm << " mm\n";
}

TEST(SelfCollisionCells, ClearPairsNeverCollideAnywhereInTheirCellBarrett) {
  const auto problem = barrettGlass();
  // The built-in Barrett's links are ~30 times finer meshed than GraspIt!'s, which makes each
  // exact check dearer: 80 queries keep the test near a minute.
  const Soundness s = checkSoundness(*problem, 80, 16, 1);
  report(s);
  // The check proves little unless many pairs are marked clear, some of them close.
  EXPECT_GT(s.clear_pairs, 20 * s.samples);
  EXPECT_LT(s.closest_clear_mm, 2.0);
  EXPECT_GT(s.tightest_proof, 0.9);  // some proofs have little to spare
}

TEST(SelfCollisionCells, ClearPairsNeverCollideAnywhereInTheirCellThreeAmplitudes) {
  const HandModel hand = io::loadHand(test::resourceDir() / "hands/barrett/barrett.xml");
  const auto problem = barrettGlass(splitAtOnce(threeAmplitudeBarrett(hand)));
  ASSERT_EQ(problem->space().amplitudeCount(), 3);
  const Soundness s = checkSoundness(*problem, 40, 16, 2);
  report(s);
  EXPECT_GT(s.clear_pairs, 15 * s.samples);
}

TEST(SelfCollisionCells, NothingIsClearOutsideTheBoxOrForNaN) {
  const auto problem = barrettGlass();
  const SelfCollisionCells& cells = *problem->selfCollisionCells();
  SelfCollisionCellsScratch scratch(problem->hand());
  const double inside[2] = {0.5, 0.5}, beyond[2] = {0.5, 4.0 + 1e-9}, nan[2] = {NAN, 0.0};
  EXPECT_NE(cells.clearPairs(inside, scratch), 0u);
  EXPECT_EQ(cells.clearPairs(beyond, scratch), 0u);
  EXPECT_EQ(cells.clearPairs(nan, scratch), 0u);
  EXPECT_TRUE(cells.cellPath(beyond, scratch).empty());
}

TEST(SelfCollisionCells, OnlyForFewAmplitudes) {
  const auto models = test::resourceDir();
  const GraspProblem human(io::loadHand(models / "hands/human/human.xml"),
                           io::loadObject(models / "objects/glass.xml"));
  EXPECT_EQ(human.selfCollisionCells(), nullptr);  // six amplitudes
  const HandModel barrett = io::loadHand(models / "hands/barrett/barrett.xml");
  GraspProblemOptions three = threeAmplitudeBarrett(barrett);
  three.self_cells_max_amplitudes = 2;  // the default
  EXPECT_EQ(barrettGlass(three)->selfCollisionCells(), nullptr);
  GraspProblemOptions off;
  off.self_cells_max_amplitudes = 0;
  EXPECT_EQ(barrettGlass(off)->selfCollisionCells(), nullptr);
  EXPECT_THROW(SelfCollisionCells cells(human.hand(), human.space(), human.collision()),
               InvalidArgument);
}

TEST(SelfCollisionCells, UsesBoundedMemoryAndStopsSplittingWhenFull) {
  GraspProblemOptions options = splitAtOnce();
  options.self_cells.max_cells = 101;
  const auto problem = barrettGlass(options);
  const SelfCollisionCells& cells = *problem->selfCollisionCells();
  SelfCollisionCellsScratch scratch(problem->hand());
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int i = 0; i < 2000; ++i) {
    const double a[2] = {u(rng), u(rng)};
    cells.clearPairs(a, scratch);
  }
  EXPECT_LE(cells.cellsUsed(), 101u);
  EXPECT_GE(cells.cellsUsed(), 99u);
  EXPECT_LT(cells.bytes(), 101 * 16 + 4096);
}

TEST(SelfCollisionCells, ACellSplitsOnlyAfterEnoughLookups) {
  GraspProblemOptions options;
  options.self_cells.eager_depth = 0;
  options.self_cells.visits_before_split = 5;
  const auto problem = barrettGlass(options);
  const SelfCollisionCells& cells = *problem->selfCollisionCells();
  SelfCollisionCellsScratch scratch(problem->hand());
  // Fingers half closed, spread mid-range: no level proves every pair, so each one splits.
  const double a[2] = {0.4, 0.3};
  std::vector<std::size_t> used;
  for (int lookup = 0; lookup < 13; ++lookup) {
    cells.clearPairs(a, scratch);
    used.push_back(cells.cellsUsed());
  }
  // The 5th lookup splits the whole box and fills the child it lands in, which counts it as
  // that child's first lookup; so the child splits at the 9th, its child at the 13th.
  EXPECT_EQ(used[3], 1u);
  EXPECT_EQ(used[4], 3u);
  EXPECT_EQ(used[7], 3u);
  EXPECT_EQ(used[8], 5u);
  EXPECT_EQ(used[12], 7u);
}

TEST(SelfCollisionCells, ShallowCellsSplitOnFirstUse) {
  GraspProblemOptions options;
  options.self_cells.eager_depth = 3;
  options.self_cells.visits_before_split = 1000;
  const auto problem = barrettGlass(options);
  SelfCollisionCellsScratch scratch(problem->hand());
  const double a[2] = {0.4, 0.3};
  // Depths 0, 1 and 2 split at once; the depth-3 cell waits for its lookups.
  EXPECT_EQ(problem->selfCollisionCells()->cellPath(a, scratch).size(), 4u);
  EXPECT_EQ(problem->selfCollisionCells()->cellsUsed(), 7u);
}

}  // namespace
}  // namespace evograsp
