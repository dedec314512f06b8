#include "server/wire/experiment_json.h"

#include <cmath>

#include "json/parameters_json.h"

namespace curio::server {
namespace {

nlohmann::json optional_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json text_or_null(const std::string& s) { return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s); }

// The run parameters every job shares, as the request gave them (defaults filled).
nlohmann::json shared_parameters(const ExperimentRequest& r) {
  nlohmann::json j = json::values_json(r.values);
  for (const char* per_job : {"planner", "planner_params", "steps", "seed", "start", "mode", "period_ms"}) j.erase(per_job);
  return j;
}

}  // namespace

nlohmann::json experiment_json(const ExperimentInfo& i) {
  nlohmann::json actions = nlohmann::json::array();
  for (const ExperimentAction a : i.actions) actions.push_back(to_string(a));
  nlohmann::json maps = nlohmann::json::array();
  for (std::size_t m = 0; m < i.request.map_ids.size(); ++m)
    maps.push_back({{"id", i.request.map_ids[m]}, {"name", m < i.map_names.size() ? i.map_names[m] : ""}});
  const std::string self = "/api/experiments/" + std::to_string(i.id);
  nlohmann::json results = nlohmann::json::object();
  if (i.results_ready)
    for (const char* f : {"runs.csv", "runs.json", "aggregate.csv", "mi_vs_truth.png", "mi_vs_truth.svg",
                          "mi_vs_batch.png", "mi_vs_batch.svg"})
      results[f] = self + "/results/" + f;
  return {{"id", i.id},
          {"state", to_string(i.state)},
          {"actions", actions},
          {"error", i.error},
          {"maps", maps},
          {"map_ids", i.request.map_ids},
          {"planners", i.request.planners},
          {"lengths", i.request.lengths},
          {"restarts", i.request.restarts},
          {"seed", i.request.seed},
          {"parameters", shared_parameters(i.request)},
          {"progress", {{"jobs_done", i.jobs_done},
                        {"jobs_total", i.jobs_total},
                        {"fraction", i.jobs_total ? static_cast<double>(i.jobs_done) / static_cast<double>(i.jobs_total) : 0.0}}},
          {"eta_s", optional_number(i.eta_s)},
          {"created_at", text_or_null(i.created_at)},
          {"started_at", text_or_null(i.started_at)},
          {"finished_at", text_or_null(i.finished_at)},
          {"results_ready", i.results_ready},
          {"links", {{"self", self},
                     {"stream", self + "/stream"},
                     {"runs", self + "/runs"},
                     {"runs_csv", self + "/runs?format=csv"},
                     {"aggregate", self + "/aggregate"},
                     {"jobs", self + "/jobs"},
                     {"results", results}}}};
}

nlohmann::json aggregate_json(const std::vector<AggregateRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const AggregateRow& r : rows) {
    nlohmann::json metrics = nlohmann::json::object();
    for (std::size_t m = 0; m < r.metrics.size() && m < aggregated_metrics().size(); ++m)
      metrics[aggregated_metrics()[m]] = {
          {"mean", optional_number(r.metrics[m].mean)}, {"sd", optional_number(r.metrics[m].sd)}, {"n", r.metrics[m].n}};
    out.push_back({{"map", r.map}, {"planner", r.planner}, {"length", r.length}, {"metrics", metrics}});
  }
  return out;
}

nlohmann::json runs_json(const CsvTable& table) {
  nlohmann::json rows = nlohmann::json::array();
  const auto& header = table.front();
  for (std::size_t i = 1; i < table.size(); ++i) {
    nlohmann::json row = nlohmann::json::object();
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string& cell = table[i][c];
      if (header[c] == "map" || header[c] == "planner")
        row[header[c]] = cell;
      else if (cell.empty())
        row[header[c]] = nullptr;
      else if (header[c] == "seed")
        row[header[c]] = std::stoull(cell);
      else if (cell.find_first_of(".eEn") == std::string::npos)
        row[header[c]] = std::stoll(cell);
      else
        row[header[c]] = std::stod(cell);
    }
    rows.push_back(std::move(row));
  }
  return {{"columns", header}, {"rows", rows}};
}

nlohmann::json jobs_json(const std::vector<ExperimentJob>& jobs) {
  nlohmann::json out = nlohmann::json::array();
  for (const ExperimentJob& j : jobs) {
    nlohmann::json job = {{"index", j.index}, {"map_id", j.map_id},   {"map", j.map},
                          {"planner", j.planner}, {"restart", j.restart}, {"done", j.done}};
    if (j.done) {
      job["seed"] = j.seed;
      job["seed_text"] = std::to_string(j.seed);  // exact for clients whose numbers are doubles
      job["start"] = {j.start_col, j.start_row};
      nlohmann::json replay = json::values_json(j.replay);
      replay["map_id"] = j.map_id;
      replay["experiment"] = j.experiment;
      job["replay"] = std::move(replay);
    }
    out.push_back(std::move(job));
  }
  return out;
}

}  // namespace curio::server
