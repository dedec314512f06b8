#include "core/grid/cell_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace curio {
namespace {

TEST(CellGrid, KeepsPartialBorderCells) {
  const CellGrid grid(100, 50, 16);
  EXPECT_EQ(grid.cols(), 7);
  EXPECT_EQ(grid.rows(), 4);
  EXPECT_EQ(grid.cell_of_pixel(99, 49), grid.id({6, 3}));
  EXPECT_EQ(grid.cell_of_pixel(0, 0), 0u);
}

TEST(CellGrid, RejectsNonPositiveSizes) {
  EXPECT_THROW(CellGrid(0, 10, 4), std::invalid_argument);
  EXPECT_THROW(CellGrid(10, 10, 0), std::invalid_argument);
}

TEST(CellGrid, FourNeighboursStayInside) {
  const CellGrid grid = CellGrid::from_cells(3, 3, 8);
  EXPECT_EQ(grid.four_neighbours(grid.id({0, 0})).size(), 2u);
  EXPECT_EQ(grid.four_neighbours(grid.id({1, 1})).size(), 4u);
  EXPECT_EQ(grid.four_neighbours(grid.id({2, 1})).size(), 3u);
}

TEST(Neighbourhood, CrossOfDepthOneIsCellAndFourNeighbours) {
  const CellGrid grid = CellGrid::from_cells(5, 5, 1);
  const Neighbourhood n(grid, 1, NeighbourhoodShape::kCross);
  const auto members = n.of(grid.id({2, 2}));
  const std::set<CellId> got(members.begin(), members.end());
  const std::set<CellId> want = {grid.id({2, 2}), grid.id({1, 2}), grid.id({3, 2}), grid.id({2, 1}), grid.id({2, 3})};
  EXPECT_EQ(got, want);
}

TEST(Neighbourhood, CrossOfDepthTwoReachesAlongAxesOnly) {
  const CellGrid grid = CellGrid::from_cells(7, 7, 1);
  const Neighbourhood n(grid, 2, NeighbourhoodShape::kCross);
  const auto m = n.of(grid.id({3, 3}));
  EXPECT_EQ(m.size(), 9u);
  EXPECT_NE(std::find(m.begin(), m.end(), grid.id({5, 3})), m.end());
  EXPECT_EQ(std::find(m.begin(), m.end(), grid.id({4, 4})), m.end());
}

TEST(Neighbourhood, SquareCoversTheBlock) {
  const CellGrid grid = CellGrid::from_cells(7, 7, 1);
  const Neighbourhood n(grid, 2, NeighbourhoodShape::kSquare);
  EXPECT_EQ(n.of(grid.id({3, 3})).size(), 25u);
  EXPECT_EQ(n.of(grid.id({0, 0})).size(), 9u);  // clipped at the corner
}

TEST(Neighbourhood, DepthZeroIsTheCellAlone) {
  const CellGrid grid = CellGrid::from_cells(3, 3, 1);
  const Neighbourhood n(grid, 0, NeighbourhoodShape::kCross);
  ASSERT_EQ(n.of(4).size(), 1u);
  EXPECT_EQ(n.of(4)[0], 4u);
}

TEST(Neighbourhood, IsSymmetricForBothShapes) {
  const CellGrid grid = CellGrid::from_cells(6, 5, 1);
  for (auto shape : {NeighbourhoodShape::kCross, NeighbourhoodShape::kSquare}) {
    for (int delta : {1, 2, 3}) {
      const Neighbourhood n(grid, delta, shape);
      for (CellId c = 0; c < grid.num_cells(); ++c)
        for (CellId g : n.of(c)) {
          const auto back = n.of(g);
          EXPECT_NE(std::find(back.begin(), back.end(), c), back.end()) << "delta " << delta;
        }
    }
  }
}

TEST(Neighbourhood, ParsesShapeNames) {
  EXPECT_EQ(parse_neighbourhood_shape("cross"), NeighbourhoodShape::kCross);
  EXPECT_EQ(parse_neighbourhood_shape("square"), NeighbourhoodShape::kSquare);
  EXPECT_THROW(parse_neighbourhood_shape("circle"), std::invalid_argument);
}

}  // namespace
}  // namespace curio
