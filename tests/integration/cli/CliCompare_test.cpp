// evograsp-cli compare on a small matrix of the built-in models: the tables, the run log and the
// plots it writes, and the mistakes it refuses before running anything.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/TempDir.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

// Headless for real: the plots must not need a display even if the test runner has one.
std::string compare() {
  return "env -u DISPLAY -u XAUTHORITY " + test::cliPath().string() + " compare";
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, by);) parts.push_back(part);
  if (!text.empty() && text.back() == by && by == ',') parts.emplace_back();
  return parts;
}

// Width and height from a PNG's IHDR chunk (bytes 16-23, big-endian), or {-1, -1}.
std::pair<long, long> pngSize(const std::filesystem::path& file) {
  const std::string bytes = slurp(file);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {-1, -1};
  const auto be32 = [&](std::size_t at) {
    long v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v * 256 + static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

TEST(CliCompare, SmallMatrixWritesTablesRunLogAndPlots) {
  const test::TempDir dir;
  const auto pairs =
      dir.write("pairs.txt", "# two built-in pairs\nbarrett glass\nhuman mug  # ok\n");
  const auto out = dir.path() / "out";
  const auto r = test::runCommand(compare() + " --pairs " + pairs.string() +
                                  " --planners sa,random --steps 31000 --evaluations 2000"
                                  " --final-grasps 2 --seeds 1-2 --jobs 2 --plot-size 640x480"
                                  " --out-dir " +
                                  out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("[8/8]"), std::string::npos) << r.err;

  // summary.csv: a header and one row per pair and planner, with sane statistics.
  const std::vector<std::string> lines = split(slurp(out / "summary.csv"), '\n');
  ASSERT_EQ(lines.size(), 5u) << slurp(out / "summary.csv");
  const std::vector<std::string> header = split(lines[0], ',');
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* name : {"pair", "planner", "runs", "failed", "mean", "sd", "median", "best",
                           "worst", "mean_seconds", "mean_evaluations", "mean_force_closure_final",
                           "runs_with_force_closure", "error"})
    ASSERT_TRUE(column.count(name)) << "summary.csv lacks " << name;

  const auto json_text = slurp(out / "summary.json");
  const auto summary = nlohmann::json::parse(json_text);
  EXPECT_EQ(summary, nlohmann::json::parse(r.out)) << "stdout is summary.json";
  ASSERT_EQ(summary["summary"].size(), 4u);
  EXPECT_EQ(summary["runs"].size(), 8u);
  EXPECT_FALSE(summary["interrupted"].get<bool>());

  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = split(lines[i], ',');
    ASSERT_EQ(f.size(), header.size()) << lines[i];
    const auto number = [&](const char* name) { return std::stod(f[column[name]]); };
    const double mean = number("mean"), sd = number("sd"), best = number("best"),
                 worst = number("worst");
    EXPECT_TRUE(std::isfinite(mean)) << lines[i];
    EXPECT_GE(sd, 0.0) << lines[i];
    EXPECT_LE(best, mean) << lines[i];
    EXPECT_LE(mean, worst) << lines[i];
    EXPECT_EQ(f[column["runs"]], "2");
    EXPECT_EQ(f[column["failed"]], "0");
    EXPECT_EQ(f[column["error"]], "");
    // The JSON row of the same pair and planner says the same.
    const nlohmann::json& j = summary["summary"][i - 1];
    EXPECT_EQ(j["pair"], f[column["pair"]]);
    EXPECT_EQ(j["planner"], f[column["planner"]]);
    for (const char* name : {"mean", "sd", "median", "best", "worst", "mean_seconds",
                             "mean_evaluations", "mean_force_closure_final"})
      EXPECT_NEAR(j[name].get<double>(), number(name), 1e-8 * (1.0 + std::abs(number(name))))
          << name;
    EXPECT_EQ(j["runs_with_force_closure"].get<int>(),
              std::stoi(f[column["runs_with_force_closure"]]));
  }
  EXPECT_EQ(summary["summary"][0]["pair"], "barrett/glass");
  EXPECT_EQ(summary["summary"][0]["planner"], "sa");
  EXPECT_EQ(summary["summary"][3]["pair"], "human/mug");
  EXPECT_EQ(summary["summary"][3]["planner"], "random");

  // runs.jsonl: one line per run, with its measures.
  const std::vector<std::string> runs = split(slurp(out / "runs.jsonl"), '\n');
  ASSERT_EQ(runs.size(), 8u);
  for (const std::string& line : runs) {
    const auto run = nlohmann::json::parse(line);
    for (const char* field :
         {"pair", "hand", "object", "planner", "seed", "threads", "best_energy", "evaluations",
          "seconds", "final_seconds", "force_closure_final", "final_grasps", "error"})
      EXPECT_TRUE(run.contains(field)) << field << " in " << line;
    EXPECT_TRUE(run["error"].is_null()) << line;
    EXPECT_TRUE(run["best_energy"].is_number()) << line;
    EXPECT_EQ(run["final_grasps"], 2) << line;
    // Random: its 2,000 samples; SA: its 1,000 steps past K0 (plus its start, on some hands).
    const double evaluations = run["evaluations"].get<double>();
    EXPECT_NEAR(evaluations, run["planner"] == "random" ? 2000.0 : 1000.0,
                run["planner"] == "random" ? 0.0 : 1.0)
        << line;
  }

  // Two plots per pair, of the size asked for.
  for (const char* stem : {"barrett-glass", "human-mug"})
    for (const char* axis : {"-evaluations.png", "-seconds.png"}) {
      const auto png = out / (std::string(stem) + axis);
      ASSERT_TRUE(std::filesystem::exists(png)) << png;
      EXPECT_GT(std::filesystem::file_size(png), 1000u) << png;
      EXPECT_EQ(pngSize(png), std::make_pair(640L, 480L)) << png;
    }
  EXPECT_EQ(summary["plots"].size(), 4u);
}

TEST(CliCompare, PairsFileWithAMissingModelFailsBeforeRunning) {
  const test::TempDir dir;
  const auto pairs = dir.write("pairs.txt", "barrett glass\nbarrett no_such_object.xml\n");
  const auto out = dir.path() / "out";
  const auto r =
      test::runCommand(compare() + " --pairs " + pairs.string() +
                       " --planners random --evaluations 100 --seeds 1 --out-dir " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(pairs.string() + ":2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no_such_object.xml"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(std::filesystem::exists(out / "runs.jsonl")) << "nothing may run";
}

TEST(CliCompare, BadOptionsAreRefusedWithAReason) {
  const test::TempDir dir;
  struct Case {
    std::string args, says;
    int exit_code;
  } cases[] = {
      {" --planners sa,hill", "'hill'", 2},
      {" --seeds 1-", "--seeds", 2},
      {" --seeds 1-3,x", "--seeds", 2},
      {" --threads 0", "--threads", 1},
      {" --threads sa=-2", "--threads", 1},
      {" --threads ga=2", "'ga'", 2},
      {" --pairs " + (dir.path() / "absent.txt").string(), "absent.txt", 1},
      {" --planner sa", "--planners", 2},
  };
  for (const Case& c : cases) {
    const auto r = test::runCommand(compare() + " --pairs builtin --planners sa --seeds 1" +
                                    c.args + " --out-dir " + (dir.path() / "out").string());
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  // The valid planners are listed with the unknown one.
  const auto r =
      test::runCommand(compare() + " --planners hill --out-dir " + (dir.path() / "out").string());
  EXPECT_NE(r.err.find("evo, ga, sa, random"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace evograsp
