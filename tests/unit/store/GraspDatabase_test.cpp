// The grasp database: its schema and migrations, round trips of runs, grasps and contacts, one
// job stored once, merges that are idempotent, and clear refusals (a newer schema, an older one
// opened read-only, a database another process has locked).
#include "core/store/GraspDatabase.h"

#include <gtest/gtest.h>

#include <thread>

#include "core/Errors.h"
#include "core/store/Sqlite.h"
#include "support/TempDir.h"

namespace evograsp::store {
namespace {

RunRecord run(const std::string& job, const std::string& object, double epsilon) {
  RunRecord r;
  r.job = job;
  r.hand = {"hand-hash", "Barrett", "/models/Barrett.xml"};
  r.object = {object + "-hash", object, "/models/" + object + ".xml"};
  r.planner = "evo";
  r.parameters = R"({"generations":"10"})";
  r.seed = 3;
  r.version = "0.1.0";
  r.seconds = 1.25;
  for (int rank = 1; rank <= 2; ++rank) {
    GraspRecord g;
    g.rank = rank;
    g.state = {0.1, -0.2, 1.0 / 3.0};
    g.X_OH.linear() =
        Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    g.X_OH.translation() = Eigen::Vector3d(1.5, -2.25, 100.0 / 7.0);
    g.dofs = Eigen::Vector4d(0.1, 0.2, 0.3, M_PI);
    g.joints = Eigen::VectorXd::LinSpaced(8, 0.0, 1.0);
    g.q_pre = 12.5;
    g.epsilon = epsilon / rank;
    g.volume = 0.01;
    g.q_final = -(100 * g.epsilon + 30 * g.volume);
    g.force_closure = true;
    if (rank == 1) {
      g.physics_held = true;
      g.physics = R"({"held":true})";
    }
    g.contacts = {{1, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0, 0, 1), 0.4},
                  {4, Eigen::Vector3d(-1, 0.5, 1e-3), Eigen::Vector3d(1, 0, 0), 0.3}};
    r.grasps.push_back(g);
  }
  return r;
}

void expectSameGrasp(const GraspRecord& a, const GraspRecord& b) {
  EXPECT_EQ(a.rank, b.rank);
  EXPECT_EQ(a.state, b.state);
  // Stored as text with 17 digits: the poses and numbers come back bit for bit.
  EXPECT_TRUE(a.X_OH.translation() == b.X_OH.translation());
  EXPECT_TRUE(a.X_OH.linear().isApprox(b.X_OH.linear(), 1e-15));
  EXPECT_EQ(a.dofs, b.dofs);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.epsilon, b.epsilon);
  EXPECT_EQ(a.q_final, b.q_final);
  EXPECT_EQ(a.physics_held, b.physics_held);
  EXPECT_EQ(a.physics, b.physics);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].link, b.contacts[i].link);
    EXPECT_EQ(a.contacts[i].point_O, b.contacts[i].point_O);
    EXPECT_EQ(a.contacts[i].normal_O, b.contacts[i].normal_O);
  }
}

TEST(GraspDatabase, ANewDatabaseHasTheCurrentSchemaAndRoundTripsRuns) {
  test::TempDir dir;
  const auto file = dir.path() / "g.sqlite";
  const RunRecord a = run("job-a", "glass", 0.2);
  {
    GraspDatabase db(file);
    EXPECT_EQ(db.schemaVersion(), GraspDatabase::kSchemaVersion);
    EXPECT_TRUE(db.add(a));
    EXPECT_FALSE(db.add(a)) << "a job is stored once";
  }
  const GraspDatabase db(file, GraspDatabase::Access::ReadOnly);
  const std::vector<RunRecord> runs = db.runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].job, "job-a");
  EXPECT_EQ(runs[0].object.hash, "glass-hash");
  EXPECT_EQ(runs[0].parameters, a.parameters);
  EXPECT_EQ(runs[0].seed, 3u);
  ASSERT_EQ(runs[0].grasps.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) expectSameGrasp(runs[0].grasps[i], a.grasps[i]);
  EXPECT_EQ(db.jobs(), (std::set<std::string>{"job-a"}));
}

TEST(GraspDatabase, GraspsComeBestFirstPerObject) {
  test::TempDir dir;
  GraspDatabase db(dir.path() / "g.sqlite");
  db.add(run("a", "glass", 0.2));
  db.add(run("b", "mug", 0.5));
  db.add(run("c", "glass", 0.3));
  const auto glass = db.grasps("glass");
  ASSERT_EQ(glass.size(), 4u);
  for (std::size_t i = 1; i < glass.size(); ++i)
    EXPECT_GE(glass[i - 1].grasp.epsilon, glass[i].grasp.epsilon);
  EXPECT_EQ(glass[0].job, "c");
  EXPECT_EQ(glass[0].grasp.epsilon, 0.3);
  EXPECT_EQ(db.grasps("/models/mug.xml", 1).size(), 1u);
  EXPECT_EQ(db.grasps("", 0).size(), 6u);
  EXPECT_TRUE(db.grasps("bottle").empty());
}

