// The visual words of a map, grouped by the cell they fall in. Built once per
// map (and cell size) and shared read-only by every model that samples it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/grid/cell_grid.h"

namespace curio {

using VocabId = std::uint32_t;

// One observed visual word: its vocabulary id and where in the map it was seen.
struct Word {
  VocabId vocab = 0;
  std::int32_t x = 0;
  std::int32_t y = 0;
};

// Words stored cell by cell in one contiguous array (compressed sparse rows):
// the words of cell c are [begin(c), end(c)). A word's global index is its
// position in that array; topic labels elsewhere are indexed the same way.
class CellWords {
 public:
  CellWords() = default;
  // Groups words by grid cell; each word's pixel must lie inside the grid, and
  // every vocab id must be < vocab_size (std::invalid_argument otherwise).
  CellWords(const CellGrid& grid, std::span<const Word> words, std::size_t vocab_size);

  const CellGrid& grid() const { return grid_; }
  std::size_t vocab_size() const { return vocab_size_; }
  std::size_t num_cells() const { return grid_.num_cells(); }
  std::size_t num_words() const { return vocab_.size(); }

  std::uint32_t begin(CellId c) const { return offsets_[c]; }
  std::uint32_t end(CellId c) const { return offsets_[c + 1]; }
  std::uint32_t count(CellId c) const { return offsets_[c + 1] - offsets_[c]; }

  std::span<const VocabId> vocab_of(CellId c) const { return {vocab_.data() + begin(c), count(c)}; }
  std::span<const VocabId> vocab() const { return vocab_; }
  std::int32_t x(std::uint32_t word) const { return x_[word]; }
  std::int32_t y(std::uint32_t word) const { return y_[word]; }

 private:
  CellGrid grid_;
  std::size_t vocab_size_ = 0;
  std::vector<std::uint32_t> offsets_;
  std::vector<VocabId> vocab_;
  std::vector<std::int32_t> x_, y_;
};

}  // namespace curio
