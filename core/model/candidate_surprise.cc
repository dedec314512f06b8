#include "core/model/candidate_surprise.h"

#include <algorithm>
#include <cmath>

#include "core/model/perplexity.h"

namespace curio {
namespace {

int draw(const std::vector<double>& p, double total, Rng& rng) {
  double u = rng.uniform() * total;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (u < p[k]) return static_cast<int>(k);
    u -= p[k];
  }
  return static_cast<int>(p.size()) - 1;
}

// Σ_i log Σ_k p(w_i|k) mix_k over g's words.
double log_likelihood(const std::vector<double>& phi, std::size_t words, int K, const std::vector<double>& mix) {
  double sum = 0;
  for (std::size_t i = 0; i < words; ++i) {
    double p = 0;
    for (int k = 0; k < K; ++k) p += phi[i * K + k] * mix[k];
    sum += std::log(p);
  }
  return sum;
}

// p(w_i | k) of g's words, W × K.
std::vector<double> phi_of_cell(const TopicModel& model, CellId g) {
  const int K = model.num_topics();
  const auto vocab = model.words().vocab_of(g);
  const auto labels = model.labels_of(g);
  const bool counted = model.is_added(g);
  std::vector<double> phi(vocab.size() * K);
  for (std::size_t i = 0; i < vocab.size(); ++i) word_given_topic(model, vocab[i], counted ? labels[i] : -1, &phi[i * K]);
  return phi;
}

FoldedInCell fold_in(const TopicModel& model, const std::vector<double>& phi, std::size_t words, int sweeps, Rng& rng) {
  const int K = model.num_topics();
  const double alpha = model.params().alpha;
  FoldedInCell out;
  out.labels.assign(words, 0);
  std::vector<double> counts(K, 0.0), p(K);
  for (int pass = 0; pass <= sweeps; ++pass)
    for (std::size_t i = 0; i < words; ++i) {
      if (pass > 0) counts[out.labels[i]] -= 1;
      double total = 0;
      for (int k = 0; k < K; ++k) total += (p[k] = phi[i * K + k] * (counts[k] + alpha));
      const int z = draw(p, total, rng);
      out.labels[i] = static_cast<TopicLabel>(z);
      counts[z] += 1;
    }
  out.mix.resize(K);
  for (int k = 0; k < K; ++k) out.mix[k] = (counts[k] + alpha) / (static_cast<double>(words) + K * alpha);
  return out;
}

}  // namespace

FoldedInCell fold_in_cell(const TopicModel& model, CellId g, int sweeps, Rng& rng) {
  const std::size_t words = model.words().count(g);
  if (words == 0) return {{}, std::vector<double>(model.num_topics(), 1.0 / model.num_topics())};
  return fold_in(model, phi_of_cell(model, g), words, sweeps, rng);
}

double folded_topic_perplexity(const TopicModel& model, CellId g, const std::vector<double>& path_topics, int sweeps,
                               Rng& rng) {
  const FoldedInCell f = fold_in_cell(model, g, sweeps, rng);
  if (f.labels.empty()) return 1.0;
  double log_sum = 0;
  for (TopicLabel z : f.labels) log_sum += std::log(path_topics[z]);
  return std::exp(-log_sum / static_cast<double>(f.labels.size()));
}

double mix_surprise(const TopicModel& model, CellId g, const std::vector<double>& path_topics, int sweeps, Rng& rng) {
  const std::size_t words = model.words().count(g);
  if (words == 0) return 1.0;
  const std::vector<double> phi = phi_of_cell(model, g);
  const FoldedInCell f = fold_in(model, phi, words, sweeps, rng);
  const int K = model.num_topics();
  const double own = log_likelihood(phi, words, K, f.mix), path = log_likelihood(phi, words, K, path_topics);
  return std::exp((own - path) / static_cast<double>(words));
}

double word_surprise(const TopicModel& model, CellId g, const std::vector<double>& path_topics) {
  const auto vocab = model.words().vocab_of(g);
  if (vocab.empty()) return 1.0;
  std::vector<VocabId> sorted(vocab.begin(), vocab.end());
  std::sort(sorted.begin(), sorted.end());
  const double n = static_cast<double>(sorted.size());
  double entropy = 0;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const double share = static_cast<double>(j - i) / n;
    entropy -= share * std::log(share);
    i = j;
  }
  return word_perplexity(model, g, path_topics) / std::exp(entropy);
}

double temporary_label_share(const TopicModel& model, CellId g, int topic, Rng& rng) {
  const std::vector<TopicLabel> z = temporary_labels(model, g, rng);
  if (z.empty()) return 0.0;
  return static_cast<double>(std::count(z.begin(), z.end(), topic)) / static_cast<double>(z.size());
}

}  // namespace curio
