// What a session shows of its run: the path, every cell scored as a candidate
// as it looked then, the per-step history, the live view of the newest step
// and the step itself. Built on the session's strand after each step and read
// under its lock; an ended session keeps it in a file beside its results
// (run_view_file.h), so a restart shows it again without replaying the run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "server/sessions/session_views.h"

namespace curio::server {

struct RunView {
  std::vector<CellId> path;
  std::vector<HistoryPoint> history;  // one point a step
  std::unordered_map<CellId, SeenCell> seen;
  std::unordered_map<CellId, std::vector<std::uint32_t>> cell_topics;  // visited cells, at the newest live step
  std::vector<std::string> topic_colours;
  std::string label_grid;  // live_view.h's "CLG1" frame; "" before the first step
  std::optional<StepView> last_step;
  std::uint64_t late_steps = 0;
  bool has_truth = false;
};

}  // namespace curio::server
