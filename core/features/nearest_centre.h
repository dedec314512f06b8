// Exact nearest-centre search for quantising features into visual words, by
// brute force over every centre — fast enough with vector kernels that no
// index (and no accuracy loss) is needed. The AVX-512, AVX2 and portable
// kernels (chosen by core/simd/kernel_choice.h) give identical answers: the
// same fused multiply-adds in the same order, ties to the lower index.
#pragma once

#include <cstddef>
#include <cstdint>

namespace curio::features {

// Euclidean: for each of n points (dimension-major: dims[d][i]), the index of
// the centre minimising ||c||² − 2 x·c (the squared distance less ||x||²),
// accumulated as fmaf(x_d, −2c_d, ·) over d = 0..D−1 from ||c||².
// neg2_centres is K × D row-major holding −2·c; centre_norms holds ||c||².
struct EuclideanCentres {
  int num_centres = 0, dims = 0;
  const float* neg2_centres = nullptr;
  const float* centre_norms = nullptr;
};
void nearest_euclidean(const EuclideanCentres& centres, const float* const* dims, std::size_t n,
                       std::uint16_t* out);

// Hamming over 256-bit descriptors (4 words each): index of the nearest centre.
void nearest_hamming(const std::uint64_t* centres, int num_centres, const std::uint64_t* descriptors, std::size_t n,
                     std::uint16_t* out);

}  // namespace curio::features
