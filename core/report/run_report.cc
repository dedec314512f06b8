#include "core/report/run_report.h"

#include <algorithm>

#include "core/render/palette.h"
#include "core/simd/kernel_choice.h"
#include "core/util/version.h"

namespace curio {
namespace {

AgreementSet agreement_of(const RunEvaluation& e) {
  return {e.truth_words, e.truth_cells, e.batch_words, e.batch_cells};
}

}  // namespace

CheckpointResult evaluate_checkpoint(const TopicWordModel& phi, std::size_t steps, const EvaluationInputs& in) {
  return evaluate_checkpoint(label_checkpoint(phi, in), phi.num_topics, steps, in);
}

MapLabels label_checkpoint(const TopicWordModel& phi, const EvaluationInputs& in) {
  return label_with_frozen_model(phi, *in.words, in.labelling, in.seed);
}

CheckpointResult evaluate_checkpoint(MapLabels zp, int num_topics, std::size_t steps, const EvaluationInputs& in) {
  return {steps, agreement_of(agreement_of_labelling(zp, num_topics, *in.words, in.truth, in.batch))};
}

RunReport make_run_report(const Exploration& run, const RunSettings& settings, const EvaluationInputs& in,
                          const std::vector<CheckpointResult>& earlier, RunContext context,
                          std::optional<MapLabels> final_zp) {
  RunReport r;
  const CellGrid& grid = in.words->grid();
  const TopicWordModel phi = run.model().topic_word_model();
  const RunEvaluation e = evaluate_labelling(final_zp ? std::move(*final_zp) : label_checkpoint(phi, in), phi.num_topics,
                                             *in.words, in.seed, in.truth, in.batch, in.references);
  r.map = std::move(context.map);
  r.timings = context.timings;
  r.started_at = std::move(context.started_at);
  r.finished_at = utc_now();
  r.parameters = settings.values;
  if (!run.records().empty()) {  // the start as it was, drawn from the seed or given
    const CellCoord start = grid.coord(run.records().front().cell);
    r.parameters.set("start", params::Cell{start.col, start.row});
  }
  for (CellId c : run.path()) r.path.push_back(grid.coord(c));
  r.distinct_cells = static_cast<std::size_t>(
      std::count_if(run.visits().begin(), run.visits().end(), [](std::uint32_t n) { return n > 0; }));
  r.agreement = agreement_of(e);
  r.random_truth_words = e.random_truth_words;
  r.batch_vs_truth.truth_words = e.batch_truth_words;
  r.batch_vs_truth.truth_cells = e.batch_truth_cells;
  const std::size_t taken = run.records().size();
  for (const CheckpointResult& c : earlier)
    if (c.steps != taken) r.over_steps.push_back(c);
  std::sort(r.over_steps.begin(), r.over_steps.end(), [](const auto& a, const auto& b) { return a.steps < b.steps; });
  r.over_steps.push_back({taken, r.agreement});
  r.colour_of_topic = e.colour_of_topic;
  for (int k = 0; k < phi.num_topics; ++k) {
    std::string entry = "topic " + std::to_string(k);
    if (in.truth && k < static_cast<int>(e.colour_of_topic.size()) && e.colour_of_topic[k] >= 0)
      entry += " = class " + std::to_string(in.truth->class_values[e.colour_of_topic[k]]);
    r.legend.push_back(entry);
    r.topic_colours.push_back(hex(label_colour(aligned_colour_index(k, e.colour_of_topic))));
  }
  r.curio_version = curio_version();
  r.kernel = simd::active_kernel_name();
  r.labelling = e.map;
  return r;
}

}  // namespace curio
