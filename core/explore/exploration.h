// One exploration run (ALGORITHM.md §3, §6): a simulated robot on a map's cell
// grid that, each time step, adds the current cell's words to the realtime
// topic model, refines until the step ends, scores its four neighbours and
// samples where to go next. In budget mode a run is reproducible from its seed.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/explore/planner.h"
#include "core/model/refinement.h"

namespace curio {

enum class StepMode { kBudget, kWallClock };

struct ExplorationParams {
  std::string planner = "topic-perplexity";
  PlannerParams planner_params;
  TopicModelParams model;
  double tau = 0.5;
  StepMode mode = StepMode::kBudget;
  std::uint64_t budget = 1'000'000;            // token updates per step (budget mode)
  std::chrono::milliseconds period{200};       // step length (wall-clock mode)
  int steps = 80;                              // path length
  std::uint64_t seed = 1;
  std::optional<CellId> start;                 // drawn from the seed when absent

  // Throws std::invalid_argument naming the field and its range.
  void validate(const CellGrid& grid) const;
};

// Everything one step yields: the stream a viewer is sent. `labels` and
// `topic_weights` are the newest step's only: an earlier step's are released
// when the next step is taken, so a long run keeps its path table, not a copy
// of every visited cell's labels (issue #10: memory flat after warm-up).
struct StepRecord {
  std::size_t step = 0;  // 0-based
  CellId cell = 0;
  bool revisit = false;
  std::size_t words = 0;                    // the cell's word count
  std::vector<TopicLabel> labels;           // the cell's words' topic labels after refinement (newest step)
  std::vector<CandidateScore> candidates;   // weights and perplexities of the next-step candidates
  CellId next = 0;
  std::vector<double> topic_weights;        // P(k | P) (newest step)
  double path_word_perplexity = 0;          // Eq. 7 over the words of the path cells
  std::uint64_t refinement_tokens = 0;
  double refine_seconds = 0, plan_seconds = 0;
};

class Exploration {
 public:
  Exploration(std::shared_ptr<const CellWords> words, const ExplorationParams& params);

  bool finished() const { return records_.size() >= static_cast<std::size_t>(params_.steps); }
  // Runs one time step; throws std::logic_error when finished.
  const StepRecord& step();
  void run();
  // A new step length for wall-clock mode (the speed control); [1, 600000] ms.
  void set_period(std::chrono::milliseconds period);

  const ExplorationParams& params() const { return params_; }
  const std::vector<StepRecord>& records() const { return records_; }
  const std::vector<CellId>& path() const { return refiner_.path(); }
  const TopicModel& model() const { return model_; }
  const std::vector<std::uint32_t>& visits() const { return visits_; }
  CellId current() const { return current_; }

 private:
  std::shared_ptr<const CellWords> words_;
  ExplorationParams params_;
  TopicModel model_;
  RealtimeRefiner refiner_;
  std::unique_ptr<Planner> planner_;
  Rng planner_rng_;
  CellId current_;
  std::vector<std::uint32_t> visits_;
  std::vector<CellId> visited_;
  std::vector<StepRecord> records_;
};

std::string to_string(StepMode mode);
StepMode parse_step_mode(const std::string& text);

}  // namespace curio
