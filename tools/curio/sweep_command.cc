// `curio sweep` and `curio sweep-merge`: the paper's experiment — planners ×
// path lengths × restarts over maps — on all cores or split into shards for a
// job array, with the table of runs and the plots of MI against path length.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "core/io/atomic_file.h"
#include "core/render/sweep_plots.h"
#include "core/report/sweep_statistics.h"
#include "core/report/sweep_table.h"
#include "core/simd/kernel_choice.h"
#include "json/json_text.h"
#include "json/parameters_json.h"
#include "json/sweep_statistics_json.h"
#include "tools/curio/commands.h"
#include "tools/curio/explore_options.h"
#include "tools/curio/map_words.h"
#include "tools/curio/progress_bar.h"

namespace curio::cli {
namespace {

struct SweepCommand {
  std::vector<std::string> maps, labels;
  std::optional<std::int32_t> ignore;
  MapWordsOptions words;
  ExploreOptions explore;
  std::vector<std::string> planners = {"random-walk", "stochastic-coverage", "word-perplexity", "topic-perplexity"};
  std::vector<int> lengths = {20, 40, 80, 160, 320};
  int restarts = 20;
  std::uint64_t seed = 1;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::string shard, out;
};

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      const std::size_t i = std::stoul(text.substr(0, slash)), n = std::stoul(text.substr(slash + 1));
      if (n > 0 && i < n) return {i, n};
    }
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("--shard expects i/n with 0 <= i < n (e.g. 3/16), got '" + text + "'");
}

// --param name=value: into every planner of the sweep that has the parameter
// and does not set it itself ("word-surprise:momentum=0" does), as a variant,
// so what a sweep records under each planner is what it ran.
std::vector<std::string> with_shared_params(std::vector<std::string> planners, const std::vector<std::string>& entries) {
  for (const std::string& entry : entries) {
    const auto [name, raw] = parse_assignment(entry);
    if (raw.kind != params::RawValue::Kind::kInteger && raw.kind != params::RawValue::Kind::kNumber)
      throw std::invalid_argument("--param " + entry + ": planner parameters are numbers");
    bool used = false;
    for (std::string& planner : planners) {
      const PlannerChoice choice = parse_planner_choice(planner);
      if (!planner_info(choice.name).params.find(name) || choice.params.contains(name)) continue;
      planner += ":" + entry;
      used = true;
    }
    if (!used)
      throw std::invalid_argument("--param " + entry + ": no planner of this sweep has a parameter '" + name +
                                  "' (give a planner's own as --planners name:" + name + "=value)");
  }
  return planners;
}

void write_sweep_plots(const std::string& dir, const std::vector<MetricStatistics>& statistics) {
  for (const PlotFile& f : sweep_plots(statistics)) write_file_atomically(dir + "/" + f.name, f.bytes);
}

// A map's name in the tables: its file's stem, or its folder's name when
// several maps share a stem (a set of folders each holding a map.png).
std::string map_name(const std::vector<std::string>& paths, std::size_t m) {
  const auto stem = [&](std::size_t i) { return std::filesystem::path(paths[i]).stem().string(); };
  for (std::size_t i = 0; i < paths.size(); ++i)
    if (i != m && stem(i) == stem(m)) {
      const std::string folder = std::filesystem::absolute(paths[m]).parent_path().filename().string();
      return folder.empty() ? paths[m] : folder;
    }
  return stem(m);
}

