// Surprise signals for a candidate cell g that read g's own words, beside the
// paper's Eq. 8 (core/model/perplexity.h). Eq. 8 draws g's temporary labels
// with g's neighbourhood counts, and those hold the cell the robot stands on —
// usually the only added cell in G(g) — so the labels follow the path's own
// topic whatever g's words say. Here g's topic mix is inferred from its words
// alone ("folding g in" with Φ fixed), which nothing of the path biases.
#pragma once

#include <vector>

#include "core/model/topic_model.h"
#include "core/random/rng.h"

namespace curio {

struct FoldedInCell {
  std::vector<TopicLabel> labels;  // a sample of g's word labels given its own words and Φ
  std::vector<double> mix;         // θ_g = (n_g^k + alpha) / (W + K·alpha) of those labels
};

// Collapsed Gibbs on g's words alone with n_k^v frozen at the model's counts
// (g's own labels left out if g is already in the model): an initial pass and
// `sweeps` more. Nothing is added to the model. A cell without words gets an
// empty label list and the uniform mix.
FoldedInCell fold_in_cell(const TopicModel& model, CellId g, int sweeps, Rng& rng);

// Topic perplexity (Eq. 8's form) of the folded-in labels:
// exp(−(1/W) Σ_i log P(z_i | P)). 1 for a cell without words.
double folded_topic_perplexity(const TopicModel& model, CellId g, const std::vector<double>& path_topics,
                               int sweeps, Rng& rng);

// How much better g's words are explained by g's own topic mix than by the
// path's: WordPerplexity(g | P(k|P)) / WordPerplexity(g | θ_g), with θ_g from
// fold_in_cell. A cell of a terrain the path already holds in proportion
// scores ≈ 1; one whose topics the path rarely used scores high. Unlike Eq. 7
// alone, the intrinsic complexity of g's words divides out. 1 for no words.
double mix_surprise(const TopicModel& model, CellId g, const std::vector<double>& path_topics, int sweeps,
                    Rng& rng);

// How far g's word distribution is from what the path's model predicts, with
// the complexity of g's words divided out: exp(KL(p̂_g || q_P)) =
// WordPerplexity(g) / exp(H(p̂_g)), where p̂_g is the histogram of g's words,
// H its entropy and q_P(v) = Σ_k p(v|k) P(k|P) (Eq. 7's predictive). A cell of
// terrain the model knows scores low however varied its words; one whose words
// the model has rarely seen scores high. 1 for a cell without words.
double word_surprise(const TopicModel& model, CellId g, const std::vector<double>& path_topics);

// For diagnosis: the share of Eq. 8's temporary labels of g that equal topic k.
double temporary_label_share(const TopicModel& model, CellId g, int k, Rng& rng);

}  // namespace curio
