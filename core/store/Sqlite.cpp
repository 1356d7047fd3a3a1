#include "core/store/Sqlite.h"

#include <sqlite3.h>

#include "core/Errors.h"

namespace evograsp::store {

Sqlite::Sqlite(const std::filesystem::path& file, Access access) : file_(file) {
  if (access == Access::ReadOnly && !std::filesystem::exists(file))
    throw Error(file.string() + ": no such grasp database");
  const int flags = access == Access::ReadOnly ? SQLITE_OPEN_READONLY
                                               : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(file.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error(file.string() + ": cannot open the grasp database: " + message);
  }
  sqlite3_busy_timeout(db_, 10000);
  sqlite3_extended_result_codes(db_, 1);
}

Sqlite::~Sqlite() {
  sqlite3_close(db_);
}

void Sqlite::fail(const std::string& what) const {
  const int code = sqlite3_errcode(db_);
  std::string reason = sqlite3_errmsg(db_);
  if ((code & 0xff) == SQLITE_BUSY || (code & 0xff) == SQLITE_LOCKED)
    reason += " (another process holds it; try again once it is done)";
  else if ((code & 0xff) == SQLITE_READONLY)
    reason += " (the file or its folder is read-only)";
  throw Error(file_.string() + ": " + what + ": " + reason);
}

void Sqlite::exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    sqlite3_free(message);
    fail("cannot run \"" + sql.substr(0, 60) + "\"");
  }
}

Statement Sqlite::prepare(const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK)
    fail("cannot prepare \"" + sql.substr(0, 60) + "\"");
  return Statement(*this, s);
}

std::int64_t Sqlite::lastInsertId() const {
  return sqlite3_last_insert_rowid(db_);
}

Sqlite::Transaction::Transaction(Sqlite& db) : db_(db) {
  db_.exec("BEGIN IMMEDIATE");
}

Sqlite::Transaction::~Transaction() {
  if (!done_) sqlite3_exec(db_.db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

void Sqlite::Transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

Statement::Statement(Sqlite& db, sqlite3_stmt* statement) : db_(db), statement_(statement) {}

Statement::~Statement() {
  sqlite3_finalize(statement_);
}

Statement::Statement(Statement&& other) noexcept : db_(other.db_), statement_(other.statement_) {
  other.statement_ = nullptr;
}

Statement& Statement::bind(int index, double value) {
  if (sqlite3_bind_double(statement_, index, value) != SQLITE_OK) db_.fail("cannot bind a number");
  return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(statement_, index, value) != SQLITE_OK) db_.fail("cannot bind an integer");
  return *this;
}

Statement& Statement::bind(int index, const std::string& value) {
  if (sqlite3_bind_text(statement_, index, value.c_str(), static_cast<int>(value.size()),
                        SQLITE_TRANSIENT) != SQLITE_OK)
    db_.fail("cannot bind a text");
  return *this;
}

Statement& Statement::bind(int index, std::nullopt_t) {
  if (sqlite3_bind_null(statement_, index) != SQLITE_OK) db_.fail("cannot bind null");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.fail("cannot run \"" + std::string(sqlite3_sql(statement_)).substr(0, 60) + "\"");
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

bool Statement::isNull(int column) const {
  return sqlite3_column_type(statement_, column) == SQLITE_NULL;
}

double Statement::real(int column) const {
  return sqlite3_column_double(statement_, column);
}

std::int64_t Statement::integer(int column) const {
  return sqlite3_column_int64(statement_, column);
}

std::string Statement::text(int column) const {
  const auto* p = sqlite3_column_text(statement_, column);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)))
           : std::string();
}

}  // namespace evograsp::store
