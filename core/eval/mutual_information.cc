#include "core/eval/mutual_information.h"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace curio {
namespace {

// Maps label values to 0, 1, 2, ... in order of first appearance.
class Reindex {
 public:
  explicit Reindex(bool small_values) : dense_(small_values ? 65536 : 0, kUnset) {}
  void see(std::uint32_t value) {
    if (!dense_.empty()) {
      std::uint32_t& slot = dense_[value];
      if (slot == kUnset) slot = count_++;
    } else if (sparse_.try_emplace(value, count_).second) {
      ++count_;
    }
  }
  // The index of a value already seen.
  std::uint32_t operator[](std::uint32_t value) const {
    return dense_.empty() ? sparse_.find(value)->second : dense_[value];
  }
  std::size_t size() const { return count_; }

 private:
  static constexpr std::uint32_t kUnset = 0xFFFFFFFFu;
  std::vector<std::uint32_t> dense_;
  std::unordered_map<std::uint32_t, std::uint32_t> sparse_;
  std::uint32_t count_ = 0;
};

template <typename T>
LabelAgreement compare(std::span<const T> a, std::span<const T> b, std::uint32_t ignore) {
  if (a.size() != b.size())
    throw std::invalid_argument("labellings differ in length: " + std::to_string(a.size()) + " vs " +
                                std::to_string(b.size()));
  // Dense re-indexing keeps the contingency table small whatever the label
  // values; 16-bit labels use a direct table. Two passes over the labels (index,
  // then count) rather than storing every pair's indices: this runs over
  // millions of words several times per run report, and the stored indices
  // cost more in page faults than the second pass does.
  Reindex index_a(sizeof(T) <= 2), index_b(sizeof(T) <= 2);
  std::size_t items = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::uint32_t x = a[i], y = b[i];
    if (x == ignore || y == ignore) continue;
    index_a.see(x);
    index_b.see(y);
    ++items;
  }
  LabelAgreement out;
  out.items = items;
  if (out.items == 0) return out;
  const std::size_t na = index_a.size(), nb = index_b.size();
  std::vector<std::uint64_t> pair_counts(na * nb, 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::uint32_t x = a[i], y = b[i];
    if (x == ignore || y == ignore) continue;
    ++pair_counts[index_a[x] * nb + index_b[y]];
  }
  std::vector<double> joint(pair_counts.begin(), pair_counts.end()), pa(na, 0.0), pb(nb, 0.0);
  const double n = static_cast<double>(out.items);
  for (std::size_t x = 0; x < na; ++x)
    for (std::size_t y = 0; y < nb; ++y) {
      pa[x] += joint[x * nb + y];
      pb[y] += joint[x * nb + y];
    }
  const auto entropy = [n](const std::vector<double>& counts) {
    double h = 0;
    for (double c : counts)
      if (c > 0) h -= c / n * std::log2(c / n);
    return h;
  };
  out.entropy_a = entropy(pa);
  out.entropy_b = entropy(pb);
  double mi = 0;
  for (std::size_t x = 0; x < na; ++x)
    for (std::size_t y = 0; y < nb; ++y) {
      const double c = joint[x * nb + y];
      if (c > 0) mi += c / n * std::log2(c * n / (pa[x] * pb[y]));
    }
  out.mutual_information = std::max(0.0, mi);
  const double h = out.entropy_a + out.entropy_b;
  out.nmi = h > 0 ? std::min(1.0, 2.0 * out.mutual_information / h) : 1.0;
  return out;
}

}  // namespace

LabelAgreement compare_labellings(std::span<const std::uint32_t> a, std::span<const std::uint32_t> b,
                                  std::uint32_t ignore) {
  return compare(a, b, ignore);
}

LabelAgreement compare_labellings(std::span<const std::uint16_t> a, std::span<const std::uint16_t> b,
                                  std::uint32_t ignore) {
  return compare(a, b, ignore);
}

}  // namespace curio
