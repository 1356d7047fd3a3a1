// Live contacts (GraspIt!'s CONTACT_LIVE) against a brute-force closest-point search written
// here, and a hand without virtual contacts that plans on them.
#include "core/energy/LiveContactEnergy.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "core/Errors.h"
#include "core/evaluation/PreGraspEvaluator.h"
#include "core/evaluation/StateSampler.h"
#include "core/geometry/ClosestPoint.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/planners/Planning.h"
#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

using Vec3 = Eigen::Vector3d;

// The distance between two disjoint triangles: the least of the corner-to-triangle and
// edge-to-edge distances.
double triangleDistance(const Vec3 (&p)[3], const Vec3 (&q)[3]) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    best = std::min(best, (closestPointOnTriangle(p[i], q[0], q[1], q[2]) - p[i]).norm());
    best = std::min(best, (closestPointOnTriangle(q[i], p[0], p[1], p[2]) - q[i]).norm());
  }
  Vec3 c1, c2;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      best = std::min(best, std::sqrt(closestPointsOnSegments(p[i], p[(i + 1) % 3], q[j],
                                                              q[(j + 1) % 3], c1, c2)));
  return best;
}

// Every triangle of the link against every triangle of the object.
double linkDistanceBruteForce(const TriangleMesh& link, const Eigen::Isometry3d& X_OL,
                              const TriangleMesh& object) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < link.triangles.size(); ++a) {
    const Vec3 p[3] = {X_OL * link.corner(a, 0), X_OL * link.corner(a, 1),
                       X_OL * link.corner(a, 2)};
    for (std::size_t b = 0; b < object.triangles.size(); ++b) {
      const Vec3 q[3] = {object.corner(b, 0), object.corner(b, 1), object.corner(b, 2)};
      best = std::min(best, triangleDistance(p, q));
    }
  }
  return best;
}

// GraspIt!'s live energy from the brute-force distances: the normal points from the link's
// closest point to the object's, so each link contributes its distance (50 when touching).
double liveEnergyBruteForce(const GraspProblem& p, const Eigen::Isometry3d& X_OH,
                            const std::vector<Eigen::Isometry3d>& X_HL) {
  double sum = 0.0;
  for (int l = 0; l < p.hand().linkCount(); ++l) {
    const double d =
        linkDistanceBruteForce(p.hand().links[static_cast<std::size_t>(l)].mesh,
                               X_OH * X_HL[static_cast<std::size_t>(l)], p.object().mesh);
    sum += d > 0.0 ? d : 50.0;
  }
  return sum / p.hand().linkCount();
}

GraspProblemOptions liveOptions() {
  GraspProblemOptions options;
  options.contacts = ContactMode::Live;
  return options;
}

// Legal states near the object (where a search spends its time) and uniform ones (mostly far).
void expectBruteForceEnergies(const GraspProblem& p, std::uint64_t seed) {
  ASSERT_EQ(p.contactMode(), ContactMode::Live);
  std::vector<double> states = sampleNearStates(p, 5, seed);
  const std::vector<double> uniform = sampleUniformStates(p.space(), 40, seed);
  states.insert(states.end(), uniform.begin(), uniform.end());
  const auto n = static_cast<std::size_t>(p.space().size());
  EvaluationScratch scratch(p);
  int checked = 0, near = 0;
  for (std::size_t i = 0; i < states.size() / n && checked < 8; ++i) {
    const double* s = states.data() + i * n;
    const Evaluation e = evaluateState(p, s, scratch);
    if (!e.legal) continue;
    const double reference = liveEnergyBruteForce(p, p.space().handPose(s), scratch.hand.X_HL);
    EXPECT_NEAR(e.energy, reference, 1e-9 * reference) << "state " << i;
    // The terms behind the energy: one per link, pointing from the link to the object.
    const auto contacts = liveContacts(p.collision(), p.space().handPose(s), scratch.hand.X_HL,
                                       scratch.live_contacts);
    ASSERT_EQ(contacts.size(), p.hand().links.size());
    for (const LiveContact& c : contacts) {
      if (c.term.distance > 0) {
        EXPECT_NEAR(c.term.alignment, 1.0, 1e-12);
      }
    }
    ++checked;
    double closest = std::numeric_limits<double>::infinity();
    for (const LiveContact& c : contacts) closest = std::min(closest, c.term.distance);
    near += closest < 5.0;
  }
  EXPECT_GE(checked, 6);
  EXPECT_GE(near, 3);  // a link close to the object, where closest pairs change fastest
}