TEST(GraspDatabase, MergesAddWhatIsMissingAndAreIdempotent) {
  test::TempDir dir;
  {
    GraspDatabase a(dir.path() / "a.sqlite"), b(dir.path() / "b.sqlite");
    a.add(run("1", "glass", 0.2));
    a.add(run("2", "mug", 0.3));
    b.add(run("2", "mug", 0.3));  // the same job in two shards
    b.add(run("3", "glass", 0.4));
  }
  GraspDatabase all(dir.path() / "all.sqlite");
  EXPECT_EQ(all.merge(dir.path() / "a.sqlite"), 2u);
  EXPECT_EQ(all.merge(dir.path() / "b.sqlite"), 1u);
  EXPECT_EQ(all.merge(dir.path() / "a.sqlite"), 0u);
  EXPECT_EQ(all.merge(dir.path() / "b.sqlite"), 0u);
  EXPECT_EQ(all.merge(dir.path() / "all.sqlite"), 0u);
  EXPECT_EQ(all.jobs(), (std::set<std::string>{"1", "2", "3"}));
  EXPECT_EQ(all.grasps().size(), 6u);
  // The two glass runs share one object row: objects are keyed by content hash.
  Sqlite raw(dir.path() / "all.sqlite", Sqlite::Access::ReadOnly);
  Statement s = raw.prepare("SELECT COUNT(*) FROM objects");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.integer(0), 2);
}

TEST(GraspDatabase, AnOlderSchemaIsMigratedWithItsRuns) {
  test::TempDir dir;
  const auto file = dir.path() / "v1.sqlite";
  createGraspDatabaseAtVersion(file, 1);
  {
    Sqlite raw(file, Sqlite::Access::ReadWrite);
    raw.exec(
        "INSERT INTO runs(job, hand_name, hand_path, object_name, object_path, planner, "
        "parameters, seed, version, seconds, status, error) VALUES('old', 'Barrett', 'b.xml', "
        "'glass', 'g.xml', 'sa', '{}', 1, '0.0.9', 2.0, 'done', '')");
    raw.exec(
        "INSERT INTO grasps(run_id, rank, state, pose, dofs, joints, q_pre, q_final, epsilon, "
        "volume, force_closure) VALUES(1, 1, '0.5', '1 2 3 1 0 0 0', '0.1', '0.2', 3.0, -5.0, "
        "0.05, 0.01, 1)");
  }
  EXPECT_THROW(GraspDatabase(file, GraspDatabase::Access::ReadOnly), Error);
  const GraspDatabase db(file);
  EXPECT_EQ(db.schemaVersion(), 2);
  const auto grasps = db.grasps();
  ASSERT_EQ(grasps.size(), 1u);
  EXPECT_EQ(grasps[0].job, "old");
  EXPECT_EQ(grasps[0].grasp.epsilon, 0.05);
  EXPECT_FALSE(grasps[0].grasp.physics_held.has_value());
  EXPECT_EQ(grasps[0].grasp.X_OH.translation(), Eigen::Vector3d(1, 2, 3));
}

TEST(GraspDatabase, BadDatabasesGetClearErrors) {
  test::TempDir dir;
  const auto newer = dir.path() / "newer.sqlite";
  { Sqlite(newer, Sqlite::Access::ReadWrite).exec("PRAGMA user_version = 99"); }
  try {
    GraspDatabase db(newer);
    ADD_FAILURE() << "a newer schema was opened";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 99 is newer"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(GraspDatabase(dir.path() / "missing.sqlite", GraspDatabase::Access::ReadOnly),
               Error);
  const auto text = dir.write("text.sqlite", "not a database, just text long enough to matter\n");
  EXPECT_THROW(GraspDatabase db(text), Error);
  // Another process holds the write lock past the wait: the message says so.
  const auto locked = dir.path() / "locked.sqlite";
  GraspDatabase db(locked);
  Sqlite other(locked, Sqlite::Access::ReadWrite);
  other.exec("BEGIN EXCLUSIVE");
  try {
    db.add(run("x", "glass", 0.1));
    ADD_FAILURE() << "a locked database was written";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another process holds it"), std::string::npos)
        << e.what();
  }
  other.exec("ROLLBACK");
  EXPECT_TRUE(db.add(run("x", "glass", 0.1)));
}

}  // namespace
}  // namespace evograsp::store
