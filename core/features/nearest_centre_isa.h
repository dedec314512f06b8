// Each instruction set's nearest-centre searches, declared once for the files
// that define them and the dispatcher (nearest_centre.cc). The vector
// Euclidean searches return false, having done nothing, for dimensions they
// were not built for (they are unrolled for the texton bank's 17).
#pragma once

#include "core/features/nearest_centre.h"

namespace curio::features {

void nearest_euclidean_portable(const EuclideanCentres& c, const float* const* dims, std::size_t n,
                                std::uint16_t* out);
void nearest_hamming_portable(const std::uint64_t* centres, int num_centres, const std::uint64_t* descriptors,
                              std::size_t n, std::uint16_t* out);

bool nearest_euclidean_avx2(const EuclideanCentres& c, const float* const* dims, std::size_t n, std::uint16_t* out);
bool nearest_euclidean_avx512(const EuclideanCentres& c, const float* const* dims, std::size_t n, std::uint16_t* out);
// Both vector levels' Hamming search (nearest_hamming_popcnt.cc).
void nearest_hamming_popcnt(const std::uint64_t* centres, int num_centres, const std::uint64_t* descriptors,
                            std::size_t n, std::uint16_t* out);

}  // namespace curio::features
