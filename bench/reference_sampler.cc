#include "bench/reference_sampler.h"

#include <random>

namespace curio::bench {

ReferenceSampler::ReferenceSampler(const World& world, int num_topics, double alpha, double beta, std::uint64_t seed)
    : world_(world), K_(num_topics), alpha_(alpha), beta_(beta),
      nbr_(world.grid, 1, NeighbourhoodShape::kCross), rng_(seed) {
  const CellWords& w = *world.words;
  nkv_.assign(w.vocab_size() * K_, 0);
  nk_.assign(K_, 0);
  nck_.assign(w.num_cells() * K_, 0);
  z_.resize(w.num_words());
  for (CellId c = 0; c < w.num_cells(); ++c)
    for (std::uint32_t i = w.begin(c); i < w.end(c); ++i) {
      const int k = static_cast<int>(rng_.below(K_));
      z_[i] = k;
      ++nkv_[w.vocab()[i] * K_ + k];
      ++nk_[k];
      ++nck_[c * K_ + k];
    }
}

std::uint64_t ReferenceSampler::sweep() {
  const CellWords& w = *world_.words;
  const double vbeta = static_cast<double>(w.vocab_size()) * beta_;
  std::vector<double> p(K_);
  std::vector<int> nbr(K_);
  std::uint64_t tokens = 0;
  for (CellId c = 0; c < w.num_cells(); ++c) {
    std::fill(nbr.begin(), nbr.end(), 0);
    for (CellId g : nbr_.of(c))
      for (int k = 0; k < K_; ++k) nbr[k] += nck_[g * K_ + k];
    for (std::uint32_t i = w.begin(c); i < w.end(c); ++i) {
      const VocabId v = w.vocab()[i];
      const int k0 = z_[i];
      --nkv_[v * K_ + k0];
      --nk_[k0];
      --nck_[c * K_ + k0];
      --nbr[k0];
      for (int k = 0; k < K_; ++k) p[k] = (nkv_[v * K_ + k] + beta_) / (nk_[k] + vbeta) * (nbr[k] + alpha_);
      std::discrete_distribution<int> dist(p.begin(), p.end());
      const int k1 = dist(rng_);
      z_[i] = k1;
      ++nkv_[v * K_ + k1];
      ++nk_[k1];
      ++nck_[c * K_ + k1];
      ++nbr[k1];
      ++tokens;
    }
  }
  return tokens;
}

}  // namespace curio::bench
