#include "core/model/perplexity.h"

#include <cmath>

namespace curio {

void word_given_topic(const TopicModel& model, VocabId v, int own, double* out) {
  const int K = model.num_topics();
  const double beta = model.params().beta;
  const double vocab_beta = static_cast<double>(model.vocab_size()) * beta;
  for (int k = 0; k < K; ++k) {
    const int minus = k == own ? 1 : 0;
    out[k] = (model.topic_word_count(k, v) - minus + beta) / (model.topic_count(k) - minus + vocab_beta);
  }
}

std::vector<double> path_topic_distribution(const TopicModel& model) {
  const int K = model.num_topics();
  const double alpha = model.params().alpha;
  const double denominator = static_cast<double>(model.num_added_words()) + K * alpha;
  std::vector<double> p(K);
  for (int k = 0; k < K; ++k) p[k] = (model.topic_count(k) + alpha) / denominator;
  return p;
}

double word_perplexity(const TopicModel& model, CellId g) {
  return word_perplexity(model, g, path_topic_distribution(model));
}

namespace {

// log P(v | P) of Eq. 7 for one word type; pv: room for K values.
double log_word_given_path_of(const TopicModel& model, VocabId v, const std::vector<double>& path_topics, double* pv) {
  word_given_topic(model, v, -1, pv);
  double p = 0;
  for (int k = 0; k < model.num_topics(); ++k) p += pv[k] * path_topics[k];
  return std::log(p);
}

template <typename LogOfWord>
double perplexity_of_words(std::span<const VocabId> vocab, LogOfWord log_of) {
  if (vocab.empty()) return 1.0;
  double log_sum = 0;
  for (VocabId v : vocab) log_sum += log_of(v);
  return std::exp(-log_sum / static_cast<double>(vocab.size()));
}

}  // namespace

double word_perplexity(const TopicModel& model, CellId g, const std::vector<double>& path_topics) {
  std::vector<double> pv(model.num_topics());
  return perplexity_of_words(model.words().vocab_of(g),
                             [&](VocabId v) { return log_word_given_path_of(model, v, path_topics, pv.data()); });
}

std::vector<double> log_word_given_path(const TopicModel& model, const std::vector<double>& path_topics) {
  std::vector<double> pv(model.num_topics()), table(model.vocab_size());
  for (VocabId v = 0; v < table.size(); ++v) table[v] = log_word_given_path_of(model, v, path_topics, pv.data());
  return table;
}

double word_perplexity_from_table(const TopicModel& model, CellId g, std::span<const double> log_word_given_path) {
  return perplexity_of_words(model.words().vocab_of(g), [&](VocabId v) { return log_word_given_path[v]; });
}

double topic_perplexity(const TopicModel& model, CellId g, Rng& rng) {
  return topic_perplexity(model, g, path_topic_distribution(model), rng);
}

std::vector<TopicLabel> temporary_labels(const TopicModel& model, CellId g, Rng& rng) {
  // Drawn by the sampler's own kernel (float Eq. 2 with the −1 of each word's
  // own label, the process's instruction set), so they are the same on every CPU.
  std::vector<TopicLabel> z(model.words().count(g));
  model.draw_temporary_labels(g, rng, z);
  return z;
}

double topic_perplexity(const TopicModel& model, CellId g, const std::vector<double>& path_topics, Rng& rng) {
  const std::vector<TopicLabel> z = temporary_labels(model, g, rng);
  if (z.empty()) return 1.0;
  double log_sum = 0;
  for (TopicLabel k : z) log_sum += std::log(path_topics[k]);
  return std::exp(-log_sum / static_cast<double>(z.size()));
}

double model_word_perplexity(const TopicModel& model) {
  const int K = model.num_topics();
  const double alpha = model.params().alpha;
  const double beta = model.params().beta;
  const double vocab_beta = static_cast<double>(model.vocab_size()) * beta;
  const CellWords& words = model.words();
  // The normalisers 1/(n_k + V·beta) once, instead of per word.
  std::vector<double> inv_topic(K);
  for (int k = 0; k < K; ++k) inv_topic[k] = 1.0 / (model.topic_count(k) + vocab_beta);
  double log_sum = 0;
  std::size_t n = 0;
  std::vector<double> theta(K);
  for (CellId c = 0; c < words.num_cells(); ++c) {
    if (!model.is_added(c) || words.count(c) == 0) continue;
    const auto nbr = model.neighbourhood_topic_counts(c);
    double total = 0;
    for (int k = 0; k < K; ++k) total += nbr[k];
    for (int k = 0; k < K; ++k) theta[k] = (nbr[k] + alpha) / (total + K * alpha) * inv_topic[k];
    for (VocabId v : words.vocab_of(c)) {
      double p = 0;
      for (int k = 0; k < K; ++k) p += (model.topic_word_count(k, v) + beta) * theta[k];
      log_sum += std::log(p);
      ++n;
    }
  }
  return n == 0 ? 1.0 : std::exp(-log_sum / static_cast<double>(n));
}

}  // namespace curio
