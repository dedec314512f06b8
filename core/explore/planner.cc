#include "core/explore/planner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "core/model/candidate_surprise.h"
#include "core/model/perplexity.h"

namespace curio {
namespace {

params::Spec number_spec(std::string name, double def, double min, double max, std::string help);

params::Spec min_d2_spec() {
  params::Spec s = number_spec("min_d2", 0.25, 1e-6, 100.0,
                               "floor on the squared distance to a visited cell, so a visited candidate is repelled finitely");
  s.unit = "cells²";
  return s;
}

params::Table planner_table(const std::string& name, std::vector<params::Spec> specs) {
  return params::Table("planner '" + name + "'", std::move(specs));
}

params::Spec number_spec(std::string name, double def, double min, double max, std::string help) {
  params::Spec s;
  s.name = std::move(name);
  s.type = params::Type::kNumber;
  s.default_value = def;
  s.min = min;
  s.max = max;
  s.help = std::move(help);
  return s;
}

params::Spec gamma_spec() {
  return number_spec("gamma", 2.0, 0.0, 16.0,
                     "exponent on the word surprise: 0 ignores the model, larger follows surprise more sharply");
}
params::Spec momentum_spec() {
  return number_spec("momentum", 3.0, 0.0, 20.0,
                     "weight exp(momentum * cos(turn)): 0 has no preferred heading, larger goes straighter");
}

class RandomWalk : public Planner {
 public:
  std::string name() const override { return "random-walk"; }
  std::vector<CandidateScore> score(const PlanningContext&, const std::vector<CellId>& candidates, Rng&) override {
    std::vector<CandidateScore> out;
    for (CellId g : candidates) out.push_back({g, 1.0, 0.0, 0.0});
    return out;
  }
};

// weight = f(g) / U(g), f = 1 for stochastic coverage or a perplexity.
class RepulsedPlanner : public Planner {
 public:
  enum class Curiosity { kNone, kWord, kTopic };
  RepulsedPlanner(Curiosity c, double min_d2) : curiosity_(c), min_d2_(min_d2) {}
  std::string name() const override {
    switch (curiosity_) {
      case Curiosity::kNone: return "stochastic-coverage";
      case Curiosity::kWord: return "word-perplexity";
      case Curiosity::kTopic: return "topic-perplexity";
    }
    return "?";
  }
  std::vector<CandidateScore> score(const PlanningContext& ctx, const std::vector<CellId>& candidates,
                                    Rng& rng) override {
    std::vector<CandidateScore> out;
    const std::vector<double> path_topics =
        curiosity_ == Curiosity::kNone ? std::vector<double>{} : path_topic_distribution(*ctx.model);
    for (CellId g : candidates) {
      CandidateScore s{g, 0, 0, repulsive_potential(*ctx.grid, *ctx.visits, *ctx.visited, g, min_d2_)};
      double f = 1.0;
      if (curiosity_ == Curiosity::kWord) f = s.perplexity = word_perplexity(*ctx.model, g, path_topics);
      if (curiosity_ == Curiosity::kTopic) f = s.perplexity = topic_perplexity(*ctx.model, g, path_topics, rng);
      // Before the first visit U is 0 everywhere: no repulsion yet.
      s.weight = s.repulsion > 0 ? f / s.repulsion : f;
      out.push_back(s);
    }
    return out;
  }

