// export-hand round trips: every built-in and ../shared hand, and the test grippers, written as
// URDF, MJCF and GraspIt! (DH chains rebuilt for URDF and MJCF hands) and loaded back have the same
// DOFs, the same link motion at random postures (each link's frame may differ by a fixed
// transform, as the formats turn a link's frame onto its joint axis), the same link geometry,
// and the same energies and legality on the same states. A failed export leaves nothing.
#include "core/io/HandExport.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/Errors.h"
#include "core/evaluation/PreGraspEvaluator.h"
#include "core/evaluation/StateSampler.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "support/TempDir.h"
#include "support/TestMjcf.h"
#include "support/TestPaths.h"
#include "support/TestUrdf.h"

namespace evograsp {
namespace {

namespace fs = std::filesystem;

struct HandCase {
  std::string label;
  fs::path file;
};

std::vector<HandCase> handCases(const test::TempDir& dir) {
  std::vector<HandCase> cases = {
      {"built-in barrett", test::resourceDir() / "hands/barrett/barrett.xml"},
      {"built-in human", test::resourceDir() / "hands/human/human.xml"},
      {"URDF gripper", dir.write("urdf/gripper.urdf", test::kParallelGripperUrdf)},
      {"MJCF gripper", dir.write("mjcf/gripper.xml", test::kParallelGripperMjcf)},
      {"MJCF tilted finger", dir.write("mjcf/finger.xml", test::kTiltedFingerMjcf)},
  };
  const fs::path shared = test::sharedModelsDir();
  if (!shared.empty())
    for (const char* robot :
         {"Barrett/Barrett.xml", "HumanHand/HumanHand20DOF.xml", "HumanHand/HumanHand16DOF.xml"})
      cases.push_back({std::string("shared ") + robot, shared / "robots" / robot});
  return cases;
}

Eigen::VectorXd randomPosture(const HandModel& hand, std::mt19937& rng) {
  Eigen::VectorXd q(hand.dofCount());
  for (int d = 0; d < hand.dofCount(); ++d)
    q[d] = std::uniform_real_distribution<double>(hand.dofMin()[d], hand.dofMax()[d])(rng);
  return q;
}

// The same motion: X'(q) = X(q)·D for each link's fixed D, to 1e-6 mm, and the same geometry.
void expectSameKinematics(const HandModel& a, const HandModel& b, const std::string& what) {
  ASSERT_EQ(a.dofCount(), b.dofCount()) << what;
  ASSERT_EQ(a.linkCount(), b.linkCount()) << what;
  ASSERT_EQ(a.chains.size(), b.chains.size()) << what;
  EXPECT_TRUE(a.dofMin().isApprox(b.dofMin(), 1e-12)) << what;
  EXPECT_TRUE(a.dofMax().isApprox(b.dofMax(), 1e-12)) << what;
  HandState sa(a), sb(b);
  setDofValues(a, a.dofMin(), sa);
  setDofValues(b, b.dofMin(), sb);
  std::vector<Eigen::Isometry3d> D;
  for (int l = 0; l < a.linkCount(); ++l) {
    const auto i = static_cast<std::size_t>(l);
    D.push_back(sa.X_HL[i].inverse() * sb.X_HL[i]);
    // The link's surface centroid, 1e-3 mm: STL holds single-precision vertices.
    const Eigen::Vector3d ca = surfaceCentroid(a.links[i].mesh);
    const Eigen::Vector3d cb = D.back() * surfaceCentroid(b.links[i].mesh);
    EXPECT_LT((ca - cb).norm(), 1e-3) << what << ", link " << a.links[i].name;
  }
  std::mt19937 rng(11);
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = randomPosture(a, rng);
    setDofValues(a, q, sa);
    setDofValues(b, q, sb);
    for (int l = 0; l < a.linkCount(); ++l) {
      const auto i = static_cast<std::size_t>(l);
      const Eigen::Isometry3d expected = sa.X_HL[i] * D[i];
      EXPECT_LT((expected.translation() - sb.X_HL[i].translation()).norm(), 1e-6)
          << what << ", link " << a.links[i].name << ", posture " << sample;
      EXPECT_LT((expected.linear() - sb.X_HL[i].linear()).norm(), 1e-9) << what;
    }
  }
}

void expectSameEnergies(HandModel a, HandModel b, const ObjectModel& object,
                        const std::string& what) {
  GraspProblemOptions options;
  options.field_fill = FieldFill::OnDemand;
  const GraspProblem pa(std::move(a), object, options), pb(std::move(b), object, options);
  ASSERT_EQ(pa.contactMode(), pb.contactMode()) << what;
  ASSERT_EQ(pa.space().size(), pb.space().size()) << what;
  std::vector<double> states = sampleNearStates(pa, 30, 5);
  const std::vector<double> uniform = sampleUniformStates(pa.space(), 20, 5);
  states.insert(states.end(), uniform.begin(), uniform.end());
  const auto n = static_cast<std::size_t>(pa.space().size());
  EvaluationScratch scratch_a(pa), scratch_b(pb);
  int legal = 0;
  for (std::size_t i = 0; i < states.size() / n; ++i) {
    const Evaluation ea = evaluateState(pa, states.data() + i * n, scratch_a);
    const Evaluation eb = evaluateState(pb, states.data() + i * n, scratch_b);
    EXPECT_EQ(ea.legal, eb.legal) << what << ", state " << i;
    if (!ea.legal || !eb.legal) continue;
    ++legal;
    EXPECT_NEAR(ea.energy, eb.energy, 1e-6 * std::abs(ea.energy)) << what << ", state " << i;
  }
  EXPECT_GE(legal, 5) << what;
}

TEST(HandExport, EveryHandRoundTripsThroughUrdfMjcfAndGraspIt) {
  const test::TempDir dir;
  const ObjectModel glass = io::loadObject(test::resourceDir() / "objects/glass.xml");
  for (const HandCase& c : handCases(dir)) {
    const HandModel original = io::loadHand(c.file);
    for (const io::HandFormat format :
         {io::HandFormat::Urdf, io::HandFormat::Mjcf, io::HandFormat::GraspIt}) {
      const std::string what = c.label + " as format " + std::to_string(static_cast<int>(format));
      const fs::path out = dir.path() / ("out-" + std::to_string(&c - &c) +
                                         std::to_string(static_cast<int>(format)) +
                                         fs::path(c.file).stem().string() + c.label.substr(0, 3));
      const io::HandExportResult result = io::exportHand(original, format, out);
      const HandModel back = io::loadHand(result.file);
      EXPECT_EQ(back.virtual_contacts.size(), original.virtual_contacts.size()) << what;
      EXPECT_EQ(back.eigengrasps.count(), original.eigengrasps.count()) << what;
      expectSameKinematics(original, back, what);
      expectSameEnergies(original, back, glass, what);
    }
  }
}

TEST(HandExport, AFailedExportLeavesNothingAndAFullFolderIsRefused) {
  const test::TempDir dir;
  const HandModel mjcf = io::loadHand(dir.write("gripper.xml", test::kParallelGripperMjcf));
  // A mesh vertex that is not a number is written as such, and the URDF does not load back.
  HandModel broken = mjcf;
  broken.links[1].mesh.vertices[0].x() = std::numeric_limits<double>::quiet_NaN();
  try {
    io::exportHand(broken, io::HandFormat::Urdf, dir.path() / "out");
    ADD_FAILURE() << "a hand that does not load back was exported";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not load back"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    entries += e.path().filename() != "gripper.xml";
  EXPECT_EQ(entries, 0u) << "a staging folder was left behind";
  // A folder with something in it is never written into.
  dir.write("full/keep.txt", "mine");
  try {
    io::exportHand(mjcf, io::HandFormat::Urdf, dir.path() / "full");
    ADD_FAILURE() << "exported into a folder that was not empty";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not an empty folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::parseHandFormat("sdf"), InvalidArgument);
}

}  // namespace
}  // namespace evograsp
