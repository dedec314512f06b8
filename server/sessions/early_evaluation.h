// The expensive parts of a session's results, begun on the worker pool while
// the walk goes on, so that once the last step is taken the results wait only
// for what is left (issue #13: results as fast as the walk): Z_b of the map,
// begun at the first step, and Z_p of each report checkpoint's model, begun as
// the walk passes it. Every reported number stays what labelling everything at
// the end gives: a labelling depends only on its model, the words, the
// labelling options and the seed, never on when or on which thread it runs.
// What the truth and Z_b say of each Z_p is measured when the report is made,
// so labels uploaded during a run still count. Until then each Z_p waits in
// the scratch folder (parked_labels.h), not in memory.
#pragma once

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/explore/run_parameters.h"
#include "core/report/checkpoints.h"
#include "server/sessions/once_work.h"
#include "server/sessions/parked_labels.h"
#include "server/sessions/session_context.h"

namespace curio::server {

class EarlyEvaluation {
 public:
  EarlyEvaluation(std::int64_t session, const RunSettings& settings, std::shared_ptr<const CellWords> words,
                  SessionContext& context);
  ~EarlyEvaluation() { cancel(); }

  // After each step of the run. `begin_now` false while a restart replays the
  // steps (the results may exist already): the work is then done when asked for.
  void after_step(const Exploration& run, bool begin_now);
  // Z_b: computed here if it has not begun, else waited for.
  std::vector<TopicLabel> batch();
  // Z_p of every checkpoint passed before step `steps`, in step order, the
  // same way; once only ...
  std::vector<std::pair<std::size_t, MapLabels>> checkpoint_labels_before(std::size_t steps);
  // ... and of the checkpoint at `steps` (the last step's), if there is one.
  std::optional<MapLabels> checkpoint_labels_at(std::size_t steps);
  // Work not begun will not be (the session is deleted or the server stops).
  void cancel();

 private:
  std::shared_ptr<OnceWork<std::vector<TopicLabel>>> batch_work();

  std::int64_t session_;
  const RunSettings& settings_;
  std::shared_ptr<const CellWords> words_;
  SessionContext& context_;
  CheckpointRecorder recorder_;
  std::shared_ptr<OnceWork<std::vector<TopicLabel>>> batch_;
  std::vector<std::pair<std::size_t, std::shared_ptr<OnceWork<ParkedLabels>>>> checkpoints_;
};

}  // namespace curio::server
