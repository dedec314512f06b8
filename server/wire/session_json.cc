#include "server/wire/session_json.h"

#include "core/model/frozen_labeler.h"
#include "json/parameters_json.h"
#include "json/run_report_json.h"

namespace curio::server {
namespace {

nlohmann::json coord(const CellCoord& c) { return nlohmann::json::array({c.col, c.row}); }

nlohmann::json time_or_null(const std::string& t) { return t.empty() ? nlohmann::json(nullptr) : nlohmann::json(t); }

}  // namespace

nlohmann::json step_json(const StepView& v, const CellGrid& grid) {
  const StepRecord& r = v.record;
  nlohmann::json candidates = nlohmann::json::array();
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const auto& c = r.candidates[i];
    nlohmann::json j = {{"cell", coord(grid.coord(c.cell))}, {"weight", c.weight}, {"perplexity", c.perplexity}};
    if (i < v.word_perplexity.size()) j["word_perplexity"] = v.word_perplexity[i];
    if (i < v.topic_perplexity.size()) j["topic_perplexity"] = v.topic_perplexity[i];
    candidates.push_back(std::move(j));
  }
  return {{"step", r.step},
          {"cell", coord(grid.coord(r.cell))},
          {"revisit", r.revisit},
          {"labels", r.labels},
          {"candidates", candidates},
          {"next", coord(grid.coord(r.next))},
          {"topic_weights", r.topic_weights},
          {"path_word_perplexity", r.path_word_perplexity},
          {"refinement_tokens", r.refinement_tokens},
          {"refine_ms", r.refine_seconds * 1e3},
          {"plan_ms", r.plan_seconds * 1e3},
          {"online_vs_truth", json::agreement_json(v.online_vs_truth)},
          {"topic_colours", v.topic_colours},
          {"late_steps", v.late_steps}};
}

nlohmann::json session_json(const SessionInfo& i, bool with_last_step) {
  const CellGrid& grid = i.grid;
  nlohmann::json actions = nlohmann::json::array();
  for (const SessionAction a : i.actions) actions.push_back(to_string(a));
  params::Values run = i.parameters;
  run.erase("map_id");
  run.erase("autostart");
  run.erase("experiment");
  const std::string self = "/api/sessions/" + std::to_string(i.id);
  nlohmann::json j = {{"id", i.id},
                      {"map_id", i.map_id},
                      {"experiment", i.experiment ? nlohmann::json(*i.experiment) : nlohmann::json(nullptr)},
                      {"state", to_string(i.state)},
                      {"actions", actions},
                      {"error", i.error},
                      {"steps_done", i.steps_done},
                      {"cell_px", grid.cell_px()},
                      {"late_steps", i.late_steps},
                      {"params", json::values_json(run)},
                      {"has_truth", i.has_truth},
                      {"results_ready", i.results_ready},
                      {"created_at", time_or_null(i.times.created_at)},
                      {"started_at", time_or_null(i.times.started_at)},
                      {"finished_at", time_or_null(i.times.finished_at)},
                      {"links",
                       {{"self", self},
                        {"map", "/api/maps/" + std::to_string(i.map_id)},
                        {"stream", self + "/stream"},
                        {"results", self + "/results/summary.json"},
                        {"results_archive", self + "/results.zip"}}}};
  if (with_last_step) j["last_step"] = i.last_step ? step_json(*i.last_step, grid) : nlohmann::json(nullptr);
  if (!i.results_error.empty()) j["results_error"] = i.results_error;
  return j;
}

nlohmann::json snapshot_json(const SessionSnapshot& s) {
  nlohmann::json j = session_json(s.info);
  nlohmann::json path = nlohmann::json::array();
  for (const CellCoord& c : s.path) path.push_back(coord(c));
  j["path"] = std::move(path);
  const CellGrid& g = s.info.grid;
  j["grid"] = {{"cols", g.cols()}, {"rows", g.rows()}, {"cell_px", g.cell_px()}};
  nlohmann::json history = nlohmann::json::array();
  for (const HistoryPoint& h : s.history)
    history.push_back({{"step", h.step}, {"cell", coord(h.cell)}, {"path_word_perplexity", h.path_word_perplexity},
                       {"online_vs_truth", json::agreement_json(h.online_vs_truth)}});
  j["history"] = std::move(history);
  nlohmann::json seen = nlohmann::json::array();
  for (const SeenCell& c : s.seen) seen.push_back({c.cell.col, c.cell.row, c.step, c.planner, c.word, c.topic});
  j["seen"] = std::move(seen);
  j["topic_colours"] = s.topic_colours;
  return j;
}

nlohmann::json cell_json(const CellView& c) {
  nlohmann::json j = {{"cell", coord(c.cell)}, {"words", c.words}, {"visits", c.visits}};
  j["seen"] = c.seen ? nlohmann::json{{"step", c.seen->step}, {"planner", c.seen->planner},
                                      {"word_perplexity", c.seen->word}, {"topic_perplexity", c.seen->topic}}
                     : nlohmann::json(nullptr);
  if (c.topic_counts) {
    j["topic_counts"] = *c.topic_counts;
    j["label"] = majority_topic(*c.topic_counts);
  } else {
    j["topic_counts"] = nullptr;
    j["label"] = nullptr;
  }
  return j;
}

}  // namespace curio::server
