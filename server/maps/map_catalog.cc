#include "server/maps/map_catalog.h"

#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <system_error>

#include "core/features/word_extractor.h"
#include "core/io/atomic_file.h"
#include "json/json_text.h"
#include "server/errors/service_error.h"
#include "server/log/logger.h"
#include "server/maps/upload_checks.h"

namespace curio::server {
namespace {

ServiceError unknown_map(std::int64_t id) {
  return ServiceError(ServiceError::Kind::kNotFound, "Unknown map",
                      "no map with id " + std::to_string(id) + ": GET /api/maps lists them");
}

void write_image(const std::filesystem::path& path, const cv::Mat& image, const std::vector<int>& options = {}) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(path.extension().string(), image, bytes, options))
    throw std::runtime_error("cannot encode " + path.string());
  write_file_atomically(path, std::string(bytes.begin(), bytes.end()));
}

cv::Mat scaled_to(const cv::Mat& image, double longest_side) {
  cv::Mat out;
  const double scale = std::min(1.0, longest_side / std::max(image.cols, image.rows));
  cv::resize(image, out, cv::Size(), scale, scale, cv::INTER_AREA);
  return out;
}

}  // namespace

MapCatalog::MapCatalog(MapStore& store, boost::asio::thread_pool& workers, features::TextonDictionary textons,
                       features::OrbDictionary orb, MapLimits limits)
    : store_(store), workers_(workers), textons_(std::move(textons)), orb_(std::move(orb)), limits_(limits) {}

MapCatalog::~MapCatalog() { wait_idle(); }

MapRecord MapCatalog::add(const std::string& name, UploadBody& image) {
  const std::string checked = checked_map_name(name);
  const ImageHeader h = check_image_upload(image, limits_.image, "map");
  const MapRecord r =
      store_.add(checked, static_cast<int>(h.width), static_cast<int>(h.height), to_string(h.format), image);
  queue_extraction(r.id);
  return r;
}

void MapCatalog::check_labels(std::int64_t id, const UploadBody& labels) {
  const MapRecord r = require(id);
  const ImageHeader h = check_image_upload(labels, limits_.image, "label image");
  if (static_cast<int>(h.width) != r.width || static_cast<int>(h.height) != r.height)
    throw ServiceError(ServiceError::Kind::kInvalid, "Label image size mismatch",
                       "the label image is " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                           " but the map is " + std::to_string(r.width) + "x" + std::to_string(r.height));
}

MapRecord MapCatalog::set_labels(std::int64_t id, UploadBody& labels) {
  const std::string bytes = labels.bytes();
  try {
    decode_label_image({reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()}, limits_.image);
  } catch (const MapImageError& e) {
    throw ServiceError(ServiceError::Kind::kInvalid, "Unreadable label image",
                       std::string(e.what()) + "; the map's labels are unchanged");
  }
  if (!store_.set_labels(id, labels)) throw unknown_map(id);
  return require(id);
}

std::optional<MapRecord> MapCatalog::get(std::int64_t id) { return store_.get(id); }

MapRecord MapCatalog::require(std::int64_t id) {
  auto r = store_.get(id);
  if (!r) throw unknown_map(id);
  return *r;
}

std::vector<MapRecord> MapCatalog::list() { return store_.list(); }

void MapCatalog::remove(std::int64_t id) {
  const MapRecord r = require(id);
  if (r.status == "extracting")
    throw ServiceError(ServiceError::Kind::kConflict, "Map busy",
                       "the map's words are still being extracted: delete it once its status is ready or failed");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = words_.begin(); it != words_.end();) it = it->first.first == id ? words_.erase(it) : std::next(it);
  }
  store_.remove(id);
}

void MapCatalog::queue_extraction(std::int64_t id) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++extracting_[id];
  }
  boost::asio::post(workers_, [this, id] { extract(id); });
}

void MapCatalog::resume_pending() {
  for (const MapRecord& r : store_.list()) {
    if (r.status == "failed") continue;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (extracting_.contains(r.id)) continue;  // queued already (just uploaded)
    }
    queue_extraction(r.id);
  }
}

void MapCatalog::wait_idle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return extracting_.empty(); });
}

void MapCatalog::when_settled(std::int64_t id, std::function<void()> then) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (extracting_.contains(id)) {
      waiting_[id].push_back(std::move(then));
      return;
    }
  }
  boost::asio::post(workers_, std::move(then));
}

void MapCatalog::settled(std::int64_t id) {
  std::vector<std::function<void()>> then;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (--extracting_[id] > 0) return;
    extracting_.erase(id);
    then = std::move(waiting_[id]);
    waiting_.erase(id);
    if (extracting_.empty()) idle_.notify_all();
  }
  for (auto& f : then) boost::asio::post(workers_, std::move(f));
}

