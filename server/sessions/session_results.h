// The end of a session's run: its report (core/report), the result files and
// summary.json the CLI writes too, in the session's results folder.
#pragma once

#include <filesystem>

#include "core/report/checkpoints.h"
#include "core/report/run_report.h"
#include "server/sessions/session_context.h"

namespace curio::server {

struct SessionRun {
  std::int64_t session = 0, map_id = 0;
  std::string map_name, started_at;
  const Exploration* run = nullptr;
  const RunSettings* settings = nullptr;
  std::shared_ptr<const CellWords> words;
  std::vector<std::pair<std::size_t, MapLabels>> checkpoint_labels;  // Z_p at each checkpoint, in step order
  std::vector<TopicLabel> batch;                                     // Z_b
};

// Computes the report and writes every result file into dir, summary.json last;
// throws (leaving no summary.json) if it cannot.
RunReport write_session_results(const SessionRun& run, SessionContext& context, const std::filesystem::path& dir);

}  // namespace curio::server
