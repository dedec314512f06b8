// Portable nearest-centre searches: the reference the vector kernels must
// match, and what CPUs without AVX2 (ARM among them) run. Written as plain
// loops over fixed blocks of points or centres, so the compiler vectorises
// them for whatever the target has (SSE2, NEON), with no intrinsics.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/features/nearest_centre_isa.h"
#include "core/simd/exact_fma.h"

namespace curio::features {
namespace {

// Points searched together: the lanes the compiler vectorises over.
constexpr int kPoints = 16;

// A block of points, dimension-major (x[d · kPoints + l]), zero past the last
// point; in double too, for targets without an FMA instruction.
struct PointBlock {
  int dims = 0;
  std::vector<float> x;
  std::vector<double> x_double;
  explicit PointBlock(int D) : dims(D), x(static_cast<std::size_t>(D) * kPoints), x_double(x.size()) {}
  void load(const float* const* points, std::size_t first, int lanes) {
    for (int d = 0; d < dims; ++d) {
      std::fill(x.begin() + d * kPoints, x.begin() + (d + 1) * kPoints, 0.0f);
      std::copy(points[d] + first, points[d] + first + lanes, x.begin() + d * kPoints);
    }
    if constexpr (!simd::kNativeFma) std::copy(x.begin(), x.end(), x_double.begin());
  }
};

// acc[l] = ||c||² then fmaf(x[d][l], row[d], acc[l]) for d = 0..D−1, per lane.
void distances(const PointBlock& b, const float* row, float norm, float* acc) {
  const int D = b.dims;
  for (int l = 0; l < kPoints; ++l) acc[l] = norm;
  if constexpr (!simd::kNativeFma) {
    std::uint64_t suspect = 0;
    for (int d = 0; d < D; ++d) {
      const double r = row[d];
      const double* x = b.x_double.data() + d * kPoints;
      // Kept a loop (not unrolled into scalar code) so it vectorises.
#pragma GCC unroll 1
      for (int l = 0; l < kPoints; ++l) acc[l] = static_cast<float>(simd::fma_in_double(x[l], r, acc[l], suspect));
    }
    if (!simd::any_suspect(suspect)) return;
    for (int l = 0; l < kPoints; ++l) acc[l] = norm;  // redo with fmaf itself
  }
  for (int d = 0; d < D; ++d)
    for (int l = 0; l < kPoints; ++l) acc[l] = std::fmaf(b.x[d * kPoints + l], row[d], acc[l]);
}

}  // namespace

void nearest_euclidean_portable(const EuclideanCentres& c, const float* const* dims, std::size_t n,
                                std::uint16_t* out) {
  PointBlock block(c.dims);
  for (std::size_t i = 0; i < n; i += kPoints) {
    const int lanes = static_cast<int>(std::min<std::size_t>(kPoints, n - i));
    block.load(dims, i, lanes);
    float best[kPoints];
    std::int32_t best_j[kPoints] = {};
    std::fill(best, best + kPoints, std::numeric_limits<float>::infinity());
    for (int j = 0; j < c.num_centres; ++j) {
      float acc[kPoints];
      distances(block, c.neg2_centres + static_cast<std::size_t>(j) * c.dims, c.centre_norms[j], acc);
      // Strict <: ties go to the lower index, as in the vector kernels.
      for (int l = 0; l < kPoints; ++l) {
        const bool closer = acc[l] < best[l];
        best[l] = closer ? acc[l] : best[l];
        best_j[l] = closer ? j : best_j[l];
      }
    }
    for (int l = 0; l < lanes; ++l) out[i + l] = static_cast<std::uint16_t>(best_j[l]);
  }
}

namespace {

// Centres searched together, word-major so each word's loop is contiguous.
constexpr int kCentres = 16;

// Bits set in a 256-bit word (four 64-bit parts): the popcount instruction
// where the target has one, else bit-slicing sums, which vectorise on SSE2.
inline std::uint64_t popcount256(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d) {
#if defined(__POPCNT__) || defined(__aarch64__) || defined(__ARM_NEON)
  return static_cast<std::uint64_t>(__builtin_popcountll(a) + __builtin_popcountll(b) + __builtin_popcountll(c) +
                                    __builtin_popcountll(d));
#else
  const auto byte_counts = [](std::uint64_t v) {  // each byte: its bits set (≤ 8)
    v = v - ((v >> 1) & 0x5555555555555555u);
    v = (v & 0x3333333333333333u) + ((v >> 2) & 0x3333333333333333u);
    return (v + (v >> 4)) & 0x0F0F0F0F0F0F0F0Fu;
  };
  std::uint64_t v = byte_counts(a) + byte_counts(b) + byte_counts(c) + byte_counts(d);  // bytes ≤ 32
  v = (v & 0x00FF00FF00FF00FFu) + ((v >> 8) & 0x00FF00FF00FF00FFu);                   // 16-bit lanes ≤ 64
  v = v + (v >> 16);
  return (v + (v >> 32)) & 0xFFFFu;
#endif
}

}  // namespace

void nearest_hamming_portable(const std::uint64_t* centres, int num_centres, const std::uint64_t* descriptors,
                              std::size_t n, std::uint16_t* out) {
  // Centres in blocks of kCentres, word-major; the last block's padding lanes
  // are computed but never compared.
  const int blocks = (num_centres + kCentres - 1) / kCentres;
  std::vector<std::uint64_t> soa(static_cast<std::size_t>(blocks) * 4 * kCentres, 0);
  for (int j = 0; j < num_centres; ++j)
    for (int w = 0; w < 4; ++w)
      soa[(static_cast<std::size_t>(j / kCentres) * 4 + w) * kCentres + j % kCentres] = centres[4 * static_cast<std::size_t>(j) + w];
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t* x = descriptors + 4 * i;
    std::uint64_t best = 257;
    int best_j = 0;
    for (int b = 0; b < blocks; ++b) {
      const std::uint64_t* block = soa.data() + static_cast<std::size_t>(b) * 4 * kCentres;
      std::uint64_t d[kCentres];
      for (int l = 0; l < kCentres; ++l)
        d[l] = popcount256(x[0] ^ block[l], x[1] ^ block[kCentres + l], x[2] ^ block[2 * kCentres + l],
                           x[3] ^ block[3 * kCentres + l]);
      const int real = std::min(kCentres, num_centres - b * kCentres);
      // Strict <: ties go to the lower index.
      for (int l = 0; l < real; ++l)
        if (d[l] < best) {
          best = d[l];
          best_j = b * kCentres + l;
        }
    }
    out[i] = static_cast<std::uint16_t>(best_j);
  }
}

}  // namespace curio::features