void MapCatalog::extract(std::int64_t id) {
  auto record = store_.get(id);
  if (!record) return settled(id);
  try {
    const MapImage image = load_map_image(store_.image_path(id).string(), limits_.image);
    auto last = std::chrono::steady_clock::now();
    const auto extracted = features::extract_words(image.bgr, {&textons_, &orb_}, {}, [&](double f) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(200)) return;
      last = now;
      record->progress = f;
      try {
        store_.update(*record);
      } catch (const std::exception& e) {  // progress is worth losing; the words are not
        log_warn("maps", "map " + std::to_string(id) + "'s progress could not be saved: " + e.what());
      }
    });
    auto words = std::make_shared<const CellWords>(CellGrid(image.bgr.cols, image.bgr.rows, limits_.cell_px),
                                                   extracted.words, extracted.layout.size());
    // The pictures are the map's conveniences, not the map: a disk too full to
    // write them must not mark a good map failed (failed maps are never
    // retried), so the map is ready without them and the next start redraws them.
    try {
      write_image(store_.thumbnail_path(id), scaled_to(image.bgr, 256));
      // What the browser draws under a run: any format (TIFF too), at most 2048 px.
      write_image(store_.preview_path(id), scaled_to(image.bgr, 2048), {cv::IMWRITE_JPEG_QUALITY, 90});
    } catch (const std::system_error& e) {
      log_error("maps", "map " + std::to_string(id) + "'s thumbnail or preview could not be written: " + e.what());
    }
    nlohmann::json summary;
    for (const auto& r : extracted.reports) summary[r.name] = {{"words", r.words}, {"seconds", r.seconds}};
    summary["cell_px"] = limits_.cell_px;
    summary["cells"] = words->num_cells();
    summary["vocabulary"] = extracted.layout.size();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto it = words_.begin(); it != words_.end();) it = it->first.first == id ? words_.erase(it) : std::next(it);
      words_[{id, limits_.cell_px}] = words;
      ++extractions_;
    }
    record->status = "ready";
    record->progress = 1.0;
    record->words = static_cast<std::int64_t>(words->num_words());
    record->summary_json = json::json_text(summary);
    record->error.clear();
  } catch (const std::exception& e) {
    record->status = "failed";
    record->error = e.what();
    std::lock_guard<std::mutex> lock(mutex_);
    ++extraction_failures_;
  }
  try {
    store_.update(*record);
  } catch (const std::exception& e) {
    log_error("maps", "map " + std::to_string(id) + "'s record could not be updated: " + e.what());
  }
  settled(id);
}

MapCounts MapCatalog::counts() {
  MapCounts c;
  for (const auto& r : store_.list()) ++(r.status == "ready" ? c.ready : r.status == "failed" ? c.failed : c.extracting);
  std::lock_guard<std::mutex> lock(mutex_);
  c.extractions = extractions_;
  c.extraction_failures = extraction_failures_;
  return c;
}

bool MapCatalog::exists(std::int64_t id) { return store_.get(id).has_value(); }

std::string MapCatalog::name(std::int64_t id) {
  const auto r = store_.get(id);
  return r ? r->name : "";
}

std::shared_ptr<const CellWords> MapCatalog::words(std::int64_t id, int cell_px) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto base = words_.find({id, limits_.cell_px});
  if (base == words_.end()) return nullptr;
  if (cell_px == 0 || cell_px == limits_.cell_px) return base->second;
  if (const auto it = words_.find({id, cell_px}); it != words_.end()) return it->second;
  // The same words, grouped into cells of another size.
  const CellWords& w = *base->second;
  std::vector<Word> all(w.num_words());
  for (std::uint32_t i = 0; i < w.num_words(); ++i) all[i] = {w.vocab()[i], w.x(i), w.y(i)};
  auto regrouped = std::make_shared<const CellWords>(CellGrid(w.grid().width_px(), w.grid().height_px(), cell_px), all,
                                                     w.vocab_size());
  words_[{id, cell_px}] = regrouped;
  return regrouped;
}

bool MapCatalog::has_labels(std::int64_t id) {
  const auto r = store_.get(id);
  return r && r->has_labels;
}

std::optional<GroundTruth> MapCatalog::ground_truth(std::int64_t id, const CellWords& w) {
  const auto r = store_.get(id);
  if (!r || !r->has_labels) return std::nullopt;
  return ground_truth_from_labels(w, load_label_image(store_.labels_path(id).string(), limits_.image));
}

cv::Mat MapCatalog::image(std::int64_t id) { return load_map_image(store_.image_path(id).string(), limits_.image).bgr; }

}  // namespace curio::server
