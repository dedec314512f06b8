#include "server/experiments/experiment_request.h"

#include <algorithm>

#include "server/errors/service_error.h"

namespace curio::server {
namespace {

using params::RawValue;
using params::Spec;

// Set per job by the sweep (run_sweep_job), or fixed for experiments (budget mode).
const std::vector<std::string> kNotShared = {"planner", "planner_params", "steps", "seed", "start", "mode", "period_ms"};

Spec list_field(std::string name, std::string help) {
  Spec s;
  s.name = std::move(name);
  s.type = params::Type::kObject;  // listed as a list by the wire layer; checked here
  s.required = true;
  s.help = std::move(help);
  return s;
}

params::Table make_table() {
  Spec restarts;
  restarts.name = "restarts";
  restarts.type = params::Type::kInteger;
  restarts.default_value = std::int64_t{20};
  restarts.min = 1;
  restarts.max = 100'000;
  restarts.help = "random restarts per map and planner; restart r starts every planner at the same cell and seed";
  Spec seed = *run_parameters().find("seed");
  seed.default_value = std::int64_t{1};
  seed.help = "the sweep's seed: each restart's seed and start cell are drawn from it (as `curio sweep --seed`)";
  return params::Table("experiment", {restarts, seed})
      .with(run_parameters().without(kNotShared, "run"), "experiment");
}

[[noreturn]] void invalid(const std::string& field, const std::string& message) {
  throw ServiceError(ServiceError::Kind::kInvalid, "Invalid experiment", message, field);
}

const RawValue* member(const RawValue& object, const std::string& name) {
  for (const auto& m : object.members)
    if (m.name == name && m.value.kind != RawValue::Kind::kNull) return &m.value;
  return nullptr;
}

// The one check the table cannot make alone: names must be the table's or a list field's.
void refuse_unknown_names(const RawValue& given) {
  std::vector<std::string> known;
  for (const Spec& s : experiment_list_fields()) known.push_back(s.name);
  for (const Spec& s : experiment_parameters().specs()) known.push_back(s.name);
  for (const auto& m : given.members) {
    if (std::find(known.begin(), known.end(), m.name) != known.end()) continue;
    std::string message = "unknown parameter '" + m.name + "' for an experiment";
    if (const auto near = params::closest_name(m.name, known)) message += " (did you mean '" + *near + "'?)";
    if (m.name == "mode" || m.name == "period_ms")
      message += ": experiments run in budget mode, as fast as the workers allow";
    std::string names;
    for (const auto& k : known) names += (names.empty() ? "'" : ", '") + k + "'";
    invalid(m.name, message + "; the parameters are: " + names);
  }
}

const std::vector<RawValue>& list_of(const RawValue& given, const std::string& name, std::size_t max) {
  const RawValue* v = member(given, name);
  if (!v) invalid(name, "'" + name + "' is required: " + [&] {
    for (const Spec& s : experiment_list_fields())
      if (s.name == name) return s.help;
    return std::string();
  }());
  if (v->kind != RawValue::Kind::kList) invalid(name, "'" + name + "' must be a list, got " + v->shown);
  if (v->items.empty()) invalid(name, "'" + name + "' must not be empty");
  if (v->items.size() > max)
    invalid(name, "'" + name + "' has " + std::to_string(v->items.size()) + " entries; the server's limit is " +
                      std::to_string(max));
  return v->items;
}

std::int64_t whole_number(const RawValue& v, const std::string& field, std::int64_t min, std::int64_t max) {
  if (v.kind != RawValue::Kind::kInteger || v.integer < min || v.integer > max)
    invalid(field, "'" + field + "' must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                       "], got " + v.shown);
  return v.integer;
}

// A planner as text ("word-surprise:momentum=0") or as {"planner": name, "planner_params": {...}}.
std::string planner_entry(const RawValue& v, const std::string& field) {
  std::string text;
  if (v.kind == RawValue::Kind::kText) {
    text = v.text;
  } else if (v.kind == RawValue::Kind::kObject) {
    static const params::Table table = [] {
      std::vector<std::string> others;
      for (const Spec& s : run_parameters().specs())
        if (s.name != "planner" && s.name != "planner_params") others.push_back(s.name);
      return run_parameters().without(others, "planner");
    }();
    params::Values checked;
    try {
      checked = table.resolve(v);
    } catch (const params::ParamError& e) {
      invalid(field + "." + e.field(), std::string(field) + ": " + e.what());
    }
    text = checked.text("planner");
    // Only the parameters given, in the client's order: what the tables name the variant.
    if (const RawValue* given = member(v, "planner_params"))
      for (const auto& m : given->members) text += ":" + m.name + "=" + params::value_text(checked.at("planner_params." + m.name));
  } else {
    invalid(field, "'" + field + "' must be a planner name (\"topic-perplexity\", \"word-surprise:momentum=0\") or "
                   "{\"planner\": name, \"planner_params\": {...}}, got " + v.shown);
  }
  try {
    parse_planner_choice(text);
  } catch (const std::exception& e) {
    invalid(field, "'" + field + "': " + e.what());
  }
  return text;
}

}  // namespace

const params::Table& experiment_parameters() {
  static const params::Table table = make_table();
  return table;
}

const std::vector<params::Spec>& experiment_list_fields() {
  static const std::vector<Spec> fields = {
      list_field("map_ids", "the maps to explore, by id (GET /api/maps lists them); each needs its words extracted"),
      list_field("planners", "planners to compare: names (GET /api/planners), \"name:key=value\" variants, or "
                             "{\"planner\": name, \"planner_params\": {...}}"),
      list_field("lengths", "path lengths (steps) at which every run is evaluated; one run per job goes to the longest"),
  };
  return fields;
}

ExperimentRequest parse_experiment_request(const RawValue& given, const ExperimentLimits& limits) {
  if (given.kind != RawValue::Kind::kObject)
    invalid("", "an experiment must be an object of name: value, got " + given.shown);
  refuse_unknown_names(given);
  ExperimentRequest r;
  const auto& maps = list_of(given, "map_ids", limits.max_maps);
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const std::string field = "map_ids[" + std::to_string(i) + "]";
    r.map_ids.push_back(whole_number(maps[i], field, 1, std::numeric_limits<std::int64_t>::max()));
    if (std::count(r.map_ids.begin(), r.map_ids.end(), r.map_ids.back()) > 1)
      invalid(field, "map " + std::to_string(r.map_ids.back()) + " appears twice in 'map_ids'");
  }
  const auto& planners = list_of(given, "planners", limits.max_planners);
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const std::string field = "planners[" + std::to_string(i) + "]";
    r.planners.push_back(planner_entry(planners[i], field));
    if (std::count(r.planners.begin(), r.planners.end(), r.planners.back()) > 1)
      invalid(field, "planner '" + r.planners.back() + "' appears twice in 'planners'");
  }
  const auto& lengths = list_of(given, "lengths", limits.max_lengths);
  for (std::size_t i = 0; i < lengths.size(); ++i)
    r.lengths.push_back(static_cast<int>(whole_number(lengths[i], "lengths[" + std::to_string(i) + "]", 1, 1'000'000)));

  RawValue scalars = given;
  std::erase_if(scalars.members, [](const RawValue::Member& m) {
    return m.name == "map_ids" || m.name == "planners" || m.name == "lengths";
  });
  try {
    r.values = experiment_parameters().resolve(scalars);
  } catch (const params::ParamError& e) {
    invalid(e.field(), e.what());
  }
  r.restarts = static_cast<int>(r.values.integer("restarts"));
  r.seed = static_cast<std::uint64_t>(r.values.integer("seed"));
  if (r.jobs() > limits.max_jobs)
    invalid("restarts", std::to_string(r.map_ids.size()) + " maps x " + std::to_string(r.planners.size()) +
                            " planners x " + std::to_string(r.restarts) + " restarts = " + std::to_string(r.jobs()) +
                            " jobs; the server runs at most " + std::to_string(limits.max_jobs) + " per experiment");
  // The run table as a sweep resolves it: the per-job parameters at their
  // defaults (each job sets its own), budget mode.
  for (const std::string& name : kNotShared)
    if (const Spec* s = run_parameters().find(name); s && s->default_value && !r.values.has(name))
      r.values.set(name, *s->default_value);
  r.values.set("mode", std::string("budget"));
  r.values.erase("restarts");
  r.values.set("seed", static_cast<std::int64_t>(r.seed));
  return r;
}

std::vector<SweepJob> experiment_jobs(const ExperimentRequest& r) {
  SweepSpec spec;
  spec.planners = r.planners;
  spec.lengths = r.lengths;
  spec.restarts = r.restarts;
  return sweep_jobs(spec, r.map_ids.size());
}

}  // namespace curio::server
