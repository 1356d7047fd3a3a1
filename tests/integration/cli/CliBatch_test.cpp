// Grasp datasets from the command line: batch plans every job into a database and resumes,
// a batch killed (kill -9) at any moment and run again ends with the grasps of an uninterrupted
// batch, four shards merged give the whole batch, and every exported grasp re-scores the same
// with `quality`. The test gripper (MJCF) on small boxes, with a short search, keeps it quick.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/TempDir.h"
#include "support/TestMeshes.h"
#include "support/TestMjcf.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

class CliBatch : public ::testing::Test {
 protected:
  CliBatch() {
    hand_ = dir_.write("gripper.xml", test::kParallelGripperMjcf).string();
    dir_.write("objects/cube.off", test::boxOff(Eigen::Vector3d::Constant(50)));
    dir_.write("objects/same-cube.off", test::boxOff(Eigen::Vector3d::Constant(50)));
    dir_.write("objects/box.off", test::boxOff(Eigen::Vector3d(40, 30, 30)));
    dir_.write("objects/broken.off", "OFF\n3 1 0\n0 0 0\n");
  }
  std::string batch(const std::string& db, const std::string& extra = "") const {
    return cli_ + " batch --hand " + hand_ + " --objects " + (dir_.path() / "objects").string() +
           " --contacts auto --seeds 1-2 --chains 8 --chain-steps 800 --final-grasps 2 --db " +
           (dir_.path() / db).string() + " " + extra;
  }
  // Every stored grasp as (job, rank, ε), and how many times each appears.
  std::map<std::string, int> graspSet(const std::string& db) const {
    const auto r =
        test::runCommand(cli_ + " db export --format jsonl --db " + (dir_.path() / db).string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::map<std::string, int> set;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {
      const auto g = nlohmann::json::parse(line);
      std::ostringstream key;
      key.precision(17);
      key << g["job"].get<std::string>() << " " << g["rank"] << " " << g["epsilon"].get<double>();
      ++set[key.str()];
    }
    return set;
  }
  test::TempDir dir_;
  std::string cli_ = test::cliPath().string(), hand_;
};

TEST_F(CliBatch, StoresEveryJobOnceAndResumes) {
  const auto first = test::runCommand(batch("g.sqlite"));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto j = nlohmann::json::parse(first.out);
  // 4 objects × 2 seeds; the cube's copy is the same object, so its jobs are repeats.
  EXPECT_EQ(j["jobs_in_shard"], 8);
  EXPECT_EQ(j["repeats"], 2);
  EXPECT_EQ(j["run"], 6);
  EXPECT_EQ(j["failed"], 2) << "the broken mesh's jobs are stored with their error";
  EXPECT_GT(j["grasps"].get<int>(), 0);
  EXPECT_NE(first.err.find("ETA"), std::string::npos) << first.err;
  const auto again = test::runCommand(batch("g.sqlite"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto k = nlohmann::json::parse(again.out);
  EXPECT_EQ(k["run"], 0);
  EXPECT_EQ(k["already_done"], 6);

  const auto top = test::runCommand(cli_ + " db top --k 3 --object box --db " +
                                    (dir_.path() / "g.sqlite").string());
  ASSERT_EQ(top.exit_code, 0) << top.err;
  const auto best = nlohmann::json::parse(top.out)["grasps"];
  ASSERT_FALSE(best.empty());
  for (std::size_t i = 1; i < best.size(); ++i)
    EXPECT_GE(best[i - 1]["epsilon"].get<double>(), best[i]["epsilon"].get<double>());
  // Each exported grasp, closed again from its pre-grasp by `quality`, scores the same.
  const auto exported = test::runCommand(cli_ + " db export --format jsonl --db " +
                                         (dir_.path() / "g.sqlite").string());
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  std::istringstream lines(exported.out);
  int rescored = 0;
  for (std::string line; std::getline(lines, line);) {
    const auto g = nlohmann::json::parse(line);
    std::ostringstream state;
    state.precision(17);
    for (const double v : g["state"]) state << v << " ";
    const auto q = test::runCommand(
        cli_ + " quality --contacts auto --hand " + g["hand"].get<std::string>() + " --object " +
        g["object"].get<std::string>() + " --state \"" + state.str() + "\"");
    ASSERT_EQ(q.exit_code, 0) << q.err;
    const auto score = nlohmann::json::parse(q.out);
    EXPECT_EQ(score["epsilon"].get<double>(), g["epsilon"].get<double>());
    EXPECT_EQ(score["volume"].get<double>(), g["volume"].get<double>());
    EXPECT_EQ(score["dofs"], g["dofs"]);
    ++rescored;
  }
  EXPECT_EQ(rescored, j["grasps"].get<int>());
}

TEST_F(CliBatch, KilledBatchesResumeToTheUninterruptedGrasps) {
  ASSERT_EQ(test::runCommand(batch("whole.sqlite", "--jobs 1")).exit_code, 0);
  const auto whole = graspSet("whole.sqlite");
  ASSERT_FALSE(whole.empty());
  for (const double after : {0.4, 0.9, 1.5}) {
    std::ostringstream script;
    script << batch("killed.sqlite", "--jobs 1") << " >/dev/null 2>&1 & p=$!; sleep " << after
           << "; kill -9 $p; wait $p";
    test::runCommand(script.str());
  }
  const auto finish = test::runCommand(batch("killed.sqlite", "--jobs 1"));
  ASSERT_EQ(finish.exit_code, 0) << finish.err;
  const auto killed = graspSet("killed.sqlite");
  EXPECT_EQ(killed, whole);
  for (const auto& [key, count] : killed) EXPECT_EQ(count, 1) << "a duplicate: " << key;
}

TEST_F(CliBatch, FourShardsMergeToTheWholeBatch) {
  ASSERT_EQ(test::runCommand(batch("whole.sqlite")).exit_code, 0);
  std::string merge = cli_ + " db merge";
  std::set<std::string> jobs_seen;
  int jobs_in_shards = 0;
  for (int i = 0; i < 4; ++i) {
    const std::string db = "shard" + std::to_string(i) + ".sqlite";
    const auto r = test::runCommand(batch(db, "--shard " + std::to_string(i) + "/4"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    jobs_in_shards += nlohmann::json::parse(r.out)["jobs_in_shard"].get<int>();
    // Disjoint: no job of this shard is in an earlier one.
    std::set<std::string> jobs;
    for (const auto& [key, count] : graspSet(db)) jobs.insert(key.substr(0, key.find(' ')));
    for (const std::string& job : jobs) EXPECT_TRUE(jobs_seen.insert(job).second) << job;
    merge += " " + (dir_.path() / db).string();
  }
  EXPECT_EQ(jobs_in_shards, 8) << "the shards together hold every job";
  merge += " --out " + (dir_.path() / "merged.sqlite").string();
  ASSERT_EQ(test::runCommand(merge).exit_code, 0);
  EXPECT_EQ(graspSet("merged.sqlite"), graspSet("whole.sqlite"));
  const auto twice = test::runCommand(merge);
  ASSERT_EQ(twice.exit_code, 0) << twice.err;
  // Kept in a variable: items() of a temporary would outlive it in the loop.
  const auto again = nlohmann::json::parse(twice.out);
  for (const auto& [file, added] : again["added_runs"].items())
    EXPECT_EQ(added, 0) << file << ": a merge again adds nothing";
  EXPECT_EQ(graspSet("merged.sqlite"), graspSet("whole.sqlite"));
}

TEST_F(CliBatch, BadArgumentsAreRefused) {
  for (const char* shard : {"4/4", "1/0", "x/2", "1"}) {
    const auto r = test::runCommand(batch("g.sqlite", std::string("--shard ") + shard));
    EXPECT_EQ(r.exit_code, 2) << shard << ": " << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
  dir_.write("empty/readme.txt", "no meshes here\n");
  const auto empty = test::runCommand(cli_ + " batch --hand " + hand_ + " --objects " +
                                      (dir_.path() / "empty").string() + " --db " +
                                      (dir_.path() / "e.sqlite").string());
  EXPECT_EQ(empty.exit_code, 1) << empty.err;
  EXPECT_NE(empty.err.find("no object or mesh files"), std::string::npos) << empty.err;
  // Not a database: refused with the file named, nothing written over it.
  dir_.write("text.sqlite", std::string(4096, 'x'));
  const auto refused = test::runCommand(batch("text.sqlite"));
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("text.sqlite"), std::string::npos) << refused.err;
}

}  // namespace
}  // namespace evograsp
