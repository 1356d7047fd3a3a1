// evograsp-cli --contacts preset|live|auto: the mode each command reports, the default, the
// auto contacts' file, and the errors for a hand without virtual contacts and a bad mode.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "core/energy/AutoVirtualContacts.h"
#include "core/io/HandLoader.h"
#include "core/io/VirtualContactLoader.h"
#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

using test::cliPath;
using test::runCommand;

const std::string kPlacement = " --pose \"0 0 250 0 1 0 0\" --dofs \"0 0.5 0.5 0.5\"";

std::string cli(const std::string& arguments) {
  return cliPath().string() + " " + arguments;
}

// A copy of the built-in Barrett without its virtual-contact file.
std::filesystem::path barrettWithoutContacts(const test::TempDir& dir) {
  std::filesystem::copy(test::resourceDir() / "hands/barrett", dir.path() / "barrett",
                        std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(dir.path() / "barrett/virtual");
  const auto xml = dir.path() / "barrett/barrett.xml";
  std::stringstream text;
  text << std::ifstream(xml).rdbuf();
  const std::string stripped =
      std::regex_replace(text.str(), std::regex("<virtualContacts>[^<]*</virtualContacts>"), "");
  EXPECT_NE(stripped, text.str());
  std::ofstream(xml) << stripped;
  return xml;
}

TEST(CliContactModes, InfoReportsTheModeAndTheDefault) {
  auto r = runCommand(cli("info --hand barrett"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["hand"]["contact_mode"], "preset");
  const test::TempDir dir;
  r = runCommand(cli("info --hand " + barrettWithoutContacts(dir).string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hand"]["contact_mode"], "live");
  EXPECT_EQ(j["hand"]["virtual_contact_count"], 0);
}

TEST(CliContactModes, AutoContactsWrittenLoadBackTheSame) {
  const test::TempDir dir;
  const auto file = dir.path() / "auto.xml";
  const auto r =
      runCommand(cli("info --hand barrett --contacts auto --write-contacts " + file.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hand"]["contact_mode"], "auto");
  const HandModel hand = io::loadHand(test::resourceDir() / "hands/barrett/barrett.xml");
  const std::vector<VirtualContact> generated = generateVirtualContacts(hand);
  const std::vector<VirtualContact> loaded = io::loadVirtualContacts(file, hand);
  EXPECT_EQ(j["hand"]["auto_contact_count"], generated.size());
  ASSERT_EQ(loaded.size(), generated.size());
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    EXPECT_EQ(loaded[i].link, generated[i].link) << i;
    EXPECT_LT((loaded[i].p_L - generated[i].p_L).norm(), 1e-12) << i;
    EXPECT_LT((loaded[i].n_L - generated[i].n_L).norm(), 1e-12) << i;
    EXPECT_LT(loaded[i].R_LC.angularDistance(generated[i].R_LC), 1e-9) << i;
    EXPECT_EQ(loaded[i].mu, generated[i].mu) << i;
    ASSERT_EQ(loaded[i].friction_edges.size(), generated[i].friction_edges.size()) << i;
    for (std::size_t e = 0; e < loaded[i].friction_edges.size(); ++e)
      EXPECT_LT((loaded[i].friction_edges[e] - generated[i].friction_edges[e]).norm(), 1e-15);
  }
  // Finger links and the palm get contacts, facing the way they close.
  int palm = 0;
  for (const VirtualContact& c : generated) palm += hand.links[c.link].chain < 0;
  EXPECT_GT(palm, 0);
  EXPECT_GT(static_cast<int>(generated.size()) - palm, 3);
}

TEST(CliContactModes, EnergyInEachMode) {
  const std::string base = "energy --hand barrett --object glass" + kPlacement;
  // The hand has virtual contacts, so the default is preset; a bare --contacts lists the terms.
  auto r = runCommand(cli(base + " --contacts"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["contact_mode"], "preset");
  EXPECT_EQ(j["contacts"].size(), 19u);
  const double preset = j["energy"];

  r = runCommand(cli(base + " --contacts live --contact-terms"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["contact_mode"], "live");
  ASSERT_EQ(j["contacts"].size(), 9u);  // every link, the palm included
  double sum = 0;
  for (const auto& c : j["contacts"]) sum += c["energy"].get<double>();
  EXPECT_NEAR(j["energy"].get<double>(), sum / 9, 1e-9);
  EXPECT_GT(j["energy"].get<double>(), 0.0);
  EXPECT_NE(j["energy"].get<double>(), preset);

  r = runCommand(cli(base + " --contacts auto"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["contact_mode"], "auto");
  EXPECT_GT(j["energy"].get<double>(), 0.0);
}

TEST(CliContactModes, HandWithoutContactsPlansLiveAndRefusesPreset) {
  const test::TempDir dir;
  const std::string hand = barrettWithoutContacts(dir).string();
  auto r = runCommand(
      cli("energy --hand " + hand + " --object glass" + kPlacement + " --contacts preset"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("has no virtual contacts"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(hand), std::string::npos) << r.err;

  r = runCommand(cli("plan --planner sa --steps 30400 --final-grasps 0 --seed 3 --hand " + hand +
                     " --object glass"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["contact_mode"], "live");
  ASSERT_FALSE(j["best"].empty());
  for (const auto& b : j["best"]) EXPECT_GT(b["energy"].get<double>(), 0.0);
  EXPECT_GT(j["evaluations"].get<long>(), 300);
}

TEST(CliContactModes, CompareRunsEachPairInTheModeAsked) {
  const test::TempDir dir;
  const auto pairs = dir.path() / "pairs.txt";
  std::ofstream(pairs) << "barrett glass\n";
  for (const std::string mode : {"", "auto"}) {
    const auto out = dir.path() / ("out" + mode);
    const auto r = runCommand(cli("compare --pairs " + pairs.string() +
                                  " --planners random --evaluations 300 --final-grasps 0"
                                  " --seeds 1 --out-dir " +
                                  out.string() + (mode.empty() ? "" : " --contacts " + mode)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream runs(out / "runs.jsonl");
    std::string line;
    ASSERT_TRUE(std::getline(runs, line));
    EXPECT_EQ(nlohmann::json::parse(line)["contact_mode"], mode.empty() ? "preset" : mode);
  }
}

TEST(CliContactModes, UnknownModeIsAUsageError) {
  const auto r = runCommand(
      cli("energy --hand barrett --object glass" + kPlacement + " --contacts sometimes"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'sometimes'"), std::string::npos) << r.err;
  const auto w = runCommand(cli("info --hand barrett --contacts live --write-contacts x.xml"));
  EXPECT_EQ(w.exit_code, 2);
  EXPECT_NE(w.err.find("--write-contacts"), std::string::npos) << w.err;
}

}  // namespace
}  // namespace evograsp
