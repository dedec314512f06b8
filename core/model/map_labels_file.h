// A whole-map labelling (Z_p) as a file, in Curio's checked container
// (core/io/checked_file.h): what a server parks on disk while a session runs,
// so that its memory does not hold one labelling per report checkpoint.
#pragma once

#include <cstddef>
#include <filesystem>

#include "core/model/frozen_labeler.h"

namespace curio {

// Written beside the target and renamed into place; throws std::system_error
// naming the file and the cause (e.g. "No space left on device").
void save_map_labels(const std::filesystem::path& path, const MapLabels& labels);

// Reads what save_map_labels wrote for a map of `words` words, `cells` cells
// and `topics` topics; throws DataFileError naming the file and what is wrong
// (another kind of file, other sizes, truncation, a bad checksum).
MapLabels load_map_labels(const std::filesystem::path& path, std::size_t words, std::size_t cells, int topics);

}  // namespace curio
