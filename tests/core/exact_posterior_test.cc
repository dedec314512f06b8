// The sampler against exact distributions on a world small enough to enumerate.
//
// With overlapping neighbourhoods the conditionals of Eq. 2 need not come from
// one joint distribution, so "the exact posterior" of the sampler is the
// stationary distribution of its own transition kernel. We build that kernel
// exactly (every single-word update of a systematic cell-by-cell scan, over all
// K^N labellings), solve for its stationary distribution, and compare the
// sampler's state frequencies with it by a chi-square test. For delta = 0 the
// model is LDA and the stationary distribution must equal the closed-form
// collapsed posterior, which checks the enumeration itself.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/model/topic_model.h"
#include "tests/core/test_kernels.h"

namespace curio {
namespace {

struct TinyWorld {
  std::shared_ptr<const CellWords> words;
  int K = 3;
  double alpha = 0.4, beta = 0.3;
  int delta = 1;
};

// Three cells in a row holding 2, 1 and 2 words: G(0)={0,1}, G(1)={0,1,2}, G(2)={1,2}.
TinyWorld tiny_world(int delta) {
  const CellGrid grid = CellGrid::from_cells(3, 1, 4);
  const std::vector<Word> w = {{0, 0, 0}, {1, 1, 1}, {2, 5, 0}, {1, 9, 2}, {2, 10, 3}};
  TinyWorld t;
  t.words = std::make_shared<CellWords>(grid, w, 3);
  t.delta = delta;
  return t;
}

enum class Exclusion { kOwnLabelOnly, kNone };

class ExactChain {
 public:
  ExactChain(const TinyWorld& t, Exclusion exclusion) : t_(t), exclusion_(exclusion) {
    n_ = t.words->num_words();
    states_ = 1;
    for (std::size_t i = 0; i < n_; ++i) states_ *= t.K;
    nbr_ = Neighbourhood(t.words->grid(), t.delta, NeighbourhoodShape::kCross);
    cell_of_.resize(n_);
    for (CellId c = 0; c < t.words->num_cells(); ++c)
      for (std::uint32_t i = t.words->begin(c); i < t.words->end(c); ++i) cell_of_[i] = c;
  }

  std::size_t states() const { return states_; }

  int label(std::size_t s, std::size_t i) const {
    for (std::size_t j = 0; j < i; ++j) s /= t_.K;
    return static_cast<int>(s % t_.K);
  }
  std::size_t with_label(std::size_t s, std::size_t i, int k) const {
    std::size_t p = 1;
    for (std::size_t j = 0; j < i; ++j) p *= t_.K;
    return s - static_cast<std::size_t>(label(s, i)) * p + static_cast<std::size_t>(k) * p;
  }

  // Eq. 2 for word i in state s.
  std::vector<double> conditional(std::size_t s, std::size_t i) const {
    const int K = t_.K;
    const std::size_t V = t_.words->vocab_size();
    std::vector<double> nkv(K * V, 0), nk(K, 0), ncell(t_.words->num_cells() * K, 0);
    for (std::size_t j = 0; j < n_; ++j) {
      if (j == i && exclusion_ == Exclusion::kOwnLabelOnly) continue;
      const int k = label(s, j);
      nkv[k * V + t_.words->vocab()[j]] += 1;
      nk[k] += 1;
      ncell[cell_of_[j] * K + k] += 1;
    }
    std::vector<double> p(K);
    double total = 0;
    for (int k = 0; k < K; ++k) {
      double g = 0;
      for (CellId c : nbr_.of(cell_of_[i])) g += ncell[c * K + k];
      p[k] = (nkv[k * V + t_.words->vocab()[i]] + t_.beta) / (nk[k] + V * t_.beta) * (g + t_.alpha);
      total += p[k];
    }
    for (auto& x : p) x /= total;
    return p;
  }

  // One systematic round (cells in index order, words in order) applied to a distribution.
  std::vector<double> round(const std::vector<double>& dist) const {
    std::vector<double> cur = dist;
    for (std::size_t i = 0; i < n_; ++i) {
      std::vector<double> next(states_, 0.0);
      for (std::size_t s = 0; s < states_; ++s) {
        if (cur[s] == 0) continue;
        const auto p = conditional(s, i);
        for (int k = 0; k < t_.K; ++k) next[with_label(s, i, k)] += cur[s] * p[k];
      }
      cur.swap(next);
    }
    return cur;
  }

  std::vector<double> stationary() const {
    std::vector<double> pi(states_, 1.0 / static_cast<double>(states_));
    for (int it = 0; it < 2000; ++it) {
      const auto next = round(pi);
      double diff = 0;
      for (std::size_t s = 0; s < states_; ++s) diff += std::abs(next[s] - pi[s]);
      pi = next;
      if (diff < 1e-14) break;
    }
    return pi;
  }

  // Closed-form collapsed LDA posterior (valid for delta = 0 only).
  std::vector<double> lda_posterior() const {
    const int K = t_.K;
    const std::size_t V = t_.words->vocab_size();
    std::vector<double> logp(states_);
    for (std::size_t s = 0; s < states_; ++s) {
      std::vector<double> nkv(K * V, 0), nk(K, 0), ncell(t_.words->num_cells() * K, 0);
      for (std::size_t j = 0; j < n_; ++j) {
        const int k = label(s, j);
        nkv[k * V + t_.words->vocab()[j]] += 1;
        nk[k] += 1;
        ncell[cell_of_[j] * K + k] += 1;
      }
      double lp = 0;
      for (int k = 0; k < K; ++k) {
        for (std::size_t v = 0; v < V; ++v) lp += std::lgamma(nkv[k * V + v] + t_.beta);
        lp -= std::lgamma(nk[k] + V * t_.beta);
      }
      for (double c : ncell) lp += std::lgamma(c + t_.alpha);
      logp[s] = lp;
    }
    const double mx = *std::max_element(logp.begin(), logp.end());
    std::vector<double> p(states_);
    double total = 0;
    for (std::size_t s = 0; s < states_; ++s) total += (p[s] = std::exp(logp[s] - mx));
    for (auto& x : p) x /= total;
    return p;
  }

