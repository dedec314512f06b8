// The decomposition of a map into square cells (ALGORITHM.md §1) and the
// spatial neighbourhood G(c) that the topic model's prior pools over.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace curio {

using CellId = std::uint32_t;

struct CellCoord {
  int col = 0;
  int row = 0;
  bool operator==(const CellCoord&) const = default;
};

enum class NeighbourhoodShape {
  kCross,   // the cell and ±1..±delta along each axis (the ROST reference)
  kSquare,  // the (2·delta+1)² block around the cell
};

std::string to_string(NeighbourhoodShape shape);
// Parses "cross" or "square"; throws std::invalid_argument naming the choices.
NeighbourhoodShape parse_neighbourhood_shape(const std::string& text);

// A grid of cols × rows cells over a width × height pixel map. Partial cells at
// the right and bottom border are kept, so every pixel belongs to a cell.
class CellGrid {
 public:
  CellGrid() = default;
  // Grid over a pixel map; throws std::invalid_argument on non-positive sizes.
  CellGrid(int width_px, int height_px, int cell_px);
  // Grid of exactly cols × rows cells of cell_px (a generated world).
  static CellGrid from_cells(int cols, int rows, int cell_px);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  int cell_px() const { return cell_px_; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  std::size_t num_cells() const { return static_cast<std::size_t>(cols_) * rows_; }

  bool contains(CellCoord c) const { return c.col >= 0 && c.row >= 0 && c.col < cols_ && c.row < rows_; }
  CellId id(CellCoord c) const { return static_cast<CellId>(c.row) * cols_ + c.col; }
  CellCoord coord(CellId id) const { return {static_cast<int>(id % cols_), static_cast<int>(id / cols_)}; }
  CellId cell_of_pixel(int x, int y) const { return id({x / cell_px_, y / cell_px_}); }

  // The up to four cells sharing an edge with c, inside the grid (the planners' candidates).
  std::vector<CellId> four_neighbours(CellId c) const;

 private:
  int width_px_ = 0, height_px_ = 0, cell_px_ = 1, cols_ = 0, rows_ = 0;
};

// G(c) for every cell, precomputed once as a compact adjacency list. G(c)
// includes c itself and only cells inside the grid. Both shapes are symmetric:
// g ∈ G(c) ⇔ c ∈ G(g), which the sampler relies on.
class Neighbourhood {
 public:
  Neighbourhood() = default;
  Neighbourhood(const CellGrid& grid, int delta, NeighbourhoodShape shape);

  std::span<const CellId> of(CellId c) const {
    return {members_.data() + offsets_[c], members_.data() + offsets_[c + 1]};
  }
  int delta() const { return delta_; }
  NeighbourhoodShape shape() const { return shape_; }

 private:
  int delta_ = 0;
  NeighbourhoodShape shape_ = NeighbourhoodShape::kCross;
  std::vector<std::uint32_t> offsets_;
  std::vector<CellId> members_;
};

}  // namespace curio
