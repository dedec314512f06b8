#include "server/experiments/experiment_results.h"

#include "core/io/atomic_file.h"
#include "core/render/sweep_plots.h"
#include "core/report/sweep_statistics.h"
#include "json/json_text.h"
#include "json/parameters_json.h"
#include "json/sweep_statistics_json.h"

namespace curio::server {

std::vector<std::string> runs_table_map_names(MapSource& maps, const std::vector<std::int64_t>& map_ids) {
  std::vector<std::string> names;
  for (const std::int64_t id : map_ids) {
    std::string stem = std::filesystem::path(maps.name(id)).stem().string();
    if (stem.empty()) stem = "map-" + std::to_string(id);
    for (char& c : stem)
      if (c == ',' || c == '\n' || c == '\r' || c == '"') c = '_';
    names.push_back(std::move(stem));
  }
  for (std::size_t m = 0; m < names.size(); ++m)
    for (std::size_t k = 0; k < m; ++k)
      if (names[k] == names[m]) names[m].append("-").append(std::to_string(map_ids[m]));  // not "-" + ...: GCC 12 -Wrestrict
  return names;
}

const std::vector<std::string>& experiment_result_files() {
  static const std::vector<std::string> files = {"runs.csv",        "runs.json",       "aggregate.csv",
                                                 "mi_vs_truth.png", "mi_vs_truth.svg", "mi_vs_batch.png",
                                                 "mi_vs_batch.svg"};
  return files;
}

void write_experiment_results(const std::filesystem::path& dir, const ExperimentInfo& info, const CsvTable& table) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "runs.csv", csv_text(table));
  write_file_atomically(dir / "aggregate.csv", aggregate_csv(sweep_aggregate(table)));
  const auto statistics = sweep_statistics(table, reported_metrics());
  for (const PlotFile& f : sweep_plots(statistics)) write_file_atomically(dir / f.name, f.bytes);
  // What ran, as `curio sweep` records it: the shared parameters, and each
  // planner's own (its variant's, else its defaults).
  const ExperimentRequest& r = info.request;
  nlohmann::json shared = json::values_json(r.values);
  for (const char* per_job : {"planner", "planner_params", "steps", "seed", "start"}) shared.erase(per_job);
  nlohmann::json planner_params = nlohmann::json::object();
  for (const auto& p : r.planners) {
    const PlannerChoice choice = parse_planner_choice(p);
    planner_params[p] = validate_planner_params(choice.name, choice.params);
  }
  const nlohmann::json runs = {{"experiment", info.id},     {"map_ids", r.map_ids},       {"maps", info.map_names},
                               {"planners", r.planners},    {"lengths", r.lengths},       {"restarts", r.restarts},
                               {"seed", r.seed},            {"jobs", r.jobs()},           {"parameters", shared},
                               {"planner_params", planner_params}, {"statistics", json::statistics_json(statistics)}};
  write_file_atomically(dir / "runs.json", json::json_text(runs, 2) + "\n");
}

}  // namespace curio::server