 private:
  TinyWorld t_;
  Exclusion exclusion_;
  std::size_t n_ = 0, states_ = 0;
  Neighbourhood nbr_;
  std::vector<CellId> cell_of_;
};

// Empirical state frequencies of the real sampler under the same systematic scan.
// Either initialisation only moves the chain's start: after burn-in the
// frequencies must match the same stationary distribution.
std::vector<double> sampled_counts(const TinyWorld& t, Initialisation init, std::uint64_t seed, int samples, int thin) {
  TopicModelParams params;
  params.initialisation = init;
  params.num_topics = t.K;
  params.alpha = t.alpha;
  params.beta = t.beta;
  params.delta = t.delta;
  TopicModel model(t.words, params, seed);
  for (CellId c = 0; c < 3; ++c) model.add_cell(c);
  const auto round = [&] {
    for (CellId c = 0; c < 3; ++c) model.refine_cell(c);
  };
  for (int i = 0; i < 200; ++i) round();
  std::vector<double> counts;
  std::size_t states = 1;
  for (std::size_t i = 0; i < t.words->num_words(); ++i) states *= t.K;
  counts.assign(states, 0.0);
  for (int s = 0; s < samples; ++s) {
    for (int i = 0; i < thin; ++i) round();
    std::size_t index = 0, place = 1;
    for (TopicLabel z : model.labels()) {
      index += z * place;
      place *= t.K;
    }
    counts[index] += 1;
  }
  model.check_invariants();
  return counts;
}

// Pearson chi-square with bins of expected count < 5 pooled; returns {statistic, df}.
std::pair<double, int> chi_square(const std::vector<double>& observed, const std::vector<double>& p, double n) {
  double stat = 0, pooled_obs = 0, pooled_exp = 0;
  int bins = 0;
  for (std::size_t s = 0; s < p.size(); ++s) {
    const double e = p[s] * n;
    if (e < 5) {
      pooled_obs += observed[s];
      pooled_exp += e;
      continue;
    }
    stat += (observed[s] - e) * (observed[s] - e) / e;
    ++bins;
  }
  if (pooled_exp > 0) {
    stat += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
    ++bins;
  }
  return {stat, bins - 1};
}

// Upper 1e-4 quantile of chi-square(df), Wilson–Hilferty.
double chi_square_critical(int df) {
  const double z = 3.719;
  const double d = df;
  return d * std::pow(1 - 2 / (9 * d) + z * std::sqrt(2 / (9 * d)), 3);
}

TEST(ExactPosterior, EnumerationMatchesClosedFormLdaWhenDeltaIsZero) {
  const TinyWorld t = tiny_world(0);
  const ExactChain chain(t, Exclusion::kOwnLabelOnly);
  const auto pi = chain.stationary();
  const auto lda = chain.lda_posterior();
  for (std::size_t s = 0; s < pi.size(); ++s) EXPECT_NEAR(pi[s], lda[s], 1e-9) << "state " << s;
}

class ExactPosteriorSeeds : public ::testing::TestWithParam<std::tuple<int, simd::Kernel, Initialisation>> {};

TEST_P(ExactPosteriorSeeds, SamplerFrequenciesMatchTheExactStationaryDistribution) {
  const auto [delta, kernel, init] = GetParam();
  CURIO_SKIP_UNLESS_SUPPORTED(kernel);
  const simd::ScopedKernel scoped(kernel);
  const TinyWorld t = tiny_world(delta);
  const auto pi = ExactChain(t, Exclusion::kOwnLabelOnly).stationary();
  const auto wrong = ExactChain(t, Exclusion::kNone).stationary();
  constexpr int kSamples = 40000;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto counts = sampled_counts(t, init, seed, kSamples, 4);
    const auto [stat, df] = chi_square(counts, pi, kSamples);
    EXPECT_LT(stat, chi_square_critical(df)) << "seed " << seed << " df " << df;
    // The test has the power to see the classic bug of not removing the word's
    // own label: against that chain's distribution the same samples fail badly.
    const auto [bad, bad_df] = chi_square(counts, wrong, kSamples);
    EXPECT_GT(bad, chi_square_critical(bad_df)) << "seed " << seed;
  }
}

std::string delta_kernel_and_initialisation(
    const ::testing::TestParamInfo<std::tuple<int, simd::Kernel, Initialisation>>& p) {
  return "delta" + std::to_string(std::get<0>(p.param)) + "_" + std::string(simd::kernel_name(std::get<1>(p.param))) +
         (std::get<2>(p.param) == Initialisation::kUniform ? "_uniform" : "_sequential");
}

INSTANTIATE_TEST_SUITE_P(DeltaKernelAndInitialisation, ExactPosteriorSeeds,
                         ::testing::Combine(::testing::Values(0, 1), ::testing::ValuesIn(simd::kAllKernels),
                                            ::testing::Values(Initialisation::kUniform, Initialisation::kSequential)),
                         delta_kernel_and_initialisation);

}  // namespace
}  // namespace curio
