#include "server/sessions/session_results.h"

#include "core/report/run_files.h"
#include "json/run_report_json.h"

namespace curio::server {

RunReport write_session_results(SessionRun& s, SessionContext& context, const std::filesystem::path& dir) {
  // The labels as they are now: labels uploaded during the run count.
  const std::optional<GroundTruth> truth = context.maps.ground_truth(s.map_id, *s.words);
  const GroundTruth* truth_or_null = truth ? &*truth : nullptr;
  const ExplorationParams& p = s.settings->exploration;
  const int K = p.model.num_topics;
  // Everything that does not need the final model's Z_p first: the last step
  // has just begun that labelling, on another worker where one is free.
  const ReferenceAgreement references = reference_agreement(*s.words, K, p.seed, truth_or_null, &s.batch);
  const EvaluationInputs in{s.words.get(), truth_or_null, &s.batch, s.settings->labelling, p.seed, &references};
  std::vector<CheckpointResult> earlier;
  for (auto& [steps, zp] : s.earlier_checkpoint_labels) earlier.push_back(evaluate_checkpoint(std::move(zp), K, steps, in));
  s.earlier_checkpoint_labels.clear();
  RunContext run_context;
  const CellGrid& grid = s.words->grid();
  run_context.map = {s.map_name, grid.width_px(), grid.height_px(), grid.cell_px(), grid.num_cells(),
                     s.words->num_words(), truth.has_value()};
  run_context.started_at = s.started_at;
  for (const auto& r : s.run->records())
    run_context.timings.refinement += r.refine_seconds, run_context.timings.planning += r.plan_seconds;
  run_context.timings.exploration = run_context.timings.refinement + run_context.timings.planning;
  write_walk_files(dir, *s.run, truth_or_null);
  std::optional<MapLabels> final_zp = s.final_labels ? s.final_labels() : std::nullopt;
  RunReport report = make_run_report(*s.run, *s.settings, in, earlier, std::move(run_context), std::move(final_zp));
  write_labelling_pictures(dir, report, *s.run, context.maps.image(s.map_id));
  json::write_summary(dir, report, {{"session", s.session}, {"map_id", s.map_id}});
  return report;
}

}  // namespace curio::server
