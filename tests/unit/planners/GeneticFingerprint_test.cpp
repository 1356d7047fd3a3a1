// The thesis GA stays exactly as built: a run through the planner interface reproduces, bit for
// bit, what the GA gave before the interface existed.
#include <gtest/gtest.h>

#include <cstring>

#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"
#include "core/planners/Planning.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

// FNV-1a over the little-endian bytes of the values, in the order they are fed.
class Fingerprint {
 public:
  template <typename T>
  void add(T value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes) hash_ = (hash_ ^ b) * 0x100000001b3ULL;
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

std::uint64_t fingerprint(const PlanResult& r) {
  Fingerprint f;
  for (const ScoredState& s : r.best) {
    f.add(s.energy);
    for (double v : s.state) f.add(v);
  }
  for (std::size_t i = 0; i < r.curves.size(); ++i) {
    f.add(static_cast<std::int64_t>(r.curves.evaluations[i]));
    f.add(r.curves.best[i]);
    f.add(r.curves.online[i]);
    f.add(r.curves.offline[i]);
  }
  for (long counter :
       {r.evaluations, r.illegal_repeats, r.capped_repeats, r.parent_copies, r.generations})
    f.add(static_cast<std::int64_t>(counter));
  return f.value();
}

TEST(GeneticFingerprint, UnchangedByThePlannerInterface) {
  const io::ResourceLocator locator({test::resourceDir()});
  const GraspProblem problem(io::loadHand(locator.hand("barrett")),
                             io::loadObject(locator.object("glass")));
  PlanRequest request;
  request.planner = "ga";
  request.genetic.population = 20;
  request.termination.max_generations = 12;
  request.seed = 3;
  request.threads = 2;
  request.final_stage.count = 0;
  const PlanResult r = plan(problem, request);
  // `evograsp-cli plan --planner ga --hand barrett --object glass --population 20
  // --generations 12 --seed 3 --threads 2` at commit c51f36f, before the planner interface,
  // hashed the same way from its JSON (which prints every double exactly).
  EXPECT_EQ(fingerprint(r), 0x99cbe9765ceb3d79ULL);
  ASSERT_FALSE(r.best.empty());
  EXPECT_DOUBLE_EQ(r.best.front().energy, 43.932253539385876);
  EXPECT_EQ(r.evaluations, 262);
  EXPECT_EQ(r.illegal_repeats, 33);
}

}  // namespace
}  // namespace evograsp
