#include "core/explore/exploration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/model/perplexity.h"

namespace curio {
namespace {

// Independent, reproducible streams for the model, refinement and the planner.
std::uint64_t stream(std::uint64_t seed, std::uint64_t which) { return Rng(seed ^ (which * 0x9e3779b97f4a7c15ULL))(); }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Word perplexity (Eq. 7) over all words of the distinct cells on the path.
double path_perplexity(const TopicModel& model, const std::vector<double>& path_topics,
                       const std::vector<CellId>& visited) {
  const std::vector<double> log_p = log_word_given_path(model, path_topics);
  double log_sum = 0;
  std::size_t n = 0;
  for (CellId c : visited) {
    const std::size_t w = model.words().count(c);
    if (w == 0) continue;
    log_sum += std::log(word_perplexity_from_table(model, c, log_p)) * static_cast<double>(w);
    n += w;
  }
  return n == 0 ? 1.0 : std::exp(log_sum / static_cast<double>(n));
}

}  // namespace

std::string to_string(StepMode mode) { return mode == StepMode::kBudget ? "budget" : "wall-clock"; }

StepMode parse_step_mode(const std::string& text) {
  if (text == "budget") return StepMode::kBudget;
  if (text == "wall-clock") return StepMode::kWallClock;
  throw std::invalid_argument("unknown step mode '" + text + "': use 'budget' or 'wall-clock'");
}

void ExplorationParams::validate(const CellGrid& grid) const {
  validate_planner_params(planner, planner_params);
  model.validate();
  if (!(tau >= 0 && tau <= 1)) throw std::invalid_argument("tau must be in [0, 1], got " + std::to_string(tau));
  if (steps < 1 || steps > 1'000'000) throw std::invalid_argument("steps must be in [1, 1000000], got " + std::to_string(steps));
  if (mode == StepMode::kBudget && (budget < 1 || budget > 1'000'000'000))
    throw std::invalid_argument("budget must be in [1, 1e9] token updates per step");
  if (mode == StepMode::kWallClock && (period.count() < 1 || period.count() > 600'000))
    throw std::invalid_argument("period must be in [1, 600000] ms");
  if (start && *start >= grid.num_cells())
    throw std::invalid_argument("start cell " + std::to_string(*start) + " is outside the map's " +
                                std::to_string(grid.num_cells()) + " cells");
}

Exploration::Exploration(std::shared_ptr<const CellWords> words, const ExplorationParams& params)
    : words_(std::move(words)),
      params_((params.validate(words_->grid()), params)),
      model_(words_, params.model, stream(params.seed, 1)),
      refiner_(model_, params.tau, stream(params.seed, 2)),
      planner_(make_planner(params.planner, params.planner_params)),
      planner_rng_(stream(params.seed, 3)),
      visits_(words_->num_cells(), 0) {
  current_ = params_.start ? *params_.start : static_cast<CellId>(Rng(stream(params.seed, 4)).below(words_->num_cells()));
  records_.reserve(params_.steps);
}

void Exploration::set_period(std::chrono::milliseconds period) {
  if (period.count() < 1 || period.count() > 600'000) throw std::invalid_argument("period must be in [1, 600000] ms");
  params_.period = period;
}

const StepRecord& Exploration::step() {
  if (finished()) throw std::logic_error("the exploration has finished its " + std::to_string(params_.steps) + " steps");
  StepRecord r;
  r.step = records_.size();
  r.cell = current_;
  r.revisit = model_.is_added(current_);

  const auto t0 = std::chrono::steady_clock::now();
  refiner_.observe(current_);
  if (visits_[current_]++ == 0) visited_.push_back(current_);
  const StopCondition stop = params_.mode == StepMode::kBudget ? StopCondition::after_tokens(params_.budget)
                                                               : StopCondition::at(t0 + params_.period);
  r.refinement_tokens = refiner_.refine(stop).token_updates;
  r.refine_seconds = seconds_since(t0);
  const auto labels = model_.labels_of(current_);
  r.words = labels.size();
  r.labels.assign(labels.begin(), labels.end());

  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<CellId> candidates = words_->grid().four_neighbours(current_);
  PlanningContext ctx{&model_, &words_->grid(), &visits_, &visited_, current_, r.step, &refiner_.path()};
  r.candidates = candidates.empty() ? std::vector<CandidateScore>{} : planner_->score(ctx, candidates, planner_rng_);
  if (r.candidates.empty()) {
    r.next = current_;  // a one-cell map: nowhere to go
  } else if (planner_->chooses_directly()) {
    // Its choice is the candidate it gave all the weight.
    r.next = std::max_element(r.candidates.begin(), r.candidates.end(), [](const auto& a, const auto& b) {
               return a.weight < b.weight;
             })->cell;
  } else {
    double total = 0;
    for (const auto& c : r.candidates) total += c.weight;
    double u = planner_rng_.uniform() * total;
    r.next = r.candidates.back().cell;
    for (const auto& c : r.candidates) {
      if (u < c.weight) {
        r.next = c.cell;
        break;
      }
      u -= c.weight;
    }
  }
  r.plan_seconds = seconds_since(t1);
  r.topic_weights = path_topic_distribution(model_);
  r.path_word_perplexity = path_perplexity(model_, r.topic_weights, visited_);
  current_ = r.next;
  if (!records_.empty()) {
    StepRecord& earlier = records_.back();
    std::vector<TopicLabel>().swap(earlier.labels);
    std::vector<double>().swap(earlier.topic_weights);
  }
  records_.push_back(std::move(r));
  return records_.back();
}

void Exploration::run() {
  while (!finished()) step();
}

}  // namespace curio
