#include "core/features/vocabulary_training.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/features/texton_filter_bank.h"
#include "core/features/word_extractor.h"
#include "core/random/rng.h"

namespace curio::features {
namespace {

void tell(const TrainingProgress& p, const char* stage, double f) {
  if (p) p(stage, f);
}

// A seeded subset of indices [0, n) of at most k, in increasing order.
std::vector<std::size_t> subsample(std::size_t n, std::size_t k, Rng& rng) {
  std::vector<std::size_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  if (n <= k) return idx;
  for (std::size_t i = 0; i < k; ++i) std::swap(idx[i], idx[i + rng.below(n - i)]);
  idx.resize(k);
  std::sort(idx.begin(), idx.end());
  return idx;
}

}  // namespace

TextonDictionary train_texton_dictionary(const std::vector<cv::Mat>& images, const TextonTraining& o,
                                         const TrainingProgress& progress) {
  if (o.centres < 1 || o.centres > 65535) throw std::invalid_argument("texton centres must be in [1, 65535]");
  Rng rng(o.seed);
  // 1. Sample filter responses from every image.
  std::vector<std::vector<float>> raw(kTextonDims);
  for (std::size_t i = 0; i < images.size(); ++i) {
    auto s = texton_samples(images[i], std::max(1, o.stride));
    for (int d = 0; d < kTextonDims; ++d) raw[d].insert(raw[d].end(), s[d].begin(), s[d].end());
    tell(progress, "sampling", static_cast<double>(i + 1) / images.size());
  }
  const auto keep = subsample(raw[0].size(), o.max_samples, rng);
  const std::size_t n = keep.size();
  if (n < static_cast<std::size_t>(o.centres))
    throw std::invalid_argument("only " + std::to_string(n) + " texton samples for " + std::to_string(o.centres) +
                                " centres: add images or lower the stride");

  // 2. Normalise each dimension to zero mean, unit variance.
  TextonDictionary dict;
  dict.dims = kTextonDims;
  dict.mean.resize(kTextonDims);
  dict.inv_std.resize(kTextonDims);
  std::vector<std::vector<float>> x(kTextonDims, std::vector<float>(n));
  for (int d = 0; d < kTextonDims; ++d) {
    double sum = 0, sq = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = raw[d][keep[i]];
      sum += v;
      sq += v * v;
    }
    const double mean = sum / n, var = std::max(1e-12, sq / n - mean * mean);
    dict.mean[d] = static_cast<float>(mean);
    dict.inv_std[d] = static_cast<float>(1.0 / std::sqrt(var));
    for (std::size_t i = 0; i < n; ++i) x[d][i] = (raw[d][keep[i]] - dict.mean[d]) * dict.inv_std[d];
  }
  raw.clear();

  // 3. k-means++ seeding: each next centre drawn with probability ∝ D².
  const int K = o.centres, D = kTextonDims;
  dict.centres.assign(static_cast<std::size_t>(K) * D, 0.0f);
  std::vector<double> d2(n, std::numeric_limits<double>::infinity());
  std::size_t pick = rng.below(n);
  for (int j = 0; j < K; ++j) {
    for (int d = 0; d < D; ++d) dict.centres[static_cast<std::size_t>(j) * D + d] = x[d][pick];
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double s = 0;
      for (int d = 0; d < D; ++d) {
        const double diff = x[d][i] - dict.centres[static_cast<std::size_t>(j) * D + d];
        s += diff * diff;
      }
      d2[i] = std::min(d2[i], s);
      total += d2[i];
    }
    double u = rng.uniform() * total;
    pick = n - 1;
    for (std::size_t i = 0; i < n; ++i) {
      if ((u -= d2[i]) < 0) {
        pick = i;
        break;
      }
    }
    if (j % 50 == 0) tell(progress, "seeding", static_cast<double>(j) / K);
  }

  // 4. Lloyd iterations with the exact assignment kernel.
  std::vector<const float*> ptrs(D);
  for (int d = 0; d < D; ++d) ptrs[d] = x[d].data();
  std::vector<std::uint16_t> assign(n);
  for (int it = 0; it < o.iterations; ++it) {
    const auto search = dict.search();
    nearest_euclidean(search.view(), ptrs.data(), n, assign.data());
    std::vector<double> sums(static_cast<std::size_t>(K) * D, 0.0);
    std::vector<std::size_t> counts(K, 0);
    for (std::size_t i = 0; i < n; ++i) {
      ++counts[assign[i]];
      for (int d = 0; d < D; ++d) sums[static_cast<std::size_t>(assign[i]) * D + d] += x[d][i];
    }
    for (int j = 0; j < K; ++j) {
      const std::size_t from = counts[j] ? 0 : rng.below(n);  // an empty cluster restarts at a random sample
      for (int d = 0; d < D; ++d)
        dict.centres[static_cast<std::size_t>(j) * D + d] =
            counts[j] ? static_cast<float>(sums[static_cast<std::size_t>(j) * D + d] / counts[j]) : x[d][from];
    }
    tell(progress, "k-means", static_cast<double>(it + 1) / o.iterations);
  }
  return dict;
}

