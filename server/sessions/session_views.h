// What the session service tells its callers about a session, as plain data
// (server/wire/ turns it into JSON): its info, one step as viewers see it, the
// snapshot a viewer starts from, one cell.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/explore/exploration.h"
#include "core/explore/run_evaluation.h"
#include "core/params/parameter.h"
#include "server/sessions/session_state.h"
#include "server/store/session_store.h"

namespace curio::server {

// One step: what the run recorded, plus what viewers see beside it.
struct StepView {
  StepRecord record;
  // Both of the paper's perplexities (Eq. 7, Eq. 8) of every candidate, whatever the planner.
  std::vector<double> word_perplexity, topic_perplexity;
  std::optional<Agreement> online_vs_truth;  // the visited cells' online labels against the truth
  std::vector<std::string> topic_colours;    // per topic, aligned with the truth's classes
  std::uint64_t late_steps = 0;              // late steps before this one
};

struct HistoryPoint {
  std::size_t step = 0;
  CellCoord cell;
  double path_word_perplexity = 0;
  std::optional<Agreement> online_vs_truth;
};

// A cell scored as a candidate, as it looked then.
struct SeenCell {
  CellCoord cell;
  std::size_t step = 0;
  double planner = 0, word = 0, topic = 0;  // the planner's own perplexity, Eq. 7, Eq. 8
};

struct SessionInfo {
  std::int64_t id = 0, map_id = 0;
  std::optional<std::int64_t> experiment;  // the experiment whose job it replays
  SessionState state = SessionState::kCreated;
  std::vector<SessionAction> actions;  // allowed now
  std::string error;                   // why it failed
  std::size_t steps_done = 0;
  CellGrid grid;  // the map's cells at this session's cell size
  std::uint64_t late_steps = 0;
  params::Values parameters;  // the run's, the current step period included
  bool has_truth = false;
  bool results_ready = false;
  std::string results_error;  // why the results could not be computed
  bool results_pending = false;  // ended, and its results are still being computed
  SessionTimes times;
  std::optional<StepView> last_step;  // absent in compact listings
};

// Which sessions a listing wants: filters, a page after a cursor (ids in
// ascending order), and whether each carries its last step (large).
struct SessionFilter {
  std::optional<std::int64_t> map_id;
  std::optional<SessionState> state;
  std::optional<std::string> planner;
  std::optional<std::int64_t> experiment;
  std::int64_t after = 0;  // only ids above this: the previous page's cursor
  std::size_t limit = 100;
  bool with_last_step = false;
};

struct SessionPage {
  std::vector<SessionInfo> sessions;
  std::optional<std::int64_t> next_after;  // the cursor of the next page, if there are more
};

struct SessionSnapshot {
  SessionInfo info;
  std::vector<CellCoord> path;
  std::vector<HistoryPoint> history;
  std::vector<SeenCell> seen;
  std::vector<std::string> topic_colours;
};

struct CellView {
  CellCoord cell;
  std::size_t words = 0, visits = 0;
  std::optional<SeenCell> seen;
  std::optional<std::vector<std::uint32_t>> topic_counts;  // visited cells only
};

}  // namespace curio::server
