// std::fmaf — a·b + c rounded once — in plain loops a compiler can vectorise
// on every target, for the portable kernels that must match the vector
// kernels' FMA instructions bit for bit.
//
// Where the target has an FMA instruction (__FP_FAST_FMAF: ARM, or x86 with
// -mfma) that is std::fmaf itself. Elsewhere (x86-64's SSE2 baseline) fmaf is
// a library call the compiler cannot vectorise, so the lanes are computed in
// double: the product of two floats is exact there, and rounding the double sum
// to float equals fmaf's single rounding unless the sum fell exactly on a
// point halfway between two floats or below float's normal range (the only
// cases where rounding twice can differ). Those lanes are flagged and the
// caller redoes them with std::fmaf — rare, and always exact.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace curio::simd {

#if defined(__FP_FAST_FMAF)
inline constexpr bool kNativeFma = true;
#else
inline constexpr bool kNativeFma = false;
#endif

// a·b + c for float inputs, computed in double. `suspect` gets its top bit set
// if rounding the result to float may differ from std::fmaf(a, b, c).
inline double fma_in_double(double a, double b, float c, std::uint64_t& suspect) {
  const double sum = a * b + static_cast<double>(c);
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(sum);
  // The low 29 of double's 53 significand bits are exactly float's half ulp: a tie.
  const std::uint64_t halfway = ((bits & 0x1FFFFFFFu) ^ 0x10000000u) - 1;
  // The exponent field below float's smallest normal (2^-126), zero included.
  const std::uint64_t tiny = (bits & 0x7FF0000000000000u) - 0x3810000000000000u;
  suspect |= halfway | tiny;
  return sum;
}

inline bool any_suspect(std::uint64_t suspect) { return (suspect >> 63) != 0; }

}  // namespace curio::simd
