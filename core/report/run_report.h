// What a finished (or stopped) exploration run reports, built in one place for
// every front end: the parameters it ran with (every one), its path, how well
// the map labelled with its model (Z_p) agrees with the ground truth and with
// the batch labelling Z_b — with the random-label floor below and Z_b's own
// agreement with the truth above, the ceiling a path can approach — the same
// at checkpoints along the path, timings, versions and times. core/ builds it;
// json/run_report_json.h writes it; core/report/run_files.h draws it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/explore/run_evaluation.h"
#include "core/explore/run_parameters.h"
#include "core/util/utc_time.h"

namespace curio {

// Agreement of one labelling with the references, per word and per cell.
struct AgreementSet {
  std::optional<Agreement> truth_words, truth_cells, batch_words, batch_cells;
};

struct CheckpointResult {
  std::size_t steps = 0;
  AgreementSet agreement;
};

struct MapFacts {
  std::string name;
  int width = 0, height = 0, cell_px = 0;
  std::size_t cells = 0, words = 0;
  bool has_truth = false;
};

struct RunTimings {  // seconds
  double words = 0, exploration = 0, refinement = 0, planning = 0, batch_reference = 0, labelling = 0;
};

// What an evaluation needs besides the model.
struct EvaluationInputs {
  const CellWords* words = nullptr;
  const GroundTruth* truth = nullptr;           // the human labels, if any
  const std::vector<TopicLabel>* batch = nullptr;  // Z_b, if computed
  LabelingOptions labelling;
  std::uint64_t seed = 0;
  const ReferenceAgreement* references = nullptr;  // measured already, if given
};

struct RunReport {
  MapFacts map;
  params::Values parameters;
  std::vector<CellCoord> path;  // the cell of every time step
  std::size_t distinct_cells = 0;
  AgreementSet agreement;                      // of the final model
  std::optional<Agreement> random_truth_words;  // the floor
  AgreementSet batch_vs_truth;                 // Z_b against the truth: the ceiling (truth_* fields)
  std::vector<CheckpointResult> over_steps;    // ends with the final model
  std::vector<std::string> legend;             // per topic: "topic 3 = class 7"
  std::vector<std::string> topic_colours;      // per topic, "#rrggbb", aligned with the truth's classes
  std::vector<int> colour_of_topic;
  RunTimings timings;
  std::string curio_version, kernel, started_at, finished_at;
  MapLabels labelling;  // Z_p itself, for the pictures (not written to the summary)
};

CheckpointResult evaluate_checkpoint(const TopicWordModel& phi, std::size_t steps, const EvaluationInputs& in);
// The two halves of that, for front ends that label checkpoints while the walk
// goes on: Z_p of the checkpoint's model (the expensive half: it needs only the
// model, the words, the labelling options and the seed), then its agreement
// with the truth and Z_b as they are when the report is made.
MapLabels label_checkpoint(const TopicWordModel& phi, const EvaluationInputs& in);
CheckpointResult evaluate_checkpoint(MapLabels zp, int num_topics, std::size_t steps, const EvaluationInputs& in);

// What the front end knows about the run that the run itself does not.
struct RunContext {
  MapFacts map;
  RunTimings timings;
  std::string started_at;
};

// The report of `run` as it stands: the final model evaluated here, `earlier`
// the checkpoints evaluated before (one at the final step is left out: the
// final point always comes from this evaluation). `final_zp`, if given, is the
// final model's Z_p labelled already (label_checkpoint of it), else it is labelled here.
RunReport make_run_report(const Exploration& run, const RunSettings& settings, const EvaluationInputs& in,
                          const std::vector<CheckpointResult>& earlier, RunContext context,
                          std::optional<MapLabels> final_zp = std::nullopt);


}  // namespace curio
