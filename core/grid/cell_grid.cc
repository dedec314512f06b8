#include "core/grid/cell_grid.h"

#include <cstdlib>
#include <stdexcept>

namespace curio {

std::string to_string(NeighbourhoodShape shape) {
  return shape == NeighbourhoodShape::kCross ? "cross" : "square";
}

NeighbourhoodShape parse_neighbourhood_shape(const std::string& text) {
  if (text == "cross") return NeighbourhoodShape::kCross;
  if (text == "square") return NeighbourhoodShape::kSquare;
  throw std::invalid_argument("unknown neighbourhood shape '" + text + "': use 'cross' or 'square'");
}

CellGrid::CellGrid(int width_px, int height_px, int cell_px)
    : width_px_(width_px), height_px_(height_px), cell_px_(cell_px) {
  if (width_px <= 0 || height_px <= 0)
    throw std::invalid_argument("map size must be positive, got " + std::to_string(width_px) + "x" +
                                std::to_string(height_px));
  if (cell_px <= 0) throw std::invalid_argument("cell_px must be positive, got " + std::to_string(cell_px));
  cols_ = (width_px + cell_px - 1) / cell_px;
  rows_ = (height_px + cell_px - 1) / cell_px;
}

CellGrid CellGrid::from_cells(int cols, int rows, int cell_px) {
  if (cols <= 0 || rows <= 0) throw std::invalid_argument("a grid needs at least one cell in each direction");
  return CellGrid(cols * cell_px, rows * cell_px, cell_px);
}

std::vector<CellId> CellGrid::four_neighbours(CellId c) const {
  const CellCoord at = coord(c);
  std::vector<CellId> out;
  out.reserve(4);
  for (CellCoord n : {CellCoord{at.col, at.row - 1}, CellCoord{at.col + 1, at.row},
                      CellCoord{at.col, at.row + 1}, CellCoord{at.col - 1, at.row}}) {
    if (contains(n)) out.push_back(id(n));
  }
  return out;
}

Neighbourhood::Neighbourhood(const CellGrid& grid, int delta, NeighbourhoodShape shape)
    : delta_(delta), shape_(shape) {
  if (delta < 0) throw std::invalid_argument("delta must be >= 0, got " + std::to_string(delta));
  offsets_.reserve(grid.num_cells() + 1);
  offsets_.push_back(0);
  for (CellId c = 0; c < grid.num_cells(); ++c) {
    const CellCoord at = grid.coord(c);
    // The cell itself comes first: the sampler's hot loop does not depend on it,
    // but it keeps listings readable.
    members_.push_back(c);
    for (int dr = -delta; dr <= delta; ++dr) {
      for (int dc = -delta; dc <= delta; ++dc) {
        if (dr == 0 && dc == 0) continue;
        if (shape == NeighbourhoodShape::kCross && dr != 0 && dc != 0) continue;
        const CellCoord n{at.col + dc, at.row + dr};
        if (grid.contains(n)) members_.push_back(grid.id(n));
      }
    }
    offsets_.push_back(static_cast<std::uint32_t>(members_.size()));
  }
}

}  // namespace curio
