#include "core/explore/run_parameters.h"

namespace curio {
namespace {

using params::Spec;
using params::Type;

Spec integer(std::string name, std::int64_t def, double min, double max, std::string unit, std::string help,
             std::string cli = "") {
  Spec s;
  s.name = std::move(name);
  s.type = Type::kInteger;
  s.default_value = def;
  s.min = min;
  s.max = max;
  s.unit = std::move(unit);
  s.help = std::move(help);
  s.cli = std::move(cli);
  return s;
}

Spec number(std::string name, double def, double min, double max, bool min_exclusive, std::string help) {
  Spec s;
  s.name = std::move(name);
  s.type = Type::kNumber;
  s.default_value = def;
  s.min = min;
  s.max = max;
  s.min_exclusive = min_exclusive;
  s.help = std::move(help);
  return s;
}

Spec choice(std::string name, std::string def, std::vector<std::string> choices, std::string help) {
  Spec s;
  s.name = std::move(name);
  s.type = Type::kChoice;
  s.default_value = std::move(def);
  s.choices = std::move(choices);
  s.help = std::move(help);
  return s;
}

Spec with_cli(Spec s, std::string cli) {
  s.cli = std::move(cli);
  return s;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& p : planner_catalogue()) names.push_back(p.name);
  return names;
}

const params::Table& planner_table_of(const params::Values& so_far) {
  return planner_info(so_far.text("planner")).params;
}

params::Table make_table() {
  const ExplorationParams run;
  const TopicModelParams model;
  const LabelingOptions labelling;
  const BatchOptions batch;
  Spec planner_params;
  planner_params.name = "planner_params";
  planner_params.type = Type::kObject;
  planner_params.help = "the planner's own parameters, name: number (see each planner's list)";
  planner_params.cli = "--param";
  Spec start;
  start.name = "start";
  start.type = Type::kCell;
  start.help = "start cell [col, row]; drawn from the seed when absent";
  constexpr double kMaxSafeInteger = 9007199254740991.0;  // 2^53 − 1: exact in every JSON client
  return params::Table(
      "run",
      {
          choice("planner", run.planner, planner_names(), "how the robot chooses its next cell"),
          planner_params,
          integer("steps", run.steps, 1, 1'000'000, "steps", "path length: the number of time steps"),
          integer("seed", static_cast<std::int64_t>(run.seed), 0, kMaxSafeInteger, "",
                  "runs with the same seed and inputs are the same (budget mode)"),
          start,
          choice("mode", to_string(run.mode), {"budget", "wall-clock"},
                 "budget: a fixed amount of refinement per step (reproducible); wall-clock: refine for the period"),
          integer("budget", static_cast<std::int64_t>(run.budget), 1, 1e9, "token updates",
                  "refinement per step in budget mode"),
          integer("period_ms", run.period.count(), 0, 600'000, "ms",
                  "time between steps; 0: as fast as possible, never late (budget mode); in wall-clock mode "
                  "refinement fills it"),
          number("tau", run.tau, 0, 1, false, "Algorithm 1: share of refinement spent on the newest cell"),
          integer("K", model.num_topics, 1, TopicModelParams::kMaxTopics, "topics", "number of topics", "-K,--topics"),
          number("alpha", model.alpha, 0, TopicModelParams::kMaxPrior, true,
                 "Dirichlet prior on the topics of a neighbourhood"),
          number("beta", model.beta, 0, TopicModelParams::kMaxPrior, true, "Dirichlet prior on the words of a topic"),
          integer("delta", model.delta, 0, 64, "cells", "neighbourhood depth G(c)"),
          choice("neighbourhood", to_string(model.shape), {"cross", "square"},
                 "shape of G(c): the axis-aligned cross (ROST) or the square around the cell"),
          with_cli(choice("initialisation", to_string(model.initialisation), {"uniform", "sequential"},
                          "initial labels of added words: uniform (a random topic, as ROST) or sequential (drawn "
                          "from Eq. 2 given everything so far)"),
                   "--init"),
          integer("cell_px", 16, 4, 256, "px", "cell side; a map's words are regrouped once per size"),
          integer("labelling_sweeps", labelling.sweeps, 0, 10'000, "sweeps",
                  "Gibbs sweeps labelling the whole map with the learned model (Z_p)"),
          integer("batch_sweeps", batch.max_sweeps, 1, 100'000, "sweeps",
                  "at most this many sweeps of the batch reference labelling (Z_b)"),
      },
      {{"planner_params", &planner_table_of}});
}

}  // namespace

const params::Table& run_parameters() {
  static const params::Table table = make_table();
  return table;
}

int requested_cell_px(const params::Values& v) { return static_cast<int>(v.integer("cell_px")); }

TopicModelParams topic_model_params(const params::Values& v) {
  TopicModelParams m;
  m.num_topics = static_cast<int>(v.integer("K"));
  m.alpha = v.number("alpha");
  m.beta = v.number("beta");
  m.delta = static_cast<int>(v.integer("delta"));
  m.shape = parse_neighbourhood_shape(v.text("neighbourhood"));
  m.initialisation = parse_initialisation(v.text("initialisation"));
  return m;
}

RunSettings run_settings(const params::Values& v, const CellGrid& grid) {
  RunSettings s;
  s.values = v;
  ExplorationParams& p = s.exploration;
  p.planner = v.text("planner");
  for (const auto& [name, value] : v.nested("planner_params")) p.planner_params[name] = std::get<double>(value);
  p.steps = static_cast<int>(v.integer("steps"));
  p.seed = static_cast<std::uint64_t>(v.integer("seed"));
  if (const auto at = v.cell("start")) {
    if (!grid.contains({at->col, at->row}))
      throw params::ParamError("start", "'start' " + params::value_text(*at) + " is outside the map's " +
                                            std::to_string(grid.cols()) + "x" + std::to_string(grid.rows()) +
                                            " cell grid");
    p.start = grid.id({at->col, at->row});
  }
  p.mode = parse_step_mode(v.text("mode"));
  p.budget = static_cast<std::uint64_t>(v.integer("budget"));
  p.period = std::chrono::milliseconds(v.integer("period_ms"));
  if (p.mode == StepMode::kWallClock && p.period.count() < 1)
    throw params::ParamError("period_ms", "'period_ms' 0 (as fast as possible) is for budget mode: a wall-clock step "
                                          "refines for its whole period, so give it 1 ms or more");
  p.tau = v.number("tau");
  p.model = topic_model_params(v);
  s.cell_px = requested_cell_px(v);
  s.labelling.sweeps = static_cast<int>(v.integer("labelling_sweeps"));
  s.labelling.delta = p.model.delta;
  s.labelling.shape = p.model.shape;
  s.batch.max_sweeps = static_cast<int>(v.integer("batch_sweeps"));
  p.validate(grid);
  return s;
}

}  // namespace curio
