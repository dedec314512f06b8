// The points along a run where its model is kept so a report can say how the
// learned terrain model improved with the path (MI over the steps): eight,
// evenly spread, the last step included. Both front ends record the same ones.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "core/explore/exploration.h"
#include "core/model/topic_word_model.h"

namespace curio {

inline constexpr int kReportCheckpoints = 8;

// Whether the model after `steps_done` steps of a run planned for `planned`
// steps is kept.
bool is_report_checkpoint(std::size_t steps_done, int planned);

// Keeps the model at each checkpoint as the run goes (K×V counts each, so
// models over `max_counts` counts are not kept: such runs report the end only).
class CheckpointRecorder {
 public:
  explicit CheckpointRecorder(int planned_steps, std::size_t max_counts = std::size_t{1} << 20)
      : planned_(planned_steps), max_counts_(max_counts) {}
  // Call after each step; true if this step's model was kept.
  bool after_step(const Exploration& run);
  std::vector<std::pair<std::size_t, TopicWordModel>> take() { return std::move(kept_); }
  // The model kept by the last after_step that returned true, handed over (a
  // front end that labels checkpoints as they come keeps them itself).
  std::pair<std::size_t, TopicWordModel> take_last() {
    auto last = std::move(kept_.back());
    kept_.pop_back();
    return last;
  }

 private:
  int planned_;
  std::size_t max_counts_;
  std::vector<std::pair<std::size_t, TopicWordModel>> kept_;
};

}  // namespace curio