OrbDictionary train_orb_dictionary(const std::vector<cv::Mat>& images, const OrbTraining& o,
                                   const TrainingProgress& progress) {
  if (o.centres < 1 || o.centres > 65535) throw std::invalid_argument("ORB centres must be in [1, 65535]");
  Rng rng(o.seed);
  std::vector<OrbDescriptor> all;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const auto d = orb_descriptors(images[i], o.keypoints_per_image);
    all.insert(all.end(), d.begin(), d.end());
    tell(progress, "sampling", static_cast<double>(i + 1) / images.size());
  }
  const auto keep = subsample(all.size(), o.max_samples, rng);
  std::vector<OrbDescriptor> x(keep.size());
  for (std::size_t i = 0; i < keep.size(); ++i) x[i] = all[keep[i]];
  all.clear();
  const std::size_t n = x.size();
  const int K = o.centres;
  if (n < static_cast<std::size_t>(K))
    throw std::invalid_argument("only " + std::to_string(n) + " ORB descriptors for " + std::to_string(K) +
                                " centres: add images");

  // Seed with K distinct samples, then k-majority iterations.
  OrbDictionary dict;
  const auto seeds = subsample(n, K, rng);
  dict.centres.resize(K);
  for (int j = 0; j < K; ++j) dict.centres[j] = x[seeds[j]];
  std::vector<std::uint16_t> assign(n);
  for (int it = 0; it < o.iterations; ++it) {
    nearest_hamming(dict.centres.front().data(), K, x.front().data(), n, assign.data());
    std::vector<std::uint32_t> ones(static_cast<std::size_t>(K) * 256, 0), counts(K, 0);
    for (std::size_t i = 0; i < n; ++i) {
      ++counts[assign[i]];
      std::uint32_t* row = ones.data() + static_cast<std::size_t>(assign[i]) * 256;
      for (int b = 0; b < 256; ++b) row[b] += (x[i][b >> 6] >> (b & 63)) & 1u;
    }
    for (int j = 0; j < K; ++j) {
      if (counts[j] == 0) {
        dict.centres[j] = x[rng.below(n)];
        continue;
      }
      const std::uint32_t* row = ones.data() + static_cast<std::size_t>(j) * 256;
      OrbDescriptor c = dict.centres[j];
      for (int b = 0; b < 256; ++b) {
        const std::uint64_t bit = std::uint64_t{1} << (b & 63);
        if (2 * row[b] > counts[j]) c[b >> 6] |= bit;
        else if (2 * row[b] < counts[j]) c[b >> 6] &= ~bit;  // ties keep the previous bit
      }
      dict.centres[j] = c;
    }
    tell(progress, "k-majority", static_cast<double>(it + 1) / o.iterations);
  }
  return dict;
}

}  // namespace curio::features
