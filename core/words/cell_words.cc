#include "core/words/cell_words.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace curio {

CellWords::CellWords(const CellGrid& grid, std::span<const Word> words, std::size_t vocab_size)
    : grid_(grid), vocab_size_(vocab_size) {
  if (vocab_size == 0) throw std::invalid_argument("vocabulary size must be positive");
  if (words.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("too many words for one map (limit 2^32-1)");
  // Counting sort by cell keeps the words of a cell in their input order.
  std::vector<std::uint32_t> counts(grid.num_cells() + 1, 0);
  for (const Word& w : words) {
    if (w.x < 0 || w.y < 0 || w.x >= grid.width_px() || w.y >= grid.height_px())
      throw std::invalid_argument("word at pixel (" + std::to_string(w.x) + ", " + std::to_string(w.y) +
                                  ") lies outside the " + std::to_string(grid.width_px()) + "x" +
                                  std::to_string(grid.height_px()) + " map");
    if (w.vocab >= vocab_size)
      throw std::invalid_argument("word id " + std::to_string(w.vocab) + " is outside the vocabulary of size " +
                                  std::to_string(vocab_size));
    ++counts[grid.cell_of_pixel(w.x, w.y) + 1];
  }
  offsets_.assign(grid.num_cells() + 1, 0);
  for (std::size_t c = 0; c < grid.num_cells(); ++c) offsets_[c + 1] = offsets_[c] + counts[c + 1];
  std::vector<std::uint32_t> cursor(offsets_.begin(), offsets_.end() - 1);
  vocab_.resize(words.size());
  x_.resize(words.size());
  y_.resize(words.size());
  for (const Word& w : words) {
    const std::uint32_t at = cursor[grid.cell_of_pixel(w.x, w.y)]++;
    vocab_[at] = w.vocab;
    x_[at] = w.x;
    y_[at] = w.y;
  }
}

}  // namespace curio
