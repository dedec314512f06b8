// Reading a map image and turning it into its cell words, as `words`,
// `explore` and `sweep` all need: flags, dictionaries and extraction in one place.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "core/explore/run_evaluation.h"
#include "core/features/word_extractor.h"
#include "core/image/map_image.h"

namespace curio::cli {

struct MapWordsOptions {
  std::string textons, orb;  // dictionary paths
  features::WordExtractorConfig config;
  bool no_orb = false, no_textons = false;
};

// Registers --textons, --orb, --no-orb, --no-textons, --hue, --intensity,
// --texton-stride, --orb-density, --orb-dense-step and --orb-dense-scales (the cell
// size is a run parameter: --cell-px).
void add_map_words_options(CLI::App& command, MapWordsOptions& options);

struct MapWords {
  MapImage image;
  std::shared_ptr<const CellWords> words;
  features::ExtractedWords extracted;  // words cleared after grouping; layout and reports kept
  double seconds = 0;
};

MapWords load_map_words(const std::string& map_path, const MapWordsOptions& options, int cell_px,
                        bool show_progress = true);

// Ground truth from a label image file, checked against the map's size.
GroundTruth load_ground_truth(const std::string& labels_path, const CellWords& words,
                              std::optional<std::int32_t> ignore);

}  // namespace curio::cli