 private:
  Curiosity curiosity_;
  double min_d2_;
};

// weight = S(g)^gamma · exp(momentum · cos θ) / U(g): S is g's word surprise
// (core/model/candidate_surprise.h) — Eq. 7's word perplexity of g with the
// complexity of g's own words divided out, exp(KL(p̂_g || q_P)) — and θ the turn
// from the robot's last move to the move into g. Eq. 8 reads g through
// neighbourhood counts that hold the robot's own cell, so its labels follow the
// path (measured: 99.6% of them take the robot's topic); Eq. 7 is drawn to
// complex words rather than new ones. Momentum keeps the robot heading on where
// nothing surprises, so a short path spans the map instead of circling its start.
class WordSurprise : public Planner {
 public:
  WordSurprise(double min_d2, double gamma, double momentum) : min_d2_(min_d2), gamma_(gamma), momentum_(momentum) {}
  std::string name() const override { return "word-surprise"; }
  std::vector<CandidateScore> score(const PlanningContext& ctx, const std::vector<CellId>& candidates,
                                    Rng&) override {
    const std::vector<double> path_topics = gamma_ > 0 ? path_topic_distribution(*ctx.model) : std::vector<double>{};
    const CellCoord at = ctx.grid->coord(ctx.current);
    // The heading is the last move, p_{T-1} → p_T; none before the first move.
    const bool has_heading = ctx.path && ctx.path->size() >= 2 && (*ctx.path)[ctx.path->size() - 2] != ctx.current;
    const CellCoord from = has_heading ? ctx.grid->coord((*ctx.path)[ctx.path->size() - 2]) : at;
    std::vector<CandidateScore> out;
    for (CellId g : candidates) {
      CandidateScore s{g, 0, 0, repulsive_potential(*ctx.grid, *ctx.visits, *ctx.visited, g, min_d2_)};
      s.perplexity = gamma_ > 0 ? word_surprise(*ctx.model, g, path_topics) : 1.0;
      double turn = 0;  // cos θ between the last move and the move into g
      if (has_heading) {
        const CellCoord to = ctx.grid->coord(g);
        const double hx = at.col - from.col, hy = at.row - from.row, mx = to.col - at.col, my = to.row - at.row;
        turn = (hx * mx + hy * my) / (std::hypot(hx, hy) * std::hypot(mx, my));
      }
      const double f = std::pow(s.perplexity, gamma_) * std::exp(momentum_ * turn);
      s.weight = s.repulsion > 0 ? f / s.repulsion : f;
      out.push_back(s);
    }
    return out;
  }

 private:
  double min_d2_, gamma_, momentum_;
};

// Boustrophedon baseline: sweep the start row to one edge, step down a row,
// sweep back, and so on; at the bottom (or top) edge turn around vertically.
class Lawnmower : public Planner {
 public:
  std::string name() const override { return "lawnmower"; }
  std::vector<CandidateScore> score(const PlanningContext& ctx, const std::vector<CellId>& candidates,
                                    Rng&) override {
    const CellId next = choose(ctx, candidates);
    std::vector<CandidateScore> out;
    for (CellId g : candidates) out.push_back({g, g == next ? 1.0 : 0.0, 0.0, 0.0});
    return out;
  }
  bool chooses_directly() const override { return true; }

 private:
  CellId choose(const PlanningContext& ctx, const std::vector<CellId>&) {
    const CellGrid& grid = *ctx.grid;
    const CellCoord at = grid.coord(ctx.current);
    if (ctx.step == 0) {
      horizontal_ = at.col + 1 < grid.cols() ? 1 : -1;
      vertical_ = at.row + 1 < grid.rows() ? 1 : -1;
    }
    const CellCoord along{at.col + horizontal_, at.row};
    if (grid.contains(along)) return grid.id(along);
    // End of a row: step to the next row and sweep back.
    horizontal_ = -horizontal_;
    if (!grid.contains({at.col, at.row + vertical_})) vertical_ = -vertical_;
    const CellCoord down{at.col, at.row + vertical_};
    if (grid.contains(down)) return grid.id(down);
    const CellCoord back{at.col + horizontal_, at.row};  // a single-row map
    return grid.contains(back) ? grid.id(back) : ctx.current;
  }

