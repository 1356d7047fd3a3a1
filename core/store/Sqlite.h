#pragma once

// The SQLite seam: nothing else in EvoGrasp includes sqlite3.h. A connection and its prepared
// statements, each error an evograsp::Error naming the database file and SQLite's reason.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace evograsp::store {

class Statement;

class Sqlite {
 public:
  enum class Access { ReadOnly, ReadWrite };
  // ReadWrite creates the file when it is missing. Waits up to 10 s for another writer's lock.
  Sqlite(const std::filesystem::path& file, Access access);
  ~Sqlite();
  Sqlite(const Sqlite&) = delete;
  Sqlite& operator=(const Sqlite&) = delete;

  void exec(const std::string& sql);
  Statement prepare(const std::string& sql);
  std::int64_t lastInsertId() const;
  const std::filesystem::path& file() const { return file_; }
  // "FILE: what: SQLite's message", as every error of this connection reads.
  [[noreturn]] void fail(const std::string& what) const;

  // BEGIN IMMEDIATE … COMMIT, rolled back when destroyed uncommitted (an exception).
  class Transaction {
   public:
    explicit Transaction(Sqlite& db);
    ~Transaction();
    void commit();

   private:
    Sqlite& db_;
    bool done_ = false;
  };

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Sqlite& db, sqlite3_stmt* statement);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& operator=(Statement&&) = delete;

  // Parameters count from 1, as in SQL.
  Statement& bind(int index, double value);
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, const std::string& value);
  Statement& bind(int index, std::nullopt_t);
  // True while there is a row to read; false when done.
  bool step();
  // Runs a statement that returns no rows, then makes it ready to run again.
  void run();
  void reset();

  // Columns count from 0.
  bool isNull(int column) const;
  double real(int column) const;
  std::int64_t integer(int column) const;
  std::string text(int column) const;

 private:
  Sqlite& db_;
  sqlite3_stmt* statement_ = nullptr;
};

}  // namespace evograsp::store
