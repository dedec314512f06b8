#include "server/sessions/session_results.h"

#include "core/report/run_files.h"
#include "json/run_report_json.h"

namespace curio::server {

RunReport write_session_results(const SessionRun& s, SessionContext& context, const std::filesystem::path& dir) {
  // The labels as they are now: labels uploaded during the run count.
  const std::optional<GroundTruth> truth = context.maps.ground_truth(s.map_id, *s.words);
  const ExplorationParams& p = s.settings->exploration;
  const EvaluationInputs in{s.words.get(), truth ? &*truth : nullptr, &s.batch, s.settings->labelling, p.seed};
  const int K = p.model.num_topics;
  const std::size_t taken = s.run->records().size();
  std::vector<CheckpointResult> earlier;
  std::optional<MapLabels> final_zp;
  for (auto& [steps, zp] : s.checkpoint_labels) {
    if (steps == taken) final_zp = std::move(zp);  // the final model's, labelled already
    else earlier.push_back(evaluate_checkpoint(std::move(zp), K, steps, in));
  }
  RunContext run_context;
  const CellGrid& grid = s.words->grid();
  run_context.map = {s.map_name, grid.width_px(), grid.height_px(), grid.cell_px(), grid.num_cells(),
                     s.words->num_words(), truth.has_value()};
  run_context.started_at = s.started_at;
  for (const auto& r : s.run->records())
    run_context.timings.refinement += r.refine_seconds, run_context.timings.planning += r.plan_seconds;
  run_context.timings.exploration = run_context.timings.refinement + run_context.timings.planning;
  RunReport report = make_run_report(*s.run, *s.settings, in, earlier, std::move(run_context), std::move(final_zp));
  write_run_files(dir, report, *s.run, context.maps.image(s.map_id), truth ? &*truth : nullptr);
  json::write_summary(dir, report, {{"session", s.session}, {"map_id", s.map_id}});
  return report;
}

}  // namespace curio::server