  int horizontal_ = 1, vertical_ = 1;
};

}  // namespace

double repulsive_potential(const CellGrid& grid, const std::vector<std::uint32_t>& visits,
                           const std::vector<CellId>& visited, CellId g, double min_d2) {
  const CellCoord at = grid.coord(g);
  double u = 0;
  for (CellId c : visited) {
    const CellCoord v = grid.coord(c);
    const double dx = at.col - v.col, dy = at.row - v.row;
    u += visits[c] / std::max(dx * dx + dy * dy, min_d2);
  }
  return u;
}

const std::vector<PlannerInfo>& planner_catalogue() {
  static const std::vector<PlannerInfo> catalogue = {
      {"random-walk", "each neighbour equally likely", planner_table("random-walk", {})},
      {"stochastic-coverage", "weight 1/U(g): repelled by visited cells",
       planner_table("stochastic-coverage", {min_d2_spec()})},
      {"word-perplexity", "weight WordPerplexity(g)/U(g) (Eq. 7)", planner_table("word-perplexity", {min_d2_spec()})},
      {"topic-perplexity", "weight TopicPerplexity(g)/U(g) (Eq. 8): curiosity",
       planner_table("topic-perplexity", {min_d2_spec()})},
      {"lawnmower", "boustrophedon sweep of rows (a deterministic baseline)", planner_table("lawnmower", {})},
      {"word-surprise",
       "weight WordSurprise(g)^gamma * exp(momentum * cos(turn)) / U(g): drawn to cells whose words the model "
       "predicts worst for their complexity, heading on where nothing surprises",
       planner_table("word-surprise", {min_d2_spec(), gamma_spec(), momentum_spec()})},
  };
  return catalogue;
}

const PlannerInfo& planner_info(const std::string& name) {
  const auto& catalogue = planner_catalogue();
  const auto info = std::find_if(catalogue.begin(), catalogue.end(), [&](const PlannerInfo& p) { return p.name == name; });
  if (info != catalogue.end()) return *info;
  std::vector<std::string> names;
  for (const auto& p : catalogue) names.push_back(p.name);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  const auto near = params::closest_name(name, names);
  throw params::ParamError("planner", "unknown planner '" + name + "'" + (near ? " (did you mean '" + *near + "'?)" : "") +
                                          ": choose one of " + list);
}

PlannerParams validate_planner_params(const std::string& planner, const PlannerParams& given) {
  params::RawValue raw;
  raw.kind = params::RawValue::Kind::kObject;
  for (const auto& [key, value] : given) {
    params::RawValue v;
    v.kind = params::RawValue::Kind::kNumber;
    v.number = value;
    v.shown = params::value_text(value);
    raw.members.push_back({key, v});
  }
  PlannerParams out;
  const params::Values checked = planner_info(planner).params.resolve(raw);
  for (const auto& [key, value] : checked.all()) out[key] = std::get<double>(value);
  return out;
}

std::unique_ptr<Planner> make_planner(const std::string& name, const PlannerParams& given) {
  const PlannerParams p = validate_planner_params(name, given);
  using C = RepulsedPlanner::Curiosity;
  if (name == "random-walk") return std::make_unique<RandomWalk>();
  if (name == "stochastic-coverage") return std::make_unique<RepulsedPlanner>(C::kNone, p.at("min_d2"));
  if (name == "word-perplexity") return std::make_unique<RepulsedPlanner>(C::kWord, p.at("min_d2"));
  if (name == "topic-perplexity") return std::make_unique<RepulsedPlanner>(C::kTopic, p.at("min_d2"));
  if (name == "word-surprise")
    return std::make_unique<WordSurprise>(p.at("min_d2"), p.at("gamma"), p.at("momentum"));
  return std::make_unique<Lawnmower>();
}

PlannerChoice parse_planner_choice(const std::string& text) {
  PlannerChoice choice;
  std::size_t at = text.find(':');
  choice.name = text.substr(0, at);
  while (at != std::string::npos) {
    const std::size_t next = text.find(':', at + 1);
    const std::string item = text.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1);
    const std::size_t eq = item.find('=');
    char* end = nullptr;
    const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (eq == std::string::npos || eq == 0 || value.empty() || *end != '\0')
      throw std::invalid_argument("planner '" + text + "': expected name:key=value[:key=value...], got '" + item + "'");
    choice.params[item.substr(0, eq)] = v;
    at = next;
  }
  validate_planner_params(choice.name, choice.params);
  return choice;
}

}  // namespace curio
