// A whole-map labelling a session keeps until its report is made — the Z_p of
// a report checkpoint, begun early (early_evaluation.h) — parked in the
// server's scratch folder. A session's memory then does not grow by one
// labelling (2 bytes a word, 2 MB for a 1024² map, 200 MB for a 100 MP one) at
// each of its checkpoints (issue #10: RSS flat after warm-up). Without a
// scratch folder, or if the file cannot be written (a full disk), the labels
// stay in memory and the server says why in its log. The file goes when the
// labels are taken or the object is destroyed; a server removes what a crash
// left in the scratch folder when it starts.
#pragma once

#include <filesystem>
#include <optional>

#include "core/model/frozen_labeler.h"

namespace curio::server {

class ParkedLabels {
 public:
  // file empty: kept in memory.
  ParkedLabels(MapLabels labels, std::filesystem::path file);
  ParkedLabels(ParkedLabels&& other) noexcept;
  ParkedLabels& operator=(ParkedLabels&& other) noexcept;
  ParkedLabels(const ParkedLabels&) = delete;
  ParkedLabels& operator=(const ParkedLabels&) = delete;
  ~ParkedLabels();

  bool on_disk() const { return !file_.empty(); }
  // The labels, read back if parked (the file is then removed). Once only.
  // Throws std::runtime_error naming the file if it cannot be read back.
  MapLabels take();

 private:
  void remove_file() noexcept;

  std::optional<MapLabels> in_memory_;
  std::filesystem::path file_;
  std::size_t words_ = 0, cells_ = 0;
  int topics_ = 0;
};

}  // namespace curio::server
