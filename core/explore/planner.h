// The robot's next-step rules (paper §IV, ALGORITHM.md §6). A planner turns
// the candidates around the robot into sampling weights; every planner
// declares its parameters with ranges in one place (as OMPL planners do) so the
// command line, the server and the UI can list and validate them.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/grid/cell_grid.h"
#include "core/params/parameter.h"
#include "core/model/topic_model.h"
#include "core/random/rng.h"

namespace curio {

using PlannerParams = std::map<std::string, double>;

// What a planner may look at when scoring: the model, the robot's visits, and
// where it stands. Visit counts are per cell; `visited` lists cells with n > 0.
struct PlanningContext {
  const TopicModel* model = nullptr;
  const CellGrid* grid = nullptr;
  const std::vector<std::uint32_t>* visits = nullptr;
  const std::vector<CellId>* visited = nullptr;
  CellId current = 0;
  std::size_t step = 0;  // 0-based index of the step being planned
  const std::vector<CellId>* path = nullptr;  // P so far, revisits included, ending at `current`; may be null
};

struct CandidateScore {
  CellId cell = 0;
  double weight = 0;
  double perplexity = 0;  // the planner's perplexity of the cell, or 0 if it uses none
  double repulsion = 0;   // U(g), or 0 if the planner uses none
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Weights for each candidate (the 4-neighbours inside the map), all finite and > 0.
  virtual std::vector<CandidateScore> score(const PlanningContext& context, const std::vector<CellId>& candidates,
                                            Rng& rng) = 0;
  // Deterministic planners (the lawnmower) give their choice all the weight and
  // the others none; the run then takes it instead of sampling.
  virtual bool chooses_directly() const { return false; }
};

// U(g) = Σ_j n_j / max(d²(g, c_j), min_d2) over visited cells, d in cell units.
double repulsive_potential(const CellGrid& grid, const std::vector<std::uint32_t>& visits,
                           const std::vector<CellId>& visited, CellId g, double min_d2);

struct PlannerInfo {
  std::string name;
  std::string description;
  params::Table params;  // every parameter is a number (planner_params is name: number)
};

// The registry: every planner, its description and parameters.
const std::vector<PlannerInfo>& planner_catalogue();
// The planner of that name; throws params::ParamError on "planner" naming the known ones.
const PlannerInfo& planner_info(const std::string& name);
// Fills defaults and checks ranges; throws params::ParamError (a std::invalid_argument)
// naming the planner, parameter and valid range (or the known planner names).
PlannerParams validate_planner_params(const std::string& planner, const PlannerParams& given);
std::unique_ptr<Planner> make_planner(const std::string& name, const PlannerParams& params);

// A planner with parameters in one word, "name" or "name:key=value:key=value"
// (e.g. "mix-surprise:momentum=0"), as sweeps list their variants. Parameters
// are checked against the catalogue; throws std::invalid_argument.
struct PlannerChoice {
  std::string name;
  PlannerParams params;  // only those given
};
PlannerChoice parse_planner_choice(const std::string& text);

}  // namespace curio
