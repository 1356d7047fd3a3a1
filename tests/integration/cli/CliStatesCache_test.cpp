// evograsp-cli energy/quality --states (JSON lines in and out) and the build cache as a script
// sees them: same answers as one call per placement, bad lines named and skipped, and a cache
// that is used, can be turned off, and survives a damaged file.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

using test::runCommand;

// The CLI with its cache in `cache_home` (never the user's own).
std::string cli(const std::filesystem::path& cache_home) {
  return "env XDG_CACHE_HOME=" + cache_home.string() + " " + test::cliPath().string();
}

// One cache for the --states tests, kept between runs (ctest starts a process per test), so
// that only the first builds the glass's field; concurrent tests share it as parallel runs do.
std::filesystem::path statesCache() {
  return std::filesystem::temp_directory_path() / "evograsp-test-cache";
}

std::vector<nlohmann::json> jsonLines(const std::string& out) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

const char* kStates[] = {
    R"({"pose": {"t_mm": [0, 0, 300], "q_wxyz": [0, 1, 0, 0]}, "dofs": [0, 0.5, 0.5, 0.5]})",
    R"([0, 0, 250, 0, 0, 0, 0.1, 0.1])",
    R"({"state": [10, -20, 200, 1.2, 0.3, 2.0, -0.2, 0.4], "note": "ignored"})",
    R"({"pose": [0, 0, 0, 1, 0, 0, 0], "dofs": [0, 0, 0, 0]})",
};

TEST(CliStates, EnergyLinesEqualSeparateCalls) {
  const test::TempDir dir;
  std::string text;
  for (const char* s : kStates) text += std::string(s) + "\n";
  const auto file = dir.write("states.jsonl", text);
  const auto r = runCommand(cli(statesCache()) + " energy --hand barrett --object glass --states " +
                            file.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = jsonLines(r.out);
  ASSERT_EQ(lines.size(), std::size(kStates));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i]["line"], i + 1);
    // The same placement as a single call: by state for every line (each line reports it).
    std::ostringstream state;
    state.precision(17);
    for (const auto& v : lines[i]["state"]) state << v.get<double>() << " ";
    const auto single = runCommand(
        cli(statesCache()) + " energy --hand barrett --object glass --state '" + state.str() + "'");
    ASSERT_EQ(single.exit_code, 0) << single.err;
    nlohmann::json expected = nlohmann::json::parse(single.out);
    expected["line"] = i + 1;
    EXPECT_EQ(lines[i]["legal"], expected["legal"]) << i;
    EXPECT_EQ(lines[i]["colliding_links"], expected["colliding_links"]) << i;
    if (expected["legal"].get<bool>()) {
      EXPECT_NEAR(lines[i]["energy"].get<double>(), expected["energy"].get<double>(),
                  1e-9 * expected["energy"].get<double>())
          << i;
    }
  }
  // The last line puts the palm inside the glass.
  EXPECT_FALSE(lines.back()["legal"].get<bool>());
}

TEST(CliStates, BadLinesAreNamedAndTheRestGoOn) {
  const test::TempDir dir;
  const auto file =
      dir.write("mixed.jsonl", std::string(kStates[1]) + "\n{ not json\n\n[1, 2, 3]\n" +
                                   R"({"pose": [0, 0, 300, 2, 0, 0, 0], "dofs": [0, 0, 0, 0]})" +
                                   "\n" + kStates[0] + "\n");
  const auto r = runCommand(cli(statesCache()) + " energy --hand barrett --object glass --states " +
                            file.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("3 lines failed"), std::string::npos) << r.err;
  const auto lines = jsonLines(r.out);
  ASSERT_EQ(lines.size(), 5u);  // the blank line 3 gives none
  const int numbers[] = {1, 2, 4, 5, 6};
  for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(lines[i]["line"], numbers[i]);
  EXPECT_FALSE(lines[0].contains("error"));
  EXPECT_NE(lines[1]["error"].get<std::string>().find("mixed.jsonl:2: not JSON"),
            std::string::npos);
  EXPECT_NE(lines[2]["error"].get<std::string>().find(":4: state"), std::string::npos);
  EXPECT_NE(lines[3]["error"].get<std::string>().find("unit quaternion"), std::string::npos);
  EXPECT_TRUE(lines[4]["legal"].get<bool>());
}

