#include "server/store/map_store.h"

#include <set>

#include "core/util/utc_time.h"

namespace curio::server {

namespace fs = std::filesystem;

namespace {

constexpr const char* kColumns =
    "id, name, width, height, file_bytes, format, status, progress, words, error, has_labels, created_at, summary";

MapRecord read_record(const Database::Statement& s) {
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

std::string extension_of(const std::string& format) {
  return format == "JPEG" ? ".jpg" : format == "TIFF" ? ".tiff" : ".png";
}

}  // namespace

MapStore::MapStore(Database& db, DataFolder folder) : db_(db), folder_(std::move(folder)) {
  db_.use().exec(
      "CREATE TABLE IF NOT EXISTS maps (id INTEGER PRIMARY KEY AUTOINCREMENT, name TEXT NOT NULL, width INTEGER, "
      "height INTEGER, file_bytes INTEGER, format TEXT, status TEXT, progress REAL, words INTEGER, error TEXT, "
      "has_labels INTEGER DEFAULT 0, created_at TEXT, summary TEXT, extension TEXT)");
  reconcile();
}

void MapStore::reconcile() {
  // Folders no record owns (a crash between moving an upload in and committing
  // its record) go; records whose image is missing fail with a reason.
  std::set<std::int64_t> known;
  for (const MapRecord& r : list()) {
    known.insert(r.id);
    std::error_code ec;
    if (r.status != "failed" && !fs::exists(image_path(r.id), ec)) {
      MapRecord failed = r;
      failed.status = "failed";
      failed.error = "its image file is missing from the data folder";
      update(failed);
    }
    const bool labels = fs::exists(labels_path(r.id), ec);
    if (labels != r.has_labels) {
      auto use = db_.use();
      use.prepare("UPDATE maps SET has_labels = ? WHERE id = ?").bind(1, std::int64_t{labels}).bind(2, r.id).step();
    }
  }
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder_.maps(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") == std::string::npos && !known.contains(std::stoll(name)))
      fs::remove_all(entry.path(), ec);
  }
}

fs::path MapStore::dir_of(std::int64_t id) const { return folder_.maps() / std::to_string(id); }

MapRecord MapStore::add(const std::string& name, int width, int height, const std::string& format, UploadBody& image) {
  auto tx = db_.transaction();
  tx.prepare("INSERT INTO maps (name, width, height, file_bytes, format, status, progress, words, error, created_at, "
             "summary, extension) VALUES (?, ?, ?, ?, ?, 'extracting', 0, 0, '', ?, '', ?)")
      .bind(1, name)
      .bind(2, std::int64_t{width})
      .bind(3, std::int64_t{height})
      .bind(4, static_cast<std::int64_t>(image.size()))
      .bind(5, format)
      .bind(6, utc_now())
      .bind(7, extension_of(format))
      .step();
  const std::int64_t id = tx.last_insert_id();
  const fs::path dir = dir_of(id);
  std::error_code ec;
  try {
    fs::remove_all(dir, ec);
    fs::create_directories(dir);
    image.move_to(dir / ("map" + extension_of(format)));
    auto s = tx.prepare((std::string("SELECT ") + kColumns + " FROM maps WHERE id = ?").c_str());
    s.bind(1, id).step();
    MapRecord record = read_record(s);
    tx.commit();
    return record;
  } catch (...) {
    fs::remove_all(dir, ec);
    throw;
  }
}

bool MapStore::set_labels(std::int64_t id, UploadBody& labels) {
  auto use = db_.use();
  if (!use.prepare("SELECT 1 FROM maps WHERE id = ?").bind(1, id).step()) return false;
  labels.move_to(labels_path(id));
  use.prepare("UPDATE maps SET has_labels = 1 WHERE id = ?").bind(1, id).step();
  return true;
}

void MapStore::update(const MapRecord& r) {
  auto use = db_.use();
  use.prepare("UPDATE maps SET status = ?, progress = ?, words = ?, error = ?, summary = ? WHERE id = ?")
      .bind(1, r.status)
      .bind(2, r.progress)
      .bind(3, r.words)
      .bind(4, r.error)
      .bind(5, r.summary_json)
      .bind(6, r.id)
      .step();
}

std::optional<MapRecord> MapStore::get(std::int64_t id) const {
  auto use = db_.use();
  auto s = use.prepare((std::string("SELECT ") + kColumns + " FROM maps WHERE id = ?").c_str());
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_record(s);
}

std::vector<MapRecord> MapStore::list() const {
  auto use = db_.use();
  auto s = use.prepare((std::string("SELECT ") + kColumns + " FROM maps ORDER BY id").c_str());
  std::vector<MapRecord> out;
  while (s.step()) out.push_back(read_record(s));
  return out;
}

bool MapStore::remove(std::int64_t id) {
  auto use = db_.use();
  auto s = use.prepare("DELETE FROM maps WHERE id = ?");
  s.bind(1, id).step();
  const bool removed = use.changes() > 0;
  std::error_code ec;
  fs::remove_all(dir_of(id), ec);
  return removed;
}

fs::path MapStore::image_path(std::int64_t id) const {
  auto use = db_.use();
  auto s = use.prepare("SELECT extension FROM maps WHERE id = ?");
  s.bind(1, id);
  return dir_of(id) / ("map" + (s.step() ? s.text(0) : std::string(".png")));
}

fs::path MapStore::labels_path(std::int64_t id) const { return dir_of(id) / "labels.img"; }
fs::path MapStore::preview_path(std::int64_t id) const { return dir_of(id) / "preview.jpg"; }
fs::path MapStore::thumbnail_path(std::int64_t id) const { return dir_of(id) / "thumbnail.png"; }

}  // namespace curio::server
