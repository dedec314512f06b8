// A sampler of the paper's generative process (Fig. 2, §III-B): a spatial map
// of terrain topics drawn from the neighbourhood Dirichlet prior, topic word
// distributions φ_k ~ Dir(beta), and words drawn from them, with the true
// label of every word. Tests and benchmarks learn from these worlds because
// the right answer is known.
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid/cell_grid.h"
#include "core/model/topic_model.h"
#include "core/words/cell_words.h"

namespace curio {

struct WorldParams {
  int cols = 64, rows = 64;   // cells
  int cell_px = 16;           // pixels per cell side, for word positions and images
  int num_topics = 8;         // K of the generating process
  double alpha = 0.01;        // spatial Dirichlet concentration: smaller → fewer topics per area
  int delta = 1;              // neighbourhood depth: larger → more mixing across borders
  NeighbourhoodShape shape = NeighbourhoodShape::kCross;
  double beta = 0.01;         // topic-word concentration: smaller → more distinct topics
  std::size_t vocab_size = 1000;
  int words_per_cell = 400;
  int prior_tokens = 1;       // label tokens per cell in the prior sampler
  int label_sweeps = 5;       // prior sweeps at each level of the coarse-to-fine sampler

  // Throws std::invalid_argument naming the offending field.
  void validate() const;
};

struct World {
  WorldParams params;
  CellGrid grid;
  std::vector<TopicLabel> cell_topic;         // the terrain of each cell (the topic map)
  std::vector<std::vector<double>> phi;       // K × V generating word distributions
  std::vector<std::vector<double>> theta;     // C × K topic mix each cell's words were drawn from
  std::shared_ptr<const CellWords> words;     // the observations
  std::vector<TopicLabel> word_topic;         // true topic of each word, indexed like `words`

  // Word perplexity of all words under the generating model itself (true φ and
  // each cell's true mix θ_c).
  double generating_word_perplexity() const;

  // The generating model seen through the topic model's own estimator: true φ,
  // and each cell's mix estimated from the TRUE word labels over G(c) as the
  // model does, (n_{G(c)}^k + alpha) / (n_{G(c)} + K·alpha). A learned model's
  // model_word_perplexity() should come within a few percent of this: the
  // estimator's smoothing is shared, so the gap measures only the learning.
  double oracle_word_perplexity(double alpha, int delta, NeighbourhoodShape shape) const;
};

World sample_world(const WorldParams& params, std::uint64_t seed);

}  // namespace curio
