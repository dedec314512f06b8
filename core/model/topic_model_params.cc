#include "core/model/topic_model_params.h"

#include <cmath>
#include <stdexcept>

namespace curio {

std::string to_string(Initialisation initialisation) {
  return initialisation == Initialisation::kUniform ? "uniform" : "sequential";
}

Initialisation parse_initialisation(const std::string& text) {
  if (text == "uniform") return Initialisation::kUniform;
  if (text == "sequential") return Initialisation::kSequential;
  throw std::invalid_argument("unknown initialisation '" + text + "': use 'uniform' or 'sequential'");
}

void TopicModelParams::validate() const {
  if (num_topics < 1 || num_topics > kMaxTopics)
    throw std::invalid_argument("K (number of topics) must be in [1, " + std::to_string(kMaxTopics) + "], got " +
                                std::to_string(num_topics));
  // Bounded above so every count plus its prior stays exact enough in float.
  if (!(alpha > 0 && alpha <= kMaxPrior))
    throw std::invalid_argument("alpha must be in (0, " + std::to_string(static_cast<int>(kMaxPrior)) + "], got " +
                                std::to_string(alpha));
  if (!(beta > 0 && beta <= kMaxPrior))
    throw std::invalid_argument("beta must be in (0, " + std::to_string(static_cast<int>(kMaxPrior)) + "], got " +
                                std::to_string(beta));
  if (delta < 0 || delta > 64)
    throw std::invalid_argument("delta (neighbourhood depth) must be in [0, 64], got " + std::to_string(delta));
}

}  // namespace curio
