// Numbers in GraspIt! files that become indices or counts are range-checked before use. Each
// case is an input that once crashed the loader (segfault in readJoint) or was undefined
// behaviour (float-to-int casts): now a LoadError naming the file, element and value, and an
// error exit of evograsp-cli with that message, not a signal.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp::io {
namespace {

namespace fs = std::filesystem;

// A copy of the built-in Barrett hand that a test can edit.
class BarrettCopy {
 public:
  BarrettCopy() {
    fs::copy(test::resourceDir() / "hands/barrett", dir_.path() / "barrett",
             fs::copy_options::recursive);
  }
  fs::path robot() const { return dir_.path() / "barrett/barrett.xml"; }
  fs::path file(const std::string& relative) const { return dir_.path() / "barrett" / relative; }

  // Replaces the first `from` in the file with `to`; the test fails if `from` is not there.
  void edit(const std::string& relative, const std::string& from, const std::string& to) const {
    std::ifstream in(file(relative));
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in " << relative;
    s.replace(at, from.size(), to);
    std::ofstream(file(relative), std::ios::trunc) << s;
  }

 private:
  test::TempDir dir_;
};

LoadError loadError(const fs::path& robot) {
  try {
    loadHand(robot);
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "no LoadError for " << robot;
  return LoadError("", "", "");
}

// evograsp-cli info on the hand: exit status 1 (bad input), never a signal, the message on
// stderr naming the file and the offending text.
void expectCliRefuses(const fs::path& robot, const std::string& file_part,
                      const std::string& value) {
  const auto r =
      test::runCommand(test::cliPath().string() + " info --hand '" + robot.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(file_part), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(value), std::string::npos) << r.err;
}

class HugeDofIndex : public ::testing::TestWithParam<const char*> {};

TEST_P(HugeDofIndex, IsRefusedNamingTheExpression) {
  BarrettCopy hand;
  hand.edit("barrett.xml", "<theta>d1+5</theta>", std::string("<theta>") + GetParam() + "</theta>");
  const LoadError e = loadError(hand.robot());
  EXPECT_NE(e.file().find("barrett.xml"), std::string::npos) << e.what();
  EXPECT_EQ(e.element(), "theta");
  EXPECT_NE(e.message().find("line 50"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find(GetParam()), std::string::npos) << e.what();
  expectCliRefuses(hand.robot(), "barrett.xml", GetParam());
}

INSTANTIATE_TEST_SUITE_P(ReadJointSegfaults, HugeDofIndex,
                         ::testing::Values("d2147483648*0.8", "d4294967295",
                                           "d99999999999999999999"));

class HugeCount : public ::testing::TestWithParam<const char*> {};

TEST_P(HugeCount, EigengraspDimensionsIsRefused) {
  BarrettCopy hand;
  hand.edit("eigen/barrett_eigen.xml", "dimensions=\"4\"",
            std::string("dimensions=\"") + GetParam() + "\"");
  const LoadError e = loadError(hand.robot());
  EXPECT_NE(e.file().find("barrett_eigen.xml"), std::string::npos) << e.what();
  EXPECT_EQ(e.element(), "EigenGrasps");
  EXPECT_NE(e.message().find("line 2"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find(GetParam()), std::string::npos) << e.what();
  expectCliRefuses(hand.robot(), "barrett_eigen.xml", GetParam());
}

TEST_P(HugeCount, EigengraspDimValsIndexIsRefused) {
  BarrettCopy hand;
  const std::string attribute = std::string("d") + GetParam();
  hand.edit("eigen/barrett_eigen.xml", "<DimVals d0=\"1\"/>", "<DimVals " + attribute + "=\"1\"/>");
  const LoadError e = loadError(hand.robot());
  EXPECT_EQ(e.element(), "DimVals");
  EXPECT_NE(e.message().find(attribute), std::string::npos) << e.what();
  expectCliRefuses(hand.robot(), "barrett_eigen.xml", attribute);
}

TEST_P(HugeCount, VirtualContactFingerIsRefused) {
  BarrettCopy hand;
  hand.edit("virtual/contacts.xml", "<finger_number>0</finger_number>",
            std::string("<finger_number>") + GetParam() + "</finger_number>");
  const LoadError e = loadError(hand.robot());
  EXPECT_NE(e.file().find("contacts.xml"), std::string::npos) << e.what();
  EXPECT_EQ(e.element(), "finger_number");
  EXPECT_NE(e.message().find("line 6"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find(GetParam()), std::string::npos) << e.what();
  expectCliRefuses(hand.robot(), "contacts.xml", GetParam());
}

TEST_P(HugeCount, DisableCollisionIndexIsRefused) {
  BarrettCopy hand;
  hand.edit("barrett.xml", "</robot>",
            std::string("<disableCollision body1_chain=\"0\" body1_link=\"") + GetParam() +
                "\" body2_chain=\"1\" body2_link=\"0\"/>\n</robot>");
  const LoadError e = loadError(hand.robot());
  EXPECT_EQ(e.element(), "disableCollision");
  EXPECT_NE(e.message().find("body1_link"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find(GetParam()), std::string::npos) << e.what();
  expectCliRefuses(hand.robot(), "barrett.xml", GetParam());
}

INSTANTIATE_TEST_SUITE_P(FloatToIntCasts, HugeCount,
                         ::testing::Values("1e300", "2147483648", "4294967296", "0.5", "-7"));

struct HugeLength {
  const char* file;
  const char* from;
  const char* to;
  const char* element;
};

class HugeLengthIsRefused : public ::testing::TestWithParam<HugeLength> {};

TEST_P(HugeLengthIsRefused, NamingTheElement) {
  // Finite but beyond a kilometre: later stages would size grids and integer keys from it.
  BarrettCopy hand;
  hand.edit(GetParam().file, GetParam().from, GetParam().to);
  const LoadError e = loadError(hand.robot());
  EXPECT_NE(e.file().find(GetParam().file), std::string::npos) << e.what();
  EXPECT_EQ(e.element(), GetParam().element);
  EXPECT_NE(e.message().find("mm is beyond"), std::string::npos) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    DhTranslationAndContact, HugeLengthIsRefused,
    ::testing::Values(HugeLength{"barrett.xml", "<a>50</a>", "<a>1e300</a>", "a"},
                      HugeLength{"barrett.xml", "<translation>25 0 -1</translation>",
                                 "<translation>25 0 -1e7</translation>", "translation"},
                      HugeLength{"virtual/contacts.xml", "<location>-22.000000", "<location>1e200",
                                 "location"}));

TEST(HostileNumbers, InRangeIndicesStillLoad) {
  // The checks refuse only what is out of range: a valid disableCollision pair is kept.
  BarrettCopy hand;
  hand.edit("barrett.xml", "</robot>",
            "<disableCollision body1_chain=\"-1\" body1_link=\"0\" body2_chain=\"2\" "
            "body2_link=\"1.0\"/>\n</robot>");
  const HandModel model = loadHand(hand.robot());
  ASSERT_EQ(model.disabled_collisions.size(), 1u);
  EXPECT_EQ(model.disabled_collisions[0].first, 0);  // the palm
  EXPECT_EQ(model.disabled_collisions[0].second, model.findLink(2, 1));
}

TEST(HostileNumbers, DofRangeThatIsNotFiniteIsRefused) {
  // A ratio of 1e-320 turns the joint limits into an infinite DOF range.
  BarrettCopy hand;
  for (int joint = 0; joint < 2; ++joint)  // both joints DOF 0 drives
    hand.edit("barrett.xml", "<theta>d0+90</theta>", "<theta>d0*1e-320+90</theta>");
  const LoadError e = loadError(hand.robot());
  EXPECT_EQ(e.element(), "dof");
  EXPECT_NE(e.message().find("not finite"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace evograsp::io
