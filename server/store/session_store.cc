#include "server/store/session_store.h"

#include <sqlite3.h>

#include <stdexcept>

namespace curio::server {
namespace {

void check(sqlite3* db, int rc) {
  if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW)
    throw std::runtime_error(std::string("session store: ") + sqlite3_errmsg(db));
}

struct Stmt {
  Stmt(sqlite3* db, const char* sql) : db_(db) { check(db, sqlite3_prepare_v2(db, sql, -1, &s, nullptr)); }
  ~Stmt() { sqlite3_finalize(s); }
  sqlite3* db_;
  sqlite3_stmt* s = nullptr;
};

}  // namespace

SessionStore::SessionStore(const std::filesystem::path& data_dir) {
  std::filesystem::create_directories(data_dir);
  if (sqlite3_open_v2((data_dir / "curio.sqlite").c_str(), &db_,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK)
    throw std::runtime_error("session store: cannot open " + (data_dir / "curio.sqlite").string());
  sqlite3_busy_timeout(db_, 5000);
  check(db_, sqlite3_exec(db_,
                          "CREATE TABLE IF NOT EXISTS sessions (id INTEGER PRIMARY KEY AUTOINCREMENT, map_id INTEGER, "
                          "request TEXT, state TEXT, steps_done INTEGER DEFAULT 0, error TEXT DEFAULT '')",
                          nullptr, nullptr, nullptr));
}

SessionStore::~SessionStore() { sqlite3_close(db_); }

std::int64_t SessionStore::insert(std::int64_t map_id, const std::string& request_json, const std::string& state) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt st(db_, "INSERT INTO sessions (map_id, request, state) VALUES (?, ?, ?)");
  sqlite3_bind_int64(st.s, 1, map_id);
  sqlite3_bind_text(st.s, 2, request_json.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st.s, 3, state.c_str(), -1, SQLITE_TRANSIENT);
  check(db_, sqlite3_step(st.s));
  return sqlite3_last_insert_rowid(db_);
}

void SessionStore::update(std::int64_t id, const std::string& state, std::int64_t steps_done, const std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt st(db_, "UPDATE sessions SET state = ?, steps_done = ?, error = ? WHERE id = ?");
  sqlite3_bind_text(st.s, 1, state.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(st.s, 2, steps_done);
  sqlite3_bind_text(st.s, 3, error.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(st.s, 4, id);
  check(db_, sqlite3_step(st.s));
}

void SessionStore::update_request(std::int64_t id, const std::string& request_json) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt st(db_, "UPDATE sessions SET request = ? WHERE id = ?");
  sqlite3_bind_text(st.s, 1, request_json.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(st.s, 2, id);
  check(db_, sqlite3_step(st.s));
}

void SessionStore::remove(std::int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt st(db_, "DELETE FROM sessions WHERE id = ?");
  sqlite3_bind_int64(st.s, 1, id);
  check(db_, sqlite3_step(st.s));
}

std::vector<SessionRecord> SessionStore::list() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Stmt st(db_, "SELECT id, map_id, request, state, steps_done, error FROM sessions ORDER BY id");
  std::vector<SessionRecord> out;
  while (sqlite3_step(st.s) == SQLITE_ROW) {
    const auto text = [&](int c) {
      const auto* t = sqlite3_column_text(st.s, c);
      return std::string(t ? reinterpret_cast<const char*>(t) : "");
    };
    out.push_back({sqlite3_column_int64(st.s, 0), sqlite3_column_int64(st.s, 1), text(2), text(3),
                   sqlite3_column_int64(st.s, 4), text(5)});
  }
  return out;
}

}  // namespace curio::server
