// How surprising a cell's words are to the current model (paper §IV,
// ALGORITHM.md §5) — what the curious planners steer by — and the map-wide
// word perplexity used to follow convergence.
#pragma once

#include <span>
#include <vector>

#include "core/model/topic_model.h"
#include "core/random/rng.h"

namespace curio {

// P(k | P) = (n_P^k + alpha) / (n_P + K·alpha) over the words of the path (the
// words added to the model so far).
std::vector<double> path_topic_distribution(const TopicModel& model);

// Eq. 7: exp(−(1/W) Σ_i log Σ_k P(w_i | k) P(k | P)) over the W words of g.
// A cell without words has perplexity 1.
double word_perplexity(const TopicModel& model, CellId g);
double word_perplexity(const TopicModel& model, CellId g, const std::vector<double>& path_topics);
// log Σ_k P(v | k) P(k | P) for every word type v, as the line above computes it
// for each word: one table per model state, after which a cell's word
// perplexity costs a lookup a word (the path's word perplexity covers every
// visited word at every step).
std::vector<double> log_word_given_path(const TopicModel& model, const std::vector<double>& path_topics);
// Eq. 7 from that table: the same number as from path_topics, bit for bit.
double word_perplexity_from_table(const TopicModel& model, CellId g, std::span<const double> log_word_given_path);

// Eq. 8: each word of g gets a temporary label drawn from Eq. 2 with g's
// neighbourhood counts — nothing is added to the model; if g is already in the
// model each word's own label is left out — then exp(−(1/W) Σ_i log P(z_i | P)).
double topic_perplexity(const TopicModel& model, CellId g, Rng& rng);
// Eq. 8's temporary labels of g's words, as topic_perplexity draws them.
std::vector<TopicLabel> temporary_labels(const TopicModel& model, CellId g, Rng& rng);
// p(v | k) for k = 0..K−1 into out, with the exact −1 of the word's own label
// `own` (−1 for a word not in the model).
void word_given_topic(const TopicModel& model, VocabId v, int own, double* out);
double topic_perplexity(const TopicModel& model, CellId g, const std::vector<double>& path_topics, Rng& rng);

// Word perplexity of every added word given its own neighbourhood's topic mix,
// (n_{G(c)}^k + alpha)/(n_{G(c)} + K·alpha): how well the model explains the data.
double model_word_perplexity(const TopicModel& model);

}  // namespace curio
