// `curio probe`: what the curious planners' signals know. Runs explorations
// and, at every step, scores each unvisited candidate with every signal —
// Eq. 7, Eq. 8, Eq. 8's label share of the robot's own topic, and the
// folded-in signals of core/model/candidate_surprise.h — then reports how
// well each ranks a candidate whose true class the path has not seen above
// one whose class it has (a within-step AUC), and their spread.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/explore/sweep.h"
#include "core/model/candidate_surprise.h"
#include "core/model/perplexity.h"
#include "core/io/atomic_file.h"
#include "json/json_text.h"
#include "json/parameters_json.h"
#include "tools/curio/commands.h"
#include "tools/curio/explore_options.h"
#include "tools/curio/map_words.h"

namespace curio::cli {
namespace {

struct ProbeCommand {
  std::string map, labels, out;
  std::optional<std::int32_t> ignore;
  MapWordsOptions words;
  ExploreOptions explore;
  int restarts = 5;
};

const std::vector<std::string> kSignals = {"word_perplexity", "topic_perplexity", "folded_topic_perplexity",
                                           "mix_surprise", "word_surprise"};

struct Row {
  int restart = 0;
  std::size_t step = 0;
  bool novel = false;              // the candidate's true class is not among the visited cells' classes
  double own_topic_share = 0;      // Eq. 8's labels equal to the robot's cell's majority topic
  std::vector<double> signal;      // kSignals
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void run(const ProbeCommand& o) {
  const params::Values values = o.explore.flags->resolve();
  const MapWords loaded = load_map_words(o.map, o.words, requested_cell_px(values));
  const GroundTruth truth = load_ground_truth(o.labels, *loaded.words, o.ignore);
  const CellGrid& grid = loaded.words->grid();
  const RunSettings settings = run_settings(values, grid);
  std::vector<Row> rows;
  for (int r = 0; r < o.restarts; ++r) {
    ExplorationParams p = settings.exploration;
    p.seed = restart_seed(settings.exploration.seed, 0, r);
    p.start = static_cast<CellId>(Rng(p.seed ^ 0x5717ULL).below(grid.num_cells()));
    Exploration run(loaded.words, p);
    Rng rng(p.seed ^ 0x9e0be);
    while (!run.finished()) {
      const StepRecord& rec = run.step();
      const TopicModel& model = run.model();
      std::set<TopicLabel> seen;
      for (CellId c = 0; c < grid.num_cells(); ++c)
        if (run.visits()[c] > 0 && truth.cell_class[c] != kNoLabel) seen.insert(truth.cell_class[c]);
      std::vector<int> hist(model.num_topics(), 0);
      for (TopicLabel z : rec.labels) ++hist[z];
      const int own_topic = static_cast<int>(std::max_element(hist.begin(), hist.end()) - hist.begin());
      for (const auto& c : rec.candidates) {
        if (run.visits()[c.cell] > 0 || truth.cell_class[c.cell] == kNoLabel || model.words().count(c.cell) == 0)
          continue;
        Row row;
        row.restart = r;
        row.step = rec.step;
        row.novel = !seen.count(truth.cell_class[c.cell]);
        row.own_topic_share = temporary_label_share(model, c.cell, own_topic, rng);
        row.signal = {word_perplexity(model, c.cell, rec.topic_weights),
                      topic_perplexity(model, c.cell, rec.topic_weights, rng),
                      folded_topic_perplexity(model, c.cell, rec.topic_weights, 5, rng),
                      mix_surprise(model, c.cell, rec.topic_weights, 5, rng),
                      word_surprise(model, c.cell, rec.topic_weights)};
        rows.push_back(std::move(row));
      }
    }
    std::fprintf(stderr, "restart %d/%d done\n", r + 1, o.restarts);
  }

  nlohmann::json signals = nlohmann::json::object();
  for (std::size_t s = 0; s < kSignals.size(); ++s) {
    // Within-step AUC: over pairs (novel, seen) of candidates at the same step.
    double wins = 0, pairs = 0;
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < rows.size(); ++j) {
        if (rows[i].restart != rows[j].restart || rows[i].step != rows[j].step) continue;
        if (!rows[i].novel || rows[j].novel) continue;
        pairs += 1;
        wins += rows[i].signal[s] > rows[j].signal[s] ? 1.0 : rows[i].signal[s] == rows[j].signal[s] ? 0.5 : 0.0;
      }
    std::vector<double> all;
    for (const auto& row : rows) all.push_back(row.signal[s]);
    signals[kSignals[s]] = {{"within_step_auc", pairs > 0 ? wins / pairs : NAN}, {"pairs", pairs},
                            {"median", quantile(all, 0.5)}, {"p90", quantile(all, 0.9)}};
    std::printf("%-26s within-step AUC %.3f (%g pairs)  median %.4g  p90 %.4g\n", kSignals[s].c_str(),
                pairs > 0 ? wins / pairs : NAN, pairs, quantile(all, 0.5), quantile(all, 0.9));
  }
  std::vector<double> share, share_novel;
  std::size_t novel = 0;
  for (const auto& row : rows) {
    share.push_back(row.own_topic_share);
    if (row.novel) {
      share_novel.push_back(row.own_topic_share);
      ++novel;
    }
  }
  std::printf("Eq. 8 labels in the robot's own topic: median %.3f (novel candidates %.3f); %zu candidates, %zu novel\n",
              quantile(share, 0.5), quantile(share_novel, 0.5), rows.size(), novel);
  make_output_dir(o.out);
  const nlohmann::json summary = {
      {"map", o.map},
      {"parameters", json::values_json(values)},
      {"restarts", o.restarts},
      {"candidates", rows.size()},
      {"novel_candidates", novel},
      {"signals", signals},
      {"eq8_own_topic_share", {{"median", quantile(share, 0.5)}, {"novel_median", quantile(share_novel, 0.5)},
                               {"p90", quantile(share, 0.9)}}}};
  write_file_atomically(o.out + "/probe.json", json::json_text(summary, 2) + "\n");
}

}  // namespace

void register_probe_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("probe", "Measure what the curious planners' signals know about unseen terrain");
  auto o = std::make_shared<ProbeCommand>();
  cmd->add_option("--map", o->map, "map image")->required()->check(CLI::ExistingFile);
  cmd->add_option("--labels", o->labels, "ground-truth label image")->required()->check(CLI::ExistingFile);
  cmd->add_option("--ignore", o->ignore, "label value to leave out");
  cmd->add_option("--restarts", o->restarts, "runs")->check(CLI::Range(1, 1000))->capture_default_str();
  add_map_words_options(*cmd, o->words);
  add_explore_options(*cmd, o->explore);
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace curio::cli
