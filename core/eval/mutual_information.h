// Agreement between two labellings of the same items (ALGORITHM.md §7):
// mutual information in bits and its arithmetic-mean normalisation (NMI, as
// scikit-learn's default), from their contingency table.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace curio {

struct LabelAgreement {
  double mutual_information = 0;  // bits
  double entropy_a = 0, entropy_b = 0;  // bits
  double nmi = 0;                 // 2·MI / (H(a) + H(b)); 1 when both are constant
  std::size_t items = 0;          // pairs counted
};

// Labels are small non-negative integers; pairs where either label equals
// `ignore` are left out. Throws std::invalid_argument on different lengths.
LabelAgreement compare_labellings(std::span<const std::uint32_t> a, std::span<const std::uint32_t> b,
                                  std::uint32_t ignore = 0xFFFFFFFFu);

// Convenience for 16-bit topic labels.
LabelAgreement compare_labellings(std::span<const std::uint16_t> a, std::span<const std::uint16_t> b,
                                  std::uint32_t ignore = 0xFFFFu);

}  // namespace curio
