#include "server/store/map_store.h"

#include <sqlite3.h>

#include <ctime>
#include <fstream>
#include <stdexcept>

namespace curio::server {

namespace fs = std::filesystem;

namespace {

// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("store: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("store: ") + sqlite3_errmsg(sqlite3_db_handle(stmt_)));
  }
  std::int64_t integer(int c) const { return sqlite3_column_int64(stmt_, c); }
  double real(int c) const { return sqlite3_column_double(stmt_, c); }
  std::string text(int c) const {
    const auto* t = sqlite3_column_text(stmt_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  sqlite3_stmt* stmt_ = nullptr;
};

constexpr const char* kColumns =
    "id, name, width, height, file_bytes, format, status, progress, words, error, has_labels, created_at, summary";

MapRecord read_record(const Statement& s) {
  MapRecord r;
  r.id = s.integer(0);
  r.name = s.text(1);
  r.width = static_cast<int>(s.integer(2));
  r.height = static_cast<int>(s.integer(3));
  r.file_bytes = s.integer(4);
  r.format = s.text(5);
  r.status = s.text(6);
  r.progress = s.real(7);
  r.words = s.integer(8);
  r.error = s.text(9);
  r.has_labels = s.integer(10) != 0;
  r.created_at = s.text(11);
  r.summary_json = s.text(12);
  return r;
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void write_atomically(const fs::path& path, const std::string& bytes) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("store: cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

std::string extension_of(const std::string& format) {
  return format == "JPEG" ? ".jpg" : format == "TIFF" ? ".tiff" : ".png";
}

}  // namespace

MapStore::MapStore(const fs::path& data_dir) : dir_(data_dir) {
  fs::create_directories(dir_ / "maps");
  if (sqlite3_open_v2((dir_ / "curio.sqlite").c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK)
    throw std::runtime_error("store: cannot open " + (dir_ / "curio.sqlite").string());
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=NORMAL");
  exec("CREATE TABLE IF NOT EXISTS maps (id INTEGER PRIMARY KEY AUTOINCREMENT, name TEXT NOT NULL, width INTEGER, "
       "height INTEGER, file_bytes INTEGER, format TEXT, status TEXT, progress REAL, words INTEGER, error TEXT, "
       "has_labels INTEGER DEFAULT 0, created_at TEXT, summary TEXT, extension TEXT)");
}

MapStore::~MapStore() { sqlite3_close(db_); }

void MapStore::exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw std::runtime_error("store: " + msg);
  }
}

MapRecord MapStore::add(const std::string& name, int width, int height, const std::string& format,
                        const std::string& bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_,
              "INSERT INTO maps (name, width, height, file_bytes, format, status, progress, words, error, created_at, "
              "summary, extension) VALUES (?, ?, ?, ?, ?, 'extracting', 0, 0, '', ?, '', ?)");
  s.bind(1, name).bind(2, std::int64_t{width}).bind(3, std::int64_t{height});
  s.bind(4, static_cast<std::int64_t>(bytes.size())).bind(5, format).bind(6, now_utc()).bind(7, extension_of(format));
  s.step();
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  fs::create_directories(dir_ / "maps" / std::to_string(id));
  // The record exists before the file: a crash in between leaves a map that
  // fails extraction with a clear error rather than an orphaned file.
  Statement e(db_, "SELECT extension FROM maps WHERE id = ?");
  e.bind(1, id);
  e.step();
  write_atomically(dir_ / "maps" / std::to_string(id) / ("map" + e.text(0)), bytes);
  Statement g(db_, (std::string("SELECT ") + kColumns + " FROM maps WHERE id = ?").c_str());
  g.bind(1, id);
  g.step();
  return read_record(g);
}

void MapStore::set_labels(std::int64_t id, const std::string& bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  write_atomically(dir_ / "maps" / std::to_string(id) / "labels.img", bytes);
  Statement s(db_, "UPDATE maps SET has_labels = 1 WHERE id = ?");
  s.bind(1, id);
  s.step();
}

void MapStore::update(const MapRecord& r) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "UPDATE maps SET status = ?, progress = ?, words = ?, error = ?, summary = ? WHERE id = ?");
  s.bind(1, r.status).bind(2, r.progress).bind(3, r.words).bind(4, r.error).bind(5, r.summary_json).bind(6, r.id);
  s.step();
}

std::optional<MapRecord> MapStore::get(std::int64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, (std::string("SELECT ") + kColumns + " FROM maps WHERE id = ?").c_str());
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_record(s);
}

std::vector<MapRecord> MapStore::list() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, (std::string("SELECT ") + kColumns + " FROM maps ORDER BY id").c_str());
  std::vector<MapRecord> out;
  while (s.step()) out.push_back(read_record(s));
  return out;
}

bool MapStore::remove(std::int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "DELETE FROM maps WHERE id = ?");
  s.bind(1, id);
  s.step();
  const bool removed = sqlite3_changes(db_) > 0;
  std::error_code ec;
  fs::remove_all(dir_ / "maps" / std::to_string(id), ec);
  return removed;
}

fs::path MapStore::image_path(std::int64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "SELECT extension FROM maps WHERE id = ?");
  s.bind(1, id);
  return dir_ / "maps" / std::to_string(id) / ("map" + (s.step() ? s.text(0) : std::string(".png")));
}

fs::path MapStore::labels_path(std::int64_t id) const { return dir_ / "maps" / std::to_string(id) / "labels.img"; }

fs::path MapStore::preview_path(std::int64_t id) const { return dir_ / "maps" / std::to_string(id) / "preview.jpg"; }
fs::path MapStore::thumbnail_path(std::int64_t id) const { return dir_ / "maps" / std::to_string(id) / "thumbnail.png"; }

}  // namespace curio::server
