// The ROST spatial topic model over one map's words: the counts of Eq. 2, the
// topic label of every word of the cells added so far, and the exact collapsed
// Gibbs updates that refine them. One instance belongs to one run; the map's
// words are shared read-only.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/grid/cell_grid.h"
#include "core/model/topic_model_params.h"
#include "core/model/topic_word_model.h"
#include "core/random/rng.h"
#include "core/words/cell_words.h"

namespace curio {

using TopicLabel = std::uint16_t;

class TopicModel {
 public:
  // Throws std::invalid_argument if params are invalid.
  TopicModel(std::shared_ptr<const CellWords> words, const TopicModelParams& params, std::uint64_t seed);

  // Adds a cell's words as a new observation: each word gets an initial label,
  // uniformly random or drawn from Eq. 2 given the labels so far
  // (params.initialisation), from the model's own seeded RNG. Returns false
  // (and changes nothing) if the cell was already added: the map is static.
  bool add_cell(CellId c);
  // Resamples every word of an added cell once (Eq. 2, exact −i).
  void refine_cell(CellId c);

  // --- reading the state ---
  const TopicModelParams& params() const { return params_; }
  int num_topics() const { return params_.num_topics; }
  std::size_t vocab_size() const { return words_->vocab_size(); }
  const CellWords& words() const { return *words_; }
  const Neighbourhood& neighbourhood() const { return neighbourhood_; }

  bool is_added(CellId c) const { return added_[c] != 0; }
  std::size_t num_added_cells() const { return num_added_cells_; }
  std::size_t num_added_words() const { return num_added_words_; }
  std::span<const TopicLabel> labels_of(CellId c) const;
  // Labels of all map words, indexed like CellWords; meaningful for added cells only.
  std::span<const TopicLabel> labels() const { return labels_; }

  std::int32_t topic_word_count(int k, VocabId v) const { return topic_word_[static_cast<std::size_t>(v) * stride_ + k]; }
  std::int32_t topic_count(int k) const { return topic_[k]; }
  std::int32_t cell_topic_count(CellId c, int k) const { return cell_topic_[static_cast<std::size_t>(c) * stride_ + k]; }
  // n_{G(c)}^k for k = 0..K-1.
  std::vector<std::int32_t> neighbourhood_topic_counts(CellId c) const;

  // Topic perplexity's temporary labels (Eq. 8): for each word of g a label
  // drawn from Eq. 2 given the current counts — each word's own label left
  // out if g is added — as the sampler would draw it, changing nothing.
  // `drawn` must hold words().count(g) labels.
  void draw_temporary_labels(CellId g, Rng& rng, std::span<TopicLabel> drawn) const;

  // Total number of single-word Gibbs updates performed (adds and refinements).
  std::uint64_t token_updates() const { return token_updates_; }
  Rng& rng() { return rng_; }

  // Φ as exported counts.
  TopicWordModel topic_word_model() const;

  // Recomputes every count from the labels and throws std::logic_error on the
  // first mismatch. For tests and for checking imported or restored state.
  void check_invariants() const;

  // Bytes this model holds per map word (labels) and in total (labels + counts).
  std::size_t memory_bytes() const;

 private:
  void resample(CellId c, bool initial);
  // n_{G(c)}^k over the padded stride, into out (stride entries).
  void sum_neighbourhood(CellId c, std::int32_t* out) const;
  // A Gibbs kernel job (gibbs::CellJob or DrawJob) with c's words and the priors.
  template <typename Job>
  Job kernel_job(CellId c) const;
  void label_uniformly(CellId c);

  std::shared_ptr<const CellWords> words_;
  TopicModelParams params_;
  Neighbourhood neighbourhood_;
  int stride_;  // K padded for the vector kernel
  float alpha_f_, beta_f_, vocab_beta_f_;

  std::vector<std::int32_t> topic_word_;  // V × stride, word-major
  std::vector<std::int32_t> topic_;       // stride
  std::vector<std::int32_t> cell_topic_;  // C × stride
  std::vector<TopicLabel> labels_;        // one per map word
  std::vector<std::uint8_t> added_;       // per cell
  std::size_t num_added_cells_ = 0, num_added_words_ = 0;
  std::uint64_t token_updates_ = 0;
  Rng rng_;
};

}  // namespace curio
