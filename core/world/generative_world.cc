#include "core/world/generative_world.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace curio {
namespace {

std::vector<double> sample_dirichlet(std::size_t n, double concentration, Rng& rng) {
  std::gamma_distribution<double> gamma(concentration, 1.0);
  std::vector<double> x(n);
  double sum = 0;
  for (auto& v : x) sum += (v = gamma(rng));
  if (sum <= 0) {  // every draw underflowed: tiny concentration, pick one at random
    x.assign(n, 0.0);
    x[rng.below(n)] = 1.0;
    return x;
  }
  for (auto& v : x) v /= sum;
  return x;
}

std::size_t sample_discrete(const std::vector<double>& cumulative, Rng& rng) {
  const double u = rng.uniform() * cumulative.back();
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
  return std::min<std::size_t>(it - cumulative.begin(), cumulative.size() - 1);
}

}  // namespace

void WorldParams::validate() const {
  if (cols < 1 || rows < 1 || cols > 4096 || rows > 4096)
    throw std::invalid_argument("world size must be 1..4096 cells in each direction");
  if (cell_px < 1 || cell_px > 256) throw std::invalid_argument("cell_px must be in [1, 256]");
  if (num_topics < 1 || num_topics > TopicModelParams::kMaxTopics)
    throw std::invalid_argument("world K must be in [1, " + std::to_string(TopicModelParams::kMaxTopics) + "]");
  if (!(alpha > 0) || !(beta > 0)) throw std::invalid_argument("world alpha and beta must be positive");
  if (delta < 0 || delta > 64) throw std::invalid_argument("world delta must be in [0, 64]");
  if (vocab_size < 1) throw std::invalid_argument("world vocabulary must be non-empty");
  if (words_per_cell < 0 || words_per_cell > 100000) throw std::invalid_argument("words_per_cell must be in [0, 100000]");
  if (label_sweeps < 0) throw std::invalid_argument("label_sweeps must be >= 0");
}

World sample_world(const WorldParams& params, std::uint64_t seed) {
  params.validate();
  Rng rng(seed);
  World world;
  world.params = params;
  world.grid = CellGrid::from_cells(params.cols, params.rows, params.cell_px);
  const std::size_t C = world.grid.num_cells();
  const int K = params.num_topics;
  const Neighbourhood nbr(world.grid, params.delta, params.shape);

  // 1. The topic map: one terrain label per cell, Gibbs-sampled from the collapsed
  //    spatial prior P(z_c = k) ∝ n_{G(c)∖c}^k + alpha. Starting from noise, the
  //    sweeps grow regions whose size and mixing follow alpha and delta (Fig. 2).
  world.cell_topic.resize(C);
  for (auto& z : world.cell_topic) z = static_cast<TopicLabel>(rng.below(K));
  std::vector<double> cumulative(K);
  for (int sweep = 0; sweep < params.label_sweeps; ++sweep) {
    for (std::size_t step = 0; step < C; ++step) {
      const CellId c = static_cast<CellId>(rng.below(C));
      std::vector<double> weight(K, params.alpha);
      for (CellId g : nbr.of(c))
        if (g != c) weight[world.cell_topic[g]] += 1.0;
      double run = 0;
      for (int k = 0; k < K; ++k) cumulative[k] = (run += weight[k]);
      world.cell_topic[c] = static_cast<TopicLabel>(sample_discrete(cumulative, rng));
    }
  }

  // 2. Each cell's topic mix θ_{G(c)} ~ Dir(alpha + terrain counts over G(c)).
  world.theta.resize(C);
  for (CellId c = 0; c < C; ++c) {
    std::vector<double> counts(K, 0.0);
    for (CellId g : nbr.of(c)) counts[world.cell_topic[g]] += 1.0;
    std::vector<double> theta(K);
    double sum = 0;
    for (int k = 0; k < K; ++k) {
      std::gamma_distribution<double> gamma(params.alpha + counts[k], 1.0);
      sum += (theta[k] = gamma(rng));
    }
    for (auto& t : theta) t /= sum;
    world.theta[c] = std::move(theta);
  }

  // 3. Topics' word distributions φ_k ~ Dir(beta).
  world.phi.resize(K);
  std::vector<std::vector<double>> phi_cumulative(K);
  for (int k = 0; k < K; ++k) {
    world.phi[k] = sample_dirichlet(params.vocab_size, params.beta, rng);
    phi_cumulative[k].resize(params.vocab_size);
    double run = 0;
    for (std::size_t v = 0; v < params.vocab_size; ++v) phi_cumulative[k][v] = (run += world.phi[k][v]);
  }

  // 4. Words: z ~ θ_{G(c)}, w ~ φ_z, at a uniform position inside the cell.
  std::vector<Word> words;
  std::vector<TopicLabel> topics;
  words.reserve(C * params.words_per_cell);
  topics.reserve(C * params.words_per_cell);
  for (CellId c = 0; c < C; ++c) {
    const CellCoord at = world.grid.coord(c);
    double run = 0;
    for (int k = 0; k < K; ++k) cumulative[k] = (run += world.theta[c][k]);
    for (int i = 0; i < params.words_per_cell; ++i) {
      const auto z = static_cast<TopicLabel>(sample_discrete(cumulative, rng));
      const auto v = static_cast<VocabId>(sample_discrete(phi_cumulative[z], rng));
      const auto x = static_cast<std::int32_t>(at.col * params.cell_px + rng.below(params.cell_px));
      const auto y = static_cast<std::int32_t>(at.row * params.cell_px + rng.below(params.cell_px));
      words.push_back({v, x, y});
      topics.push_back(z);
    }
  }
  // Words were generated cell by cell, so CellWords keeps this order and the
  // true labels line up with its word indices.
  world.words = std::make_shared<CellWords>(world.grid, words, params.vocab_size);
  world.word_topic = std::move(topics);
  return world;
}

double World::generating_word_perplexity() const {
  double log_sum = 0;
  std::size_t n = 0;
  for (CellId c = 0; c < grid.num_cells(); ++c) {
    for (VocabId v : words->vocab_of(c)) {
      double p = 0;
      for (std::size_t k = 0; k < phi.size(); ++k) p += phi[k][v] * theta[c][k];
      log_sum += std::log(p);
      ++n;
    }
  }
  return n == 0 ? 1.0 : std::exp(-log_sum / static_cast<double>(n));
}

}  // namespace curio
