// Turning label grids into pictures: topic maps in colour, label maps as
// grey-level PNGs that other tools (and `curio explore --labels`) read back.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/grid/cell_grid.h"
#include "core/model/topic_model.h"

namespace curio::cli {

// One colour per cell (the cell's label through `colour_of`), drawn at the
// grid's pixel size. Labels equal to kNoLabel are drawn black.
void write_cell_colour_png(const std::string& path, const CellGrid& grid, std::span<const TopicLabel> cell_labels,
                           const std::vector<int>& colour_of = {});

// Grey-level PNG with the label value of each cell's pixels (0..255).
void write_cell_label_png(const std::string& path, const CellGrid& grid, std::span<const TopicLabel> cell_labels);

}  // namespace curio::cli
