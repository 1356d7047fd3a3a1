#pragma once

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/store/GraspRecord.h"

namespace evograsp::store {

class Sqlite;

// A grasp database on SQLite (WAL mode): hands and objects keyed by content hash, runs keyed by
// job, their grasps and each grasp's contacts. Each run is stored in one transaction, so a
// process killed at any moment leaves every earlier run whole and no part of its current one.
// One connection: use it from one thread at a time.
class GraspDatabase {
 public:
  // v1: hands, objects, runs, grasps, contacts. v2: each grasp's physics result.
  static constexpr int kSchemaVersion = 2;
  enum class Access { ReadOnly, ReadWrite };

  // ReadWrite creates the file, or migrates an older schema. A schema newer than this build's is
  // refused with its version; so is an older one opened read-only (it needs migrating first).
  explicit GraspDatabase(const std::filesystem::path& file, Access access = Access::ReadWrite);
  ~GraspDatabase();
  GraspDatabase(const GraspDatabase&) = delete;
  GraspDatabase& operator=(const GraspDatabase&) = delete;

  int schemaVersion() const { return version_; }
  const std::filesystem::path& file() const;

  std::set<std::string> jobs() const;
  // False, storing nothing, when the job is stored already.
  bool add(const RunRecord& run);
  // Every run with its grasps and contacts, in the order stored.
  std::vector<RunRecord> runs() const;
  // Grasps, best ε first, of objects whose name or path is `object` (every object when empty);
  // at most `limit` (0: all).
  std::vector<StoredGrasp> grasps(const std::string& object = "", std::size_t limit = 0) const;
  // Adds the runs of another database that this one lacks; returns how many.
  std::size_t merge(const std::filesystem::path& other);

 private:
  std::unique_ptr<Sqlite> db_;
  int version_ = 0;
};

// For tests of the migrations: a new database file at an older schema version.
void createGraspDatabaseAtVersion(const std::filesystem::path& file, int version);

}  // namespace evograsp::store