TEST(LiveContactEnergy, BuiltInBarrettMatchesBruteForce) {
  const auto r = test::resourceDir();
  for (const char* object : {"objects/box.xml", "objects/tapered_box.xml"}) {
    const GraspProblem p(io::loadHand(r / "hands/barrett/barrett.xml"), io::loadObject(r / object),
                         liveOptions());
    expectBruteForceEnergies(p, 3);
  }
}

TEST(LiveContactEnergy, GraspItBarrettIgnoringItsVirtualContactsMatchesBruteForce) {
  EVOGRASP_REQUIRE_SHARED_MODELS();
  const auto m = test::sharedModelsDir();
  HandModel hand = io::loadHand(m / "robots/Barrett/Barrett.xml");
  ASSERT_FALSE(hand.virtual_contacts.empty());
  const GraspProblem p(std::move(hand), io::loadObject(m / "objects/cube.xml"), liveOptions());
  expectBruteForceEnergies(p, 11);
}

// A copy of the built-in Barrett without its virtual-contact file.
std::filesystem::path barrettWithoutContacts(const test::TempDir& dir) {
  const auto source = test::resourceDir() / "hands/barrett";
  std::filesystem::copy(source, dir.path() / "barrett", std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(dir.path() / "barrett/virtual");
  const auto xml = dir.path() / "barrett/barrett.xml";
  std::ifstream in(xml);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  const std::string stripped =
      std::regex_replace(text.str(), std::regex("<virtualContacts>[^<]*</virtualContacts>"), "");
  EXPECT_NE(stripped, text.str());
  std::ofstream(xml) << stripped;
  return xml;
}

TEST(LiveContactEnergy, HandWithoutVirtualContactsPlansOnLiveContacts) {
  const test::TempDir dir;
  HandModel hand = io::loadHand(barrettWithoutContacts(dir));
  ASSERT_TRUE(hand.virtual_contacts.empty());
  const GraspProblem p(std::move(hand), io::loadObject(test::resourceDir() / "objects/glass.xml"));
  EXPECT_EQ(p.contactMode(), ContactMode::Live);  // the default for a hand without contacts

  for (const std::string planner : {"sa", "evo"}) {
    PlanRequest request;
    request.planner = planner;
    request.seed = 2;
    request.annealing.max_steps = request.annealing.k0 + 500;
    request.evo.chains = 4;
    request.evo.steps = 120;
    request.evo.epoch_steps = 40;
    request.final_stage.count = 0;
    const PlanResult r = plan(p, request);
    ASSERT_FALSE(r.best.empty()) << planner;
    // It searched rather than stopping at a perfect score at once.
    EXPECT_GE(r.evaluations, 480) << planner;
    for (const ScoredState& s : r.best) EXPECT_GT(s.energy, 0.0) << planner;
    for (double best : r.curves.best) EXPECT_GT(best, 0.0) << planner;
    // The search made progress from its first curve point.
    EXPECT_LT(r.curves.best.back(), r.curves.best.front()) << planner;
  }
}

TEST(LiveContactEnergy, PresetModeWithoutVirtualContactsIsAnError) {
  const test::TempDir dir;
  const auto xml = barrettWithoutContacts(dir);
  GraspProblemOptions options;
  options.contacts = ContactMode::Preset;
  try {
    const GraspProblem p(io::loadHand(xml), io::loadObject(test::resourceDir() / "objects/box.xml"),
                         options);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("has no virtual contacts"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(xml.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evograsp
