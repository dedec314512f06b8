// The end of a session's run: its report (core/report), the result files and
// summary.json the CLI writes too, in the session's results folder.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>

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
  std::vector<TopicLabel> batch;                                        // Z_b
  // Z_p at each checkpoint before the last step, in step order ...
  std::vector<std::pair<std::size_t, MapLabels>> earlier_checkpoint_labels;
  // ... and the final model's, asked for only once everything that does not
  // need it is done (it may still be being computed); nullopt: computed here.
  std::function<std::optional<MapLabels>()> final_labels;
};

// Computes the report and writes every result file into dir, summary.json last;
// throws (leaving no summary.json) if it cannot. Takes the labellings out of run.
RunReport write_session_results(SessionRun& run, SessionContext& context, const std::filesystem::path& dir);

}  // namespace curio::server
