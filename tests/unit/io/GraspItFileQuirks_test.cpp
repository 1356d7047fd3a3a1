// GraspIt!-format hands that GraspIt! itself refuses or mishandles, made from copies of the
// built-in Barrett: a Fixed link, a geometry file whose name differs in letter case, reversed
// limits, and no eigengrasp file.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "core/kinematics/HandState.h"
#include "core/search/SearchSpace.h"
#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeAll(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

// Replaces the one occurrence of `from` in `text`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

class GraspItQuirks : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy(test::resourceDir() / "hands/barrett", dir.path() / "barrett",
             fs::copy_options::recursive);
  }
  fs::path robot() const { return dir.path() / "barrett/barrett.xml"; }
  void editRobot(const std::string& from, const std::string& to) const {
    writeAll(robot(), replaced(readAll(robot()), from, to));
  }
  test::TempDir dir;
  HandModel original = io::loadHand(test::resourceDir() / "hands/barrett/barrett.xml");
};

std::string loadError(const fs::path& robot) {
  try {
    io::loadHand(robot);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

TEST_F(GraspItQuirks, FixedLinksAreRigidWithTheLinkBefore) {
  // A second copy of the first chain's fingertip, Fixed to it, and a Fixed link first in the
  // second chain, which then sits on the chain's base.
  std::string text = readAll(robot());
  const std::string tip_link = "<link dynamicJointType=\"Revolute\">link3.xml</link>";
  const auto first_tip = text.find(tip_link);
  ASSERT_NE(first_tip, std::string::npos);
  text.insert(first_tip + tip_link.size(),
              "\n        <link dynamicJointType=\"Fixed\">link3.xml</link>");
  const auto second_chain = text.find("<chain>", text.find("<chain>") + 1);
  const auto first_link = text.find("<link ", second_chain);
  text.insert(first_link, "<link dynamicJointType=\"Fixed\">link1.xml</link>\n        ");
  writeAll(robot(), text);

  const HandModel hand = io::loadHand(robot());
  ASSERT_EQ(hand.linkCount(), original.linkCount() + 2);
  ASSERT_EQ(hand.dofCount(), original.dofCount());
  const int tip = hand.chains[0].links[2], fixed_tip = hand.chains[0].links[3];
  const int fixed_base = hand.chains[1].links[0];
  HandState state(hand);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 20; ++i) {
    Eigen::VectorXd dofs(hand.dofCount());
    for (int d = 0; d < hand.dofCount(); ++d) {
      const Dof& dof = hand.dofs[static_cast<std::size_t>(d)];
      dofs[d] = dof.min + unit(rng) * (dof.max - dof.min);
    }
    setDofValues(hand, dofs, state);
    const auto at = [&](int link) { return state.X_HL[static_cast<std::size_t>(link)].matrix(); };
    EXPECT_TRUE(at(fixed_tip).isApprox(at(tip), 1e-12)) << i;
    EXPECT_TRUE(at(fixed_base).isApprox(hand.chains[1].X_HB.matrix(), 1e-12)) << i;
  }
}

TEST_F(GraspItQuirks, AGeometryFileFoundOnlyInAnotherLetterCaseLoadsWithAWarning) {
  const fs::path iv = dir.path() / "barrett/iv";
  fs::rename(iv / "link2.off", iv / "LINK2.OFF");
  const HandModel hand = io::loadHand(robot());
  ASSERT_EQ(hand.linkCount(), original.linkCount());
  for (int l = 0; l < hand.linkCount(); ++l)
    EXPECT_EQ(hand.links[static_cast<std::size_t>(l)].mesh.vertices,
              original.links[static_cast<std::size_t>(l)].mesh.vertices);
  int warnings = 0;
  for (const std::string& w : hand.warnings)
    if (w.find("LINK2.OFF") != std::string::npos && w.find("letter case") != std::string::npos)
      ++warnings;
  EXPECT_EQ(warnings, 1);  // once, although three links share the body

  // Two candidates: nothing is guessed.
  fs::copy_file(iv / "LINK2.OFF", iv / "Link2.off");
  const std::string error = loadError(robot());
  EXPECT_NE(error.find("LINK2.OFF"), std::string::npos) << error;
  EXPECT_NE(error.find("Link2.off"), std::string::npos) << error;
}

TEST_F(GraspItQuirks, ReversedLimitsNameBothValuesAndTheirLines) {
  editRobot(
      "<theta>d1+5</theta>\n            <d>0</d>\n            <a>70</a>\n"
      "            <alpha>0</alpha>\n            <minValue>0</minValue>",
      "<theta>d1+5</theta>\n            <d>0</d>\n            <a>70</a>\n"
      "            <alpha>0</alpha>\n            <minValue>150</minValue>");
  const std::string text = readAll(robot());
  const auto line_of = [&](const std::string& what) {
    const auto at = text.find(what);
    return 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  };
  const long min_line = line_of("<minValue>150");
  const std::string error = loadError(robot());
  EXPECT_NE(error.find("minValue 150 (line " + std::to_string(min_line) + ")"), std::string::npos)
      << error;
  EXPECT_NE(error.find("maxValue 144 (line " + std::to_string(min_line + 1) + ")"),
            std::string::npos)
      << error;
}

TEST_F(GraspItQuirks, IdentityEigengraspsSpanEachDofsRange) {
  editRobot("    <eigenGrasps>eigen/barrett_eigen.xml</eigenGrasps>\n", "");
  const HandModel hand = io::loadHand(robot());
  const SearchSpace space = SearchSpace::forHand(hand);
  ASSERT_EQ(space.amplitudeCount(), hand.dofCount());
  for (int d = 0; d < hand.dofCount(); ++d) {
    const Dof& dof = hand.dofs[static_cast<std::size_t>(d)];
    const VariableRange& range = space.range(SearchSpace::kFirstAmplitude + d);
    // The ends of each amplitude reach exactly the ends of its DOF, with nothing clamped away.
    Eigen::VectorXd amplitudes = Eigen::VectorXd::Zero(hand.dofCount());
    Eigen::VectorXd dofs(hand.dofCount());
    amplitudes[d] = range.min;
    hand.eigengrasps.amplitudesToDofsUnclamped(amplitudes, dofs);
    EXPECT_NEAR(dofs[d], dof.min, 1e-12) << d;
    amplitudes[d] = range.max;
    hand.eigengrasps.amplitudesToDofsUnclamped(amplitudes, dofs);
    EXPECT_NEAR(dofs[d], dof.max, 1e-12) << d;
    EXPECT_LT(range.max - range.min, 8.0) << d;  // not GraspIt!'s [-4, 4]
  }
}

}  // namespace
}  // namespace evograsp