TEST(CliStates, QualityLinesEqualSeparateCallsAndStdinWorks) {
  const test::TempDir dir;
  const auto file = dir.write("q.jsonl", std::string(kStates[0]) + "\n" + kStates[2] + "\n");
  const auto r = runCommand("cat " + file.string() + " | " + cli(statesCache()) +
                            " quality --hand barrett --object glass --states -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = jsonLines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  const auto single = runCommand(cli(statesCache()) +
                                 " quality --hand barrett --object glass --pose '0 0 300 0 1 0 0'"
                                 " --dofs '0 0.5 0.5 0.5'");
  ASSERT_EQ(single.exit_code, 0) << single.err;
  nlohmann::json expected = nlohmann::json::parse(single.out);
  expected["line"] = 1;
  EXPECT_EQ(lines[0], expected);
}

TEST(CliStates, ConflictingSourcesAreAUsageError) {
  const test::TempDir dir;
  const auto r = runCommand(cli(statesCache()) +
                            " energy --hand barrett --object glass --states x --state '1'");
  EXPECT_EQ(r.exit_code, 2);
  const auto missing = runCommand(cli(statesCache()) +
                                  " energy --hand barrett --object glass --states /no/such.jsonl");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/no/such.jsonl"), std::string::npos) << missing.err;
}

TEST(CliCache, IsWrittenReusedDisabledAndRepaired) {
  const test::TempDir dir;
  const std::string energy =
      " energy --hand barrett --object glass --pose '0 0 300 0 1 0 0' --dofs '0 0.5 0.5 0.5'";
  const auto cold = runCommand(cli(dir.path()) + energy);
  ASSERT_EQ(cold.exit_code, 0) << cold.err;
  const auto cache_dir = dir.path() / "evograsp";
  // The object's distance field and triangle bins, each distinct link's sphere tree, and the
  // fields and bins of the links that self-collision tests search. The object's field is by
  // far the largest file.
  std::vector<std::filesystem::path> files(1);
  std::set<std::string> kinds;
  for (const auto& e : std::filesystem::directory_iterator(cache_dir)) {
    const std::string name = e.path().filename().string();
    kinds.insert(name.substr(0, name.rfind('-')));
    if (name.rfind("distance-field-", 0) == 0 &&
        (files[0].empty() || e.file_size() > std::filesystem::file_size(files[0])))
      files[0] = e.path();
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"distance-field", "sphere-tree", "triangle-bins"}));
  ASSERT_FALSE(files[0].empty());
  const auto warm = runCommand(cli(dir.path()) + energy);
  ASSERT_EQ(warm.exit_code, 0) << warm.err;
  EXPECT_EQ(warm.out, cold.out);
  EXPECT_EQ(warm.err.find("cache:"), std::string::npos) << warm.err;

  // --no-cache neither reads nor writes: a removed file stays removed.
  std::filesystem::remove(files[0]);
  const auto off = runCommand(cli(dir.path()) + energy + " --no-cache");
  ASSERT_EQ(off.exit_code, 0) << off.err;
  EXPECT_EQ(off.out, cold.out);
  EXPECT_FALSE(std::filesystem::exists(files[0]));

  // A truncated file: a note, the same answer, and a whole file again.
  runCommand(cli(dir.path()) + energy);
  const auto size = std::filesystem::file_size(files[0]);
  std::filesystem::resize_file(files[0], size / 3);
  const auto repaired = runCommand(cli(dir.path()) + energy);
  ASSERT_EQ(repaired.exit_code, 0) << repaired.err;
  EXPECT_EQ(repaired.out, cold.out);
  EXPECT_NE(repaired.err.find("rebuilding"), std::string::npos) << repaired.err;
  EXPECT_EQ(std::filesystem::file_size(files[0]), size);
}

}  // namespace
}  // namespace evograsp