void run(const SweepCommand& o) {
  if (!o.labels.empty() && o.labels.size() != o.maps.size())
    throw std::invalid_argument("give one --labels per --map (or none): " + std::to_string(o.maps.size()) + " maps, " +
                                std::to_string(o.labels.size()) + " label images");
  const auto t0 = std::chrono::steady_clock::now();
  const params::Values values = o.explore.flags->resolve();
  const std::vector<std::string> planners = with_shared_params(o.planners, o.explore.sweep_planner_params);
  SweepSpec spec = sweep_spec(planners, o.lengths, o.restarts, o.seed, RunSettings{});  // fails before maps load

  std::vector<SweepMap> maps;
  RunSettings settings;
  for (std::size_t m = 0; m < o.maps.size(); ++m) {
    std::fprintf(stderr, "map %s\n", o.maps[m].c_str());
    MapWords loaded = load_map_words(o.maps[m], o.words, requested_cell_px(values));
    SweepMap map;
    map.name = map_name(o.maps, m);
    map.words = loaded.words;
    if (!o.labels.empty() && o.labels[m] != "none")
      map.truth = load_ground_truth(o.labels[m], *map.words, o.ignore);
    if (m == 0) {
      settings = run_settings(values, map.words->grid());
      spec = sweep_spec(planners, o.lengths, o.restarts, o.seed, settings);
    }
    if (o.explore.batch)
      map.batch = batch_reference_labels(map.words, spec.base.model, settings.batch, o.seed, o.explore.batch_cache);
    maps.push_back(std::move(map));
  }
  std::vector<SweepJob> jobs = sweep_jobs(spec, maps.size());
  std::string table_name = "runs.csv";
  if (!o.shard.empty()) {
    const auto [i, n] = parse_shard(o.shard);
    jobs = shard_of(jobs, i, n);
    table_name = "runs-shard-" + std::to_string(i) + "-of-" + std::to_string(n) + ".csv";
  }
  std::vector<SweepResult> results;
  {
    ProgressBar bar("sweep runs", static_cast<long>(jobs.size()));
    results = run_sweep(spec, maps, jobs, o.threads, [&](std::size_t done, std::size_t) { bar.update(static_cast<long>(done)); });
  }
  make_output_dir(o.out);
  const CsvTable table = sweep_table(results);
  write_csv(o.out + "/" + table_name, table);
  std::vector<MetricStatistics> statistics;
  if (o.shard.empty()) {
    statistics = sweep_statistics(table, reported_metrics());
    write_sweep_plots(o.out, statistics);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // What ran: the shared parameters; each planner's own are in its name (a variant) or its defaults.
  nlohmann::json planner_params = nlohmann::json::object();
  for (const auto& p : spec.planners) {
    const PlannerChoice choice = parse_planner_choice(p);
    planner_params[p] = validate_planner_params(choice.name, choice.params);
  }
  nlohmann::json shared = json::values_json(settings.values);
  for (const char* per_job : {"planner", "planner_params", "steps", "seed", "start"}) shared.erase(per_job);
  nlohmann::json info = {{"maps", o.maps}, {"labels", o.labels},
                         {"ignore", o.ignore ? nlohmann::json(*o.ignore) : nlohmann::json(nullptr)},
                         {"planners", spec.planners}, {"lengths", o.lengths}, {"restarts", o.restarts},
                         {"seed", o.seed}, {"shard", o.shard}, {"jobs", jobs.size()}, {"threads", o.threads},
                         {"kernel", simd::active_kernel_name()}, {"seconds", seconds}, {"parameters", shared},
                         {"planner_params", planner_params}};
  if (o.shard.empty()) info["statistics"] = json::statistics_json(statistics);
  write_file_atomically(o.out + "/" + table_name.substr(0, table_name.size() - 4) + ".json", json::json_text(info, 2) + "\n");
  std::printf("%zu runs (%zu rows) in %.1fs; wrote %s/%s%s\n", jobs.size(), results.size(), seconds, o.out.c_str(),
              table_name.c_str(), o.shard.empty() ? " and mi_vs_{truth,batch}.{png,svg}" : "");
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "Run the paper's experiment: planners x path lengths x restarts over maps");
  auto o = std::make_shared<SweepCommand>();
  cmd->add_option("--map", o->maps, "map images (repeat for several maps)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--labels", o->labels, "ground-truth label images, one per map ('none' for a map without)");
  cmd->add_option("--ignore", o->ignore, "label value to leave out of the evaluation, on every map");
  cmd->add_option("--planners", o->planners, "planners to compare")->delimiter(',')->capture_default_str();
  cmd->add_option("--lengths", o->lengths, "path lengths")->delimiter(',')->capture_default_str();
  cmd->add_option("--restarts", o->restarts, "random restarts per planner")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--seed", o->seed, "sweep seed (restart r uses the same start for every planner)")->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads")->check(CLI::Range(1u, 1024u))->capture_default_str();
  cmd->add_option("--shard", o->shard, "run only shard i of n (i/n), e.g. a job array's index");
  add_map_words_options(*cmd, o->words);
  add_explore_options(*cmd, o->explore, /*single_run=*/false);
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->callback([o] { run(*o); });

  auto* merge = app.add_subcommand("sweep-merge", "Merge sharded sweep tables and draw the plots");
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  merge->add_option("--inputs", *inputs, "shard tables (runs-shard-*.csv)")->required()->check(CLI::ExistingFile);
  merge->add_option("--out", *out, "output directory")->required();
  merge->callback([inputs, out] {
    std::vector<CsvTable> tables;
    for (const auto& p : *inputs) tables.push_back(read_csv(p));
    const CsvTable merged = merge_tables(tables);
    make_output_dir(*out);
    write_csv(*out + "/runs.csv", merged);
    const auto statistics = sweep_statistics(merged, reported_metrics());
    write_sweep_plots(*out, statistics);
    nlohmann::json info = {{"merged_from", *inputs}, {"statistics", json::statistics_json(statistics)}};
    // The shards ran with one set of parameters: keep the first shard's record of them.
    const std::string first_info = inputs->front().substr(0, inputs->front().size() - 4) + ".json";
    if (std::filesystem::exists(first_info)) {
      const auto shard_info = nlohmann::json::parse(std::ifstream(first_info), nullptr, /*allow_exceptions=*/false);
      if (shard_info.is_object() && shard_info.contains("parameters")) info["parameters"] = shard_info["parameters"];
    }
    std::ofstream(*out + "/runs.json") << info.dump(2) << '\n';
    std::printf("merged %zu tables (%zu rows) into %s/runs.csv, runs.json and mi_vs_{truth,batch}.{png,svg}\n",
                tables.size(), merged.size() - 1, out->c_str());
  });
}

}  // namespace curio::cli
