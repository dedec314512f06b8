#include "core/model/topic_model_params.h"

#include <cmath>
#include <stdexcept>

namespace curio {

void TopicModelParams::validate() const {
  if (num_topics < 1 || num_topics > kMaxTopics)
    throw std::invalid_argument("K (number of topics) must be in [1, " + std::to_string(kMaxTopics) + "], got " +
                                std::to_string(num_topics));
  if (!(alpha > 0) || !std::isfinite(alpha))
    throw std::invalid_argument("alpha must be a positive finite number, got " + std::to_string(alpha));
  if (!(beta > 0) || !std::isfinite(beta))
    throw std::invalid_argument("beta must be a positive finite number, got " + std::to_string(beta));
  if (delta < 0 || delta > 64)
    throw std::invalid_argument("delta (neighbourhood depth) must be in [0, 64], got " + std::to_string(delta));
}

}  // namespace curio
