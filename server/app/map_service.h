// The maps half of the REST API: upload (raw image body), optional ground-truth
// labels, list, get, image, thumbnail, delete; word extraction runs on the
// worker pool with its progress visible in the map's record. Also health,
// metrics and the planner catalogue.
#pragma once

#include <atomic>
#include <functional>
#include <vector>
#include <boost/asio/thread_pool.hpp>
#include <map>
#include <memory>
#include <mutex>

#include "core/features/dictionaries.h"
#include "core/image/map_image.h"
#include "core/explore/run_evaluation.h"
#include "core/words/cell_words.h"
#include "server/http/router.h"
#include "server/store/map_store.h"

namespace curio::server {

struct ServiceLimits {
  std::size_t max_upload_bytes = std::size_t{256} << 20;  // 256 MiB
  ImageLimits image;
  int cell_px = 16;
  std::string openapi_path;  // api/openapi.yaml, served at /api/openapi.yaml
};

struct ServiceMetrics {
  std::atomic<std::uint64_t> requests{0}, errors{0};
  std::atomic<std::uint64_t> latency_micros_total{0};
  std::atomic<std::uint64_t> extractions{0}, extraction_failures{0};
};

class MapService {
 public:
  MapService(MapStore& store, boost::asio::thread_pool& workers, features::TextonDictionary textons,
             features::OrbDictionary orb, ServiceLimits limits);
  ~MapService();

  void register_routes(Router& router);
  // Re-queues extraction for maps left "extracting" by a previous run.
  void resume_pending();
  // Blocks until no extraction is queued or running (tests and shutdown).
  void wait_idle();

  // The map's words once extracted (shared, read-only), else nullptr; grouped
  // into cells of cell_px (0: the service's default), regrouped once per size.
  std::shared_ptr<const CellWords> words(std::int64_t id, int cell_px = 0);
  // Whether the map has a ground-truth label image (a store lookup, no decoding).
  bool has_labels(std::int64_t id);
  // The map's ground truth at these words, if it has a label image (else nullopt).
  std::optional<GroundTruth> ground_truth(std::int64_t id, const CellWords& words);
  // The uploaded image as 8-bit BGR (for pictures of results).
  cv::Mat image(std::int64_t id);
  ServiceMetrics& metrics() { return metrics_; }
  // More Prometheus lines for /api/metrics (the sessions' figures).
  void add_metrics_source(std::function<std::string()> source) { metrics_sources_.push_back(std::move(source)); }
  // More fields for /api/health (e.g. whether stored sessions are back after a restart).
  void add_health_field(std::string name, std::function<nlohmann::json()> value) {
    health_fields_.emplace_back(std::move(name), std::move(value));
  }

 private:
  void extract(std::int64_t id);
  std::string metrics_text();

  MapStore& store_;
  boost::asio::thread_pool& workers_;
  features::TextonDictionary textons_;
  features::OrbDictionary orb_;
  ServiceLimits limits_;
  ServiceMetrics metrics_;
  std::mutex mutex_;
  std::map<std::pair<std::int64_t, int>, std::shared_ptr<const CellWords>> words_;
  std::atomic<int> pending_{0};
  std::vector<std::function<std::string()>> metrics_sources_;
  std::vector<std::pair<std::string, std::function<nlohmann::json()>>> health_fields_;
};

}  // namespace curio::server
