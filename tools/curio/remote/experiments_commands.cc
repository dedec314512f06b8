// `curio remote experiments ...`: the paper's experiment (planners x lengths
// x restarts over maps) run by the server's workers, followed, and its tables.
#include <filesystem>

#include "core/explore/run_parameters.h"
#include "core/explore/sweep.h"
#include "json/parameters_json.h"
#include "tools/curio/parameter_flags.h"
#include "tools/curio/remote/exit_codes.h"
#include "tools/curio/remote/follow.h"
#include "tools/curio/remote/json_fields.h"
#include "tools/curio/remote/record_text.h"
#include "tools/curio/remote/remote_commands.h"
#include "tools/curio/remote/remote_output.h"
#include "tools/curio/remote/result_tables.h"
#include "tools/curio/remote/run_commands.h"
#include "tools/remote/problem.h"

namespace curio::cli::remote {
namespace {

using nlohmann::json;

// Run parameters an experiment does not share between its jobs (the sweep
// sets them per job, or budget mode fixes them): the server refuses them, so
// they are no flags of `run` (server/experiments/experiment_request.cc).
const std::vector<std::string> kPerJob = {"planner", "planner_params", "steps", "seed", "start", "mode", "period_ms"};

void judge_experiment(const json& e) {
  const std::string name = "experiment " + std::to_string(integer_of(member(e, "id")));
  const std::string state = string_of(member(e, "state"));
  if (state == "failed") throw RunFailed(name + " failed: " + string_of(member(e, "error")));
  if (state == "cancelled") throw RunFailed(name + " was cancelled (`curio remote experiments resume` goes on)");
}

const RunKind kExperiment = {"experiment", "/api/experiments", watch_experiment, wait_for_experiment,
                             experiment_line, experiment_text, judge_experiment};

struct Run {
  std::vector<std::int64_t> map_ids;
  SweepSpec sweep;  // the paper's planners, lengths, restarts and seed unless given
  FollowChoice follow;
  std::unique_ptr<ParameterFlags> flags;
};

void run(const RemoteOptions& o, const Run& r) {
  json body = curio::json::raw_json(r.flags->raw());
  body["map_ids"] = r.map_ids;
  body["planners"] = r.sweep.planners;
  body["lengths"] = r.sweep.lengths;
  body["restarts"] = r.sweep.restarts;
  body["seed"] = r.sweep.seed;
  const auto api = connect(o);
  finish_created(api, o, kExperiment, api.send("POST", kExperiment.collection, body), r.follow);
}

struct TableRequest {
  std::int64_t id = 0;
  bool runs = false;
  std::vector<std::string> metrics = default_table_metrics();
  TableChoice table;
};

void table(const RemoteOptions& o, const TableRequest& t) {
  const TableFormat format = table_format(o, t.table);
  const auto api = connect(o);
  const std::string path = kExperiment.path(t.id) + (t.runs ? "/runs" : "/aggregate");
  if (format == TableFormat::kCsv) {
    print_out(api.get_text(path + "?format=csv"));  // the server's CSV, byte for byte (runs: curio sweep's runs.csv)
    return;
  }
  const auto answer = api.get(path);
  const bool all = t.metrics.size() == 1 && t.metrics[0] == "all";
  print_table(format, t.runs ? runs_table(answer.value) : aggregate_table(answer.value, all ? std::vector<std::string>{} : t.metrics),
              answer);
}

void download_results(const RemoteOptions& o, std::int64_t id, const std::string& dir) {
  const auto api = connect(o);
  const auto experiment = api.get(kExperiment.path(id));
  const json& files = member(member(experiment.value, "links"), "results");
  if (!files.is_object() || files.empty())
    throw RunFailed("experiment " + std::to_string(id) + " has no results yet (it is " +
                    string_of(member(experiment.value, "state")) + "): `curio remote experiments wait " +
                    std::to_string(id) + "` first");
  std::filesystem::create_directories(dir);
  for (const auto& [name, url] : files.items()) {
    // A plot with nothing to draw (MI vs truth on maps without labels) is a 404: the others are still written.
    try {
      api.download(string_of(url), std::filesystem::path(dir) / name);
    } catch (const curio::remote::ApiError& e) {
      if (e.problem().status != 404) throw;
      note(o, "skipped " + name + ": " + e.what());
    }
  }
  note(o, "wrote the results of experiment " + std::to_string(id) + " into " + dir);
}

}  // namespace

void register_experiments_commands(CLI::App& remote, Options o) {
  auto* experiments = remote.add_subcommand("experiments", "The paper's experiment on the server: run, follow, tables");
  experiments->require_subcommand(1);

  auto r = std::make_shared<Run>();
  auto* run_cmd = experiments->add_subcommand(
      "run", "Start an experiment (planners x lengths x restarts over maps, budget mode); prints its id on stdout");
  run_cmd->add_option("--map", r->map_ids, "a map's id (repeat for several maps)")->required()->check(CLI::PositiveNumber);
  run_cmd->add_option("--planners", r->sweep.planners, "planners to compare (variants as name:key=value)")
      ->delimiter(',')
      ->capture_default_str();
  run_cmd->add_option("--lengths", r->sweep.lengths, "path lengths")->delimiter(',')->capture_default_str();
  run_cmd->add_option("--restarts", r->sweep.restarts, "random restarts per map and planner")->capture_default_str();
  run_cmd->add_option("--seed", r->sweep.seed, "the sweep's seed (as curio sweep --seed)")->capture_default_str();
  add_follow_flags(*run_cmd, r->follow);
  r->flags = std::make_unique<ParameterFlags>(*run_cmd, run_parameters(), std::vector<std::string>{}, kPerJob);
  run_cmd->callback([o, r] { run_remote([&] { run(*o, *r); }); });

  add_follow_commands(
      *experiments, o, kExperiment,
      "Follow an experiment's stream with a progress bar until it has ended (--json: its frames, one per line)",
      "Wait until an experiment has finished (cancelled or failed: exit 7)");

  auto t = std::make_shared<TableRequest>();
  auto* table_cmd = experiments->add_subcommand(
      "table", "Its aggregate table (mean ± sd over restarts per map, planner and length), or --runs: every run");
  add_id(*table_cmd, t->id, "the experiment's id");
  table_cmd->add_flag("--runs", t->runs, "the runs table (curio sweep's runs.csv) instead of the aggregate");
  table_cmd->add_option("--metrics", t->metrics, "the text table's metrics, or 'all'")->delimiter(',')->capture_default_str();
  add_table_options(*table_cmd, t->table);
  table_cmd->callback([o, t] { run_remote([&] { table(*o, *t); }); });

  add_action_commands(*experiments, o, kExperiment,
                      {{"cancel", "Cancel a queued or running experiment"},
                       {"resume", "Resume a cancelled or failed experiment (finished jobs are kept)"}});
  add_delete_command(*experiments, o, kExperiment, "Delete an experiment and its results (jobs in flight are cancelled)");
  add_show_command(*experiments, o, kExperiment, "One experiment: state, progress, ETA, what it runs");

  auto res_id = std::make_shared<std::int64_t>();
  auto dir = std::make_shared<std::string>();
  auto* res = experiments->add_subcommand("results", "Download a finished experiment's files: tables, Fig. 4 plots (PNG, SVG)");
  add_id(*res, *res_id, "the experiment's id");
  res->add_option("--out", *dir, "the folder to write them into")->required();
  res->callback([o, res_id, dir] { run_remote([&] { download_results(*o, *res_id, *dir); }); });

  auto listing = std::make_shared<TableChoice>();
  auto* list = experiments->add_subcommand("list", "Every experiment the server holds, oldest first");
  add_table_options(*list, *listing);
  list->callback([o, listing] {
    run_remote([&] {
      const TableFormat format = table_format(*o, *listing);
      const auto answer = connect(*o).get("/api/experiments");
      print_table(format, experiments_table(member(answer.value, "experiments")), answer);
    });
  });
}

}  // namespace curio::cli::remote
