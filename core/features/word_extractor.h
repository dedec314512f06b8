// Turning a map image into the visual words the topic model reads
// (ALGORITHM.md §8): ORB words, Lab texton words, and optionally hue and
// intensity words, each extractor with its own block of vocabulary ids.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/features/dictionaries.h"
#include "core/words/cell_words.h"

namespace curio::features {

struct WordExtractorConfig {
  bool orb = true;
  bool textons = true;
  bool hue = false;
  bool intensity = false;
  // Texton words at every `texton_stride`-th pixel in x and y; 0 picks 1 for
  // maps up to 4 megapixels and 2 above (the paper's large-map setting).
  int texton_stride = 0;
  double orb_keypoints_per_megapixel = 10000;
  // Dense ORB words besides the FAST keypoints: descriptors at every
  // `orb_dense_step`-th pixel in x and y (0: none), at `orb_dense_scales`
  // scales (31 px patches on the map, then on the map halved, ...).
  int orb_dense_step = 0;
  int orb_dense_scales = 1;
  int colour_stride = 4;     // grid step of hue and intensity words
  int hue_bins = 36;
  int intensity_bins = 16;
  double min_saturation = 0.2;  // hue words only where colour is meaningful

  // Throws std::invalid_argument naming the field and its range.
  void validate() const;
  int effective_texton_stride(int width, int height) const;
};

// Which ids belong to which extractor: enabled extractors in the order ORB,
// texton, hue, intensity, each starting where the previous ends.
struct VocabularyLayout {
  struct Block {
    std::string name;
    VocabId begin = 0, size = 0;
  };
  std::vector<Block> blocks;
  VocabId size() const { return blocks.empty() ? 0 : blocks.back().begin + blocks.back().size; }
  const Block* find(const std::string& name) const;
};

struct Dictionaries {
  const TextonDictionary* textons = nullptr;
  const OrbDictionary* orb = nullptr;
};

struct ExtractorReport {
  std::string name;
  std::size_t words = 0;
  double seconds = 0;
};

struct ExtractedWords {
  std::vector<Word> words;
  VocabularyLayout layout;
  std::vector<ExtractorReport> reports;
};

// Fraction done in [0, 1]; called from the extracting thread.
using ExtractionProgress = std::function<void(double)>;

VocabularyLayout vocabulary_layout(const WordExtractorConfig& config, const Dictionaries& dictionaries);

// Throws std::invalid_argument if an enabled extractor has no dictionary or the
// image is not 8-bit BGR.
ExtractedWords extract_words(const cv::Mat& bgr, const Dictionaries& dictionaries, const WordExtractorConfig& config,
                             const ExtractionProgress& progress = {});

// Raw material for training: texton responses (normalised by nothing) sampled
// at `stride`, dimension-major, and ORB descriptors.
std::vector<std::vector<float>> texton_samples(const cv::Mat& bgr, int stride);
std::vector<OrbDescriptor> orb_descriptors(const cv::Mat& bgr, int max_keypoints, std::vector<cv::Point>* where = nullptr);

}  // namespace curio::features
