// The global part of a learned model: Φ as K×V counts n_k^v plus the
// hyper-parameters needed to turn them into p(v|k). This is what a run exports,
// what the map labelling (Z_p) consumes, and what the model file stores.
#pragma once

#include <cstdint>
#include <vector>

namespace curio {

struct TopicWordModel {
  int num_topics = 0;              // K
  std::size_t vocab_size = 0;      // V
  double alpha = 0, beta = 0;
  std::vector<std::int32_t> counts;  // K × V, topic-major: counts[k * V + v] = n_k^v

  std::int32_t count(int k, std::size_t v) const { return counts[static_cast<std::size_t>(k) * vocab_size + v]; }
  std::int64_t topic_total(int k) const;
  std::int64_t total() const;
  // p(v|k) = (n_k^v + beta) / (n_k + V·beta)
  double word_given_topic(int k, std::size_t v) const;

  bool operator==(const TopicWordModel&) const = default;
};

}  // namespace curio
