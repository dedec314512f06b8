// The embedded store of maps: metadata in SQLite (data_dir/curio.sqlite),
// image files in data_dir/maps/<id>/. Safe to use from several threads.
#pragma once

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace curio::server {

struct MapRecord {
  std::int64_t id = 0;
  std::string name;
  int width = 0, height = 0;
  std::int64_t file_bytes = 0;
  std::string format;       // PNG, JPEG, TIFF
  std::string status;       // extracting, ready, failed
  double progress = 0;      // word extraction, 0..1
  std::int64_t words = 0;
  std::string error;        // why extraction failed
  bool has_labels = false;
  std::string created_at;   // UTC, ISO 8601
  std::string summary_json; // words per extractor, timings
};

class MapStore {
 public:
  explicit MapStore(const std::filesystem::path& data_dir);
  ~MapStore();
  MapStore(const MapStore&) = delete;
  MapStore& operator=(const MapStore&) = delete;

  // Stores the uploaded bytes and a new record in state "extracting".
  MapRecord add(const std::string& name, int width, int height, const std::string& format, const std::string& bytes);
  void set_labels(std::int64_t id, const std::string& bytes);
  void update(const MapRecord& record);  // status, progress, words, error, summary
  std::optional<MapRecord> get(std::int64_t id) const;
  std::vector<MapRecord> list() const;
  bool remove(std::int64_t id);

  std::filesystem::path image_path(std::int64_t id) const;
  std::filesystem::path labels_path(std::int64_t id) const;
  std::filesystem::path preview_path(std::int64_t id) const;  // JPEG, at most 2048 px
  std::filesystem::path thumbnail_path(std::int64_t id) const;

 private:
  void exec(const std::string& sql) const;
  std::filesystem::path dir_;
  sqlite3* db_ = nullptr;
  mutable std::mutex mutex_;
};

}  // namespace curio::server
