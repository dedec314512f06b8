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
  if (prior_tokens < 1 || prior_tokens > 1024) throw std::invalid_argument("prior_tokens must be in [1, 1024]");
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

  // 1. The topic map. Each cell holds `prior_tokens` label tokens, Gibbs-sampled
  //    from the collapsed spatial prior alone, P(z = k) ∝ n_{G(c)}^k + alpha
  //    (own token excluded). Those dynamics coarsen very slowly from noise, so
  //    we run them coarse to fine: sweeps on a grid of about 8 cells across, then on
  //    grids twice as fine whose cells start from their parent's tokens. Every
  //    level follows the same prior, so alpha still sets how mixed a region is
  //    and delta how far topics bleed across borders (Fig. 2).
  const int T = params.prior_tokens;
  int levels = 0;
  while ((std::max(params.cols, params.rows) >> levels) > 8) ++levels;
  std::vector<TopicLabel> tokens;
  std::vector<std::int32_t> cell_counts;
  std::vector<double> cumulative(K), weight(K);
  int level_cols = 0, level_rows = 0;
  for (int level = levels; level >= 0; --level) {
    const int cols = (params.cols + (1 << level) - 1) >> level, rows = (params.rows + (1 << level) - 1) >> level;
    const CellGrid level_grid = CellGrid::from_cells(cols, rows, 1);
    const Neighbourhood level_nbr(level_grid, params.delta, params.shape);
    const std::size_t n = level_grid.num_cells();
    std::vector<TopicLabel> fine(n * T);
    for (CellId c = 0; c < n; ++c) {
      const CellCoord at = level_grid.coord(c);
      for (int t = 0; t < T; ++t) {
        if (tokens.empty()) {
          // The coarsest cells start pure, one random topic each, so every
          // topic has ground to grow from.
          if (t == 0) fine[c * T] = static_cast<TopicLabel>(rng.below(K));
          fine[c * T + t] = fine[c * T];
        } else {
          const CellId parent = static_cast<CellId>(std::min(at.row / 2, level_rows - 1) * level_cols +
                                                    std::min(at.col / 2, level_cols - 1));
          fine[c * T + t] = tokens[parent * T + t];
        }
      }
    }
    tokens.swap(fine);
    level_cols = cols;
    level_rows = rows;
    cell_counts.assign(n * K, 0);
    for (std::size_t i = 0; i < tokens.size(); ++i) ++cell_counts[(i / T) * K + tokens[i]];
    std::vector<CellId> order(n);
    for (CellId c = 0; c < n; ++c) order[c] = c;
    for (int sweep = 0; sweep < params.label_sweeps; ++sweep) {
      std::shuffle(order.begin(), order.end(), rng);
      for (CellId c : order) {
        std::fill(weight.begin(), weight.end(), params.alpha);
        for (CellId g : level_nbr.of(c))
          for (int k = 0; k < K; ++k) weight[k] += cell_counts[g * K + k];
        for (int t = 0; t < T; ++t) {
          TopicLabel& z = tokens[c * T + t];
          --cell_counts[c * K + z];
          weight[z] -= 1.0;
          double run = 0;
          for (int k = 0; k < K; ++k) cumulative[k] = (run += weight[k]);
          z = static_cast<TopicLabel>(sample_discrete(cumulative, rng));
          ++cell_counts[c * K + z];
          weight[z] += 1.0;
        }
      }
    }
  }
  // 2. Each cell's topic mix θ_{G(c)}: the posterior mean of Dir(alpha) given the
  //    prior tokens in G(c), so a cell deep inside a region speaks its region's
  //    topic and one on a border mixes its neighbours' in proportion.
  world.theta.resize(C);
  for (CellId c = 0; c < C; ++c) {
    std::vector<double> theta(K, params.alpha);
    double total = K * params.alpha;
    for (CellId g : nbr.of(c))
      for (int k = 0; k < K; ++k) {
        theta[k] += cell_counts[g * K + k];
        total += cell_counts[g * K + k];
      }
    for (auto& t : theta) t /= total;
    world.theta[c] = std::move(theta);
  }
  // A cell's terrain is the dominant topic of the mix its words are drawn from.
  world.cell_topic.resize(C);
  for (CellId c = 0; c < C; ++c)
    world.cell_topic[c] =
        static_cast<TopicLabel>(std::max_element(world.theta[c].begin(), world.theta[c].end()) - world.theta[c].begin());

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

double World::oracle_word_perplexity(double alpha, int delta, NeighbourhoodShape shape) const {
  const Neighbourhood nbr(grid, delta, shape);
  const std::size_t K = phi.size();
  std::vector<double> cell_counts(grid.num_cells() * K, 0.0);
  for (CellId c = 0; c < grid.num_cells(); ++c)
    for (std::uint32_t i = words->begin(c); i < words->end(c); ++i) cell_counts[c * K + word_topic[i]] += 1;
  double log_sum = 0;
  std::size_t n = 0;
  std::vector<double> mix(K);
  for (CellId c = 0; c < grid.num_cells(); ++c) {
    if (words->count(c) == 0) continue;
    double total = K * alpha;
    std::fill(mix.begin(), mix.end(), alpha);
    for (CellId g : nbr.of(c))
      for (std::size_t k = 0; k < K; ++k) {
        mix[k] += cell_counts[g * K + k];
        total += cell_counts[g * K + k];
      }
    for (VocabId v : words->vocab_of(c)) {
      double p = 0;
      for (std::size_t k = 0; k < K; ++k) p += phi[k][v] * mix[k] / total;
      log_sum += std::log(p);
      ++n;
    }
  }
  return n == 0 ? 1.0 : std::exp(-log_sum / static_cast<double>(n));
}

}  // namespace curio
