#include "core/model/topic_word_model.h"

#include <numeric>

namespace curio {

std::int64_t TopicWordModel::topic_total(int k) const {
  const auto* row = counts.data() + static_cast<std::size_t>(k) * vocab_size;
  return std::accumulate(row, row + vocab_size, std::int64_t{0});
}

std::int64_t TopicWordModel::total() const { return std::accumulate(counts.begin(), counts.end(), std::int64_t{0}); }

double TopicWordModel::word_given_topic(int k, std::size_t v) const {
  return (count(k, v) + beta) / (static_cast<double>(topic_total(k)) + static_cast<double>(vocab_size) * beta);
}

}  // namespace curio
