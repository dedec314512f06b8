// The end of a run (ALGORITHM.md §4, §7): label the whole map with the model
// learned on the path (Z_p), and measure it against the human ground truth and
// the batch labelling Z_b, in bits (MI) and normalised (NMI), per word (the
// pixels that carry a word) and per cell (each cell's most frequent label).
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/model/batch_learning.h"
#include "core/model/frozen_labeler.h"
#include "core/world/generative_world.h"

namespace curio {

// Ground-truth class of every word (kNoLabel where ignored) and of every cell.
struct GroundTruth {
  std::vector<TopicLabel> word_class;
  std::vector<TopicLabel> cell_class;
  int num_classes = 0;
  std::vector<std::int32_t> class_values;  // the label-image value of each class
};

// From a label image (CV_32SC1 of packed values, the map's size): each distinct
// value is a class; pixels equal to `ignore` are left out. Throws
// std::invalid_argument if sizes differ or there are more than 65534 classes.
GroundTruth ground_truth_from_labels(const CellWords& words, const cv::Mat& packed,
                                     std::optional<std::int32_t> ignore = std::nullopt);
GroundTruth ground_truth_from_world(const World& world);

struct Agreement {
  double mi_bits = 0, nmi = 0;
};

// What every run on these words is read beside, whatever its path.
struct ReferenceAgreement {
  std::optional<Agreement> random_truth_words;  // uniformly random labels: the floor
  // Z_b itself against the truth: what a path's model could reach at best with
  // these words and parameters — read every other number beside it.
  std::optional<Agreement> batch_truth_words, batch_truth_cells;
};

struct RunEvaluation : ReferenceAgreement {
  MapLabels map;                       // Z_p
  std::optional<Agreement> truth_words, truth_cells, batch_words, batch_cells;
  std::vector<int> colour_of_topic;    // topic → aligned class (truth, else batch), −1 if none
};

// Needs no Z_p, so it can be measured while the final labelling runs.
ReferenceAgreement reference_agreement(const CellWords& words, int num_topics, std::uint64_t seed,
                                       const GroundTruth* truth, const std::vector<TopicLabel>* batch);

RunEvaluation evaluate_run(const TopicWordModel& phi, const CellWords& words, const LabelingOptions& labelling,
                           std::uint64_t seed, const GroundTruth* truth, const std::vector<TopicLabel>* batch);
// The same from Z_p already computed (label_with_frozen_model(phi, words,
// labelling, seed)): the labelling is the expensive half and needs neither the
// truth nor Z_b, so it can be done early (while a walk goes on) and measured later.
// `references`: reference_agreement(words, num_topics, seed, truth, batch) if
// measured already, else measured here.
RunEvaluation evaluate_labelling(MapLabels zp, int num_topics, const CellWords& words, std::uint64_t seed,
                                 const GroundTruth* truth, const std::vector<TopicLabel>* batch,
                                 const ReferenceAgreement* references = nullptr);
// Only what Z_p agrees with (truth_* and batch_* set; no floor, ceiling or
// colours, and no copy of Z_p): what a checkpoint along a run reports.
RunEvaluation agreement_of_labelling(const MapLabels& zp, int num_topics, const CellWords& words,
                                     const GroundTruth* truth, const std::vector<TopicLabel>* batch);

// Z_b for these words and parameters, computed once and kept in `cache_dir`
// (no caching if empty) under a key of the words, parameters and seed.
std::vector<TopicLabel> batch_reference_labels(const std::shared_ptr<const CellWords>& words,
                                               const TopicModelParams& params, const BatchOptions& options,
                                               std::uint64_t seed, const std::string& cache_dir);

}  // namespace curio
