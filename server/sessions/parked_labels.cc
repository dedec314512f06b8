#include "server/sessions/parked_labels.h"

#include <stdexcept>
#include <system_error>
#include <utility>

#include "core/model/map_labels_file.h"
#include "server/log/logger.h"

namespace curio::server {

ParkedLabels::ParkedLabels(MapLabels labels, std::filesystem::path file)
    : words_(labels.word_labels.size()), cells_(labels.cell_labels.size()) {
  topics_ = cells_ == 0 ? 0 : static_cast<int>(labels.cell_topic_counts.size() / cells_);
  if (!file.empty()) {
    try {
      std::filesystem::create_directories(file.parent_path());
      save_map_labels(file, labels);
      file_ = std::move(file);
      return;
    } catch (const std::exception& e) {
      // The results are still right, only the memory is not returned until they are made.
      log_warn("results", std::string("a checkpoint labelling stays in memory: ") + e.what());
    }
  }
  in_memory_ = std::move(labels);
}

ParkedLabels::ParkedLabels(ParkedLabels&& other) noexcept
    : in_memory_(std::move(other.in_memory_)), file_(std::exchange(other.file_, {})), words_(other.words_),
      cells_(other.cells_), topics_(other.topics_) {
  other.in_memory_.reset();
}

ParkedLabels& ParkedLabels::operator=(ParkedLabels&& other) noexcept {
  if (this != &other) {
    remove_file();
    in_memory_ = std::move(other.in_memory_);
    other.in_memory_.reset();
    file_ = std::exchange(other.file_, {});
    words_ = other.words_;
    cells_ = other.cells_;
    topics_ = other.topics_;
  }
  return *this;
}

ParkedLabels::~ParkedLabels() { remove_file(); }

MapLabels ParkedLabels::take() {
  if (in_memory_) {
    MapLabels labels = std::move(*in_memory_);
    in_memory_.reset();
    return labels;
  }
  if (file_.empty()) throw std::logic_error("parked labels taken twice");
  MapLabels labels = load_map_labels(file_, words_, cells_, topics_);
  remove_file();
  return labels;
}

void ParkedLabels::remove_file() noexcept {
  if (file_.empty()) return;
  std::error_code ec;
  std::filesystem::remove(file_, ec);  // a file left behind goes when the server next starts
  file_.clear();
}

}  // namespace curio::server
