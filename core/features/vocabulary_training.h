// Training the visual vocabularies (`curio vocab`): k-means (k-means++ seeded)
// for texton centres, and k-majority — k-means under Hamming distance with a
// bitwise majority vote for the centres — for ORB. Seeded and reproducible.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "core/features/dictionaries.h"

namespace curio::features {

struct TextonTraining {
  int centres = 1000;
  int iterations = 15;
  std::size_t max_samples = 200'000;
  int stride = 2;  // pixel step when sampling responses
  std::uint64_t seed = 1;
};

struct OrbTraining {
  int centres = 5000;
  int iterations = 10;
  std::size_t max_samples = 200'000;
  int keypoints_per_image = 20'000;
  std::uint64_t seed = 1;
};

// Called with (stage, fraction done) — e.g. ("k-means", 0.4).
using TrainingProgress = std::function<void(const char*, double)>;

// Throws std::invalid_argument if there are fewer samples than centres.
TextonDictionary train_texton_dictionary(const std::vector<cv::Mat>& images, const TextonTraining& options,
                                         const TrainingProgress& progress = {});
OrbDictionary train_orb_dictionary(const std::vector<cv::Mat>& images, const OrbTraining& options,
                                   const TrainingProgress& progress = {});

}  // namespace curio::features
