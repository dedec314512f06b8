#include "server/store/database.h"

#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace curio::server {

namespace fs = std::filesystem;

Database::Database(const fs::path& data_dir) : dir_(data_dir), file_(data_dir / "curio.sqlite") {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec)
    throw StoreError(StoreError::Cause::kUnavailable,
                     "cannot create the data folder " + dir_.string() + ": " + ec.message());
  // SQLite would open a store on a read-only folder read-only, and the first
  // write would fail later, far from the cause: refuse here, naming it.
  if (::access(dir_.c_str(), W_OK) != 0) {
    const int error = errno;
    throw StoreError(StoreError::Cause::kReadOnly, "the data folder " + dir_.string() + " cannot be written: " +
                                                       std::strerror(error) +
                                                       " (the server needs a writable data folder: --data)");
  }
  const int rc = sqlite3_open_v2(file_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                                 nullptr);
  if (rc != SQLITE_OK) {
    const int os_error = db_ ? sqlite3_system_errno(db_) : 0;
    sqlite3_close(db_);
    db_ = nullptr;
    const bool denied = os_error == EACCES || os_error == EPERM || os_error == EROFS;
    throw StoreError(denied ? StoreError::Cause::kReadOnly : StoreError::Cause::kUnavailable,
                     "cannot open the store " + file_.string() + ": " +
                         (os_error ? std::strerror(os_error) : sqlite3_errstr(rc)) +
                         (denied ? " (the data folder must be writable by this user)" : ""));
  }
  if (sqlite3_db_readonly(db_, "main") == 1) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(StoreError::Cause::kReadOnly,
                     "the store " + file_.string() + " can only be read (the file must be writable by this user)");
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 5000);
  run("PRAGMA journal_mode=WAL");
  run("PRAGMA synchronous=NORMAL");
}

Database::~Database() { sqlite3_close(db_); }

void Database::fail(int rc, const std::string& doing) const {
  const int primary = rc & 0xFF;
  const int os_error = sqlite3_system_errno(db_);
  const std::string cause = std::string(sqlite3_errmsg(db_)) + (os_error ? std::string(" (") + std::strerror(os_error) + ")" : "");
  if (primary == SQLITE_FULL || os_error == ENOSPC)
    throw StoreError(StoreError::Cause::kFull, "the disk holding " + dir_.string() + " is full (" + doing + ")");
  if (primary == SQLITE_READONLY || os_error == EROFS || os_error == EACCES)
    throw StoreError(StoreError::Cause::kReadOnly,
                     "the store " + file_.string() + " cannot be written (" + doing + "): " + cause);
  if (primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB)
    throw StoreError(StoreError::Cause::kCorrupt, "the store " + file_.string() + " is damaged (" + doing + "): " + cause);
  if (primary == SQLITE_CANTOPEN || primary == SQLITE_IOERR)
    throw StoreError(StoreError::Cause::kUnavailable, "the store " + file_.string() + " failed (" + doing + "): " + cause);
  throw StoreError(StoreError::Cause::kOther, "store " + file_.string() + ": " + doing + ": " + cause);
}

void Database::run(const std::string& sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  sqlite3_free(err);
  if (rc != SQLITE_OK) fail(rc, sql.substr(0, 40));
}

Database::Statement::Statement(Database& db, const char* sql) : db_(db) {
  const int rc = sqlite3_prepare_v2(db.db_, sql, -1, &stmt_, nullptr);
  if (rc != SQLITE_OK) db.fail(rc, "preparing a statement");
}

Database::Statement::~Statement() { sqlite3_finalize(stmt_); }

Database::Statement& Database::Statement::bind(int i, std::int64_t v) {
  sqlite3_bind_int64(stmt_, i, v);
  return *this;
}
Database::Statement& Database::Statement::bind(int i, double v) {
  sqlite3_bind_double(stmt_, i, v);
  return *this;
}
Database::Statement& Database::Statement::bind(int i, const std::string& v) {
  sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  return *this;
}

bool Database::Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.fail(rc, "running a statement");
}

std::int64_t Database::Statement::integer(int c) const { return sqlite3_column_int64(stmt_, c); }
double Database::Statement::real(int c) const { return sqlite3_column_double(stmt_, c); }
std::string Database::Statement::text(int c) const {
  const auto* t = sqlite3_column_text(stmt_, c);
  return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, c)))
           : std::string();
}

Database::Use::Use(Database& db, bool transaction) : db_(db), lock_(db.mutex_) {
  if (transaction) {
    db_.run("BEGIN IMMEDIATE");
    open_transaction_ = true;
  }
}

Database::Use::~Use() {
  if (open_transaction_) sqlite3_exec(db_.db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

void Database::Use::exec(const std::string& sql) { db_.run(sql); }
std::int64_t Database::Use::last_insert_id() const { return sqlite3_last_insert_rowid(db_.db_); }
int Database::Use::changes() const { return sqlite3_changes(db_.db_); }

void Database::Use::commit() {
  db_.run("COMMIT");
  open_transaction_ = false;
}

}  // namespace curio::server
