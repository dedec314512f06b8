#include "core/explore/run_evaluation.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "core/eval/mutual_information.h"
#include "core/eval/topic_alignment.h"
#include "core/io/checked_file.h"

namespace curio {
namespace {

Agreement agree(std::span<const TopicLabel> a, std::span<const TopicLabel> b) {
  const auto r = compare_labellings(a, b);
  return {r.mutual_information, r.nmi};
}

}  // namespace

GroundTruth ground_truth_from_labels(const CellWords& words, const cv::Mat& packed, std::optional<std::int32_t> ignore) {
  if (packed.type() != CV_32SC1) throw std::invalid_argument("label image must be packed CV_32SC1");
  if (packed.cols != words.grid().width_px() || packed.rows != words.grid().height_px())
    throw std::invalid_argument("the label image is " + std::to_string(packed.cols) + "x" + std::to_string(packed.rows) +
                                " but the map is " + std::to_string(words.grid().width_px()) + "x" +
                                std::to_string(words.grid().height_px()) + ": upload a label image of the map's size");
  GroundTruth t;
  std::map<std::int32_t, TopicLabel> classes;
  t.word_class.resize(words.num_words());
  for (std::uint32_t i = 0; i < words.num_words(); ++i) {
    const std::int32_t v = packed.at<std::int32_t>(words.y(i), words.x(i));
    if (ignore && v == *ignore) {
      t.word_class[i] = kNoLabel;
      continue;
    }
    auto [it, added] = classes.try_emplace(v, static_cast<TopicLabel>(classes.size()));
    if (classes.size() >= kNoLabel) throw std::invalid_argument("the label image has too many distinct values (> 65534)");
    t.word_class[i] = it->second;
  }
  t.num_classes = static_cast<int>(classes.size());
  t.class_values.resize(classes.size());
  for (const auto& [value, index] : classes) t.class_values[index] = value;
  t.cell_class = cell_majority_labels(words, t.word_class, std::max(1, t.num_classes));
  return t;
}

GroundTruth ground_truth_from_world(const World& world) {
  GroundTruth t;
  t.word_class = world.word_topic;
  t.num_classes = world.params.num_topics;
  for (int k = 0; k < t.num_classes; ++k) t.class_values.push_back(k);
  t.cell_class = world.cell_topic;
  return t;
}

RunEvaluation evaluate_run(const TopicWordModel& phi, const CellWords& words, const LabelingOptions& labelling,
                           std::uint64_t seed, const GroundTruth* truth, const std::vector<TopicLabel>* batch) {
  return evaluate_labelling(label_with_frozen_model(phi, words, labelling, seed), phi.num_topics, words, seed, truth,
                            batch);
}

RunEvaluation agreement_of_labelling(const MapLabels& zp_labels, int num_topics, const CellWords& words,
                                     const GroundTruth* truth, const std::vector<TopicLabel>* batch) {
  RunEvaluation e;
  const std::span<const TopicLabel> zp(zp_labels.word_labels), zp_cells(zp_labels.cell_labels);
  if (truth) {
    e.truth_words = agree(zp, truth->word_class);
    e.truth_cells = agree(zp_cells, truth->cell_class);
  }
  if (batch) {
    e.batch_words = agree(zp, *batch);
    e.batch_cells = agree(zp_cells, cell_majority_labels(words, *batch, num_topics));
  }
  return e;
}

ReferenceAgreement reference_agreement(const CellWords& words, int num_topics, std::uint64_t seed,
                                       const GroundTruth* truth, const std::vector<TopicLabel>* batch) {
  ReferenceAgreement r;
  if (!truth) return r;
  Rng rng(seed ^ 0xabcdefULL);
  std::vector<TopicLabel> random(words.num_words());
  for (auto& z : random) z = static_cast<TopicLabel>(rng.below(num_topics));
  r.random_truth_words = agree(random, truth->word_class);
  if (batch) {
    r.batch_truth_words = agree(*batch, truth->word_class);
    r.batch_truth_cells = agree(cell_majority_labels(words, *batch, num_topics), truth->cell_class);
  }
  return r;
}

RunEvaluation evaluate_labelling(MapLabels zp_labels, int num_topics, const CellWords& words, std::uint64_t seed,
                                 const GroundTruth* truth, const std::vector<TopicLabel>* batch,
                                 const ReferenceAgreement* references) {
  RunEvaluation e = agreement_of_labelling(zp_labels, num_topics, words, truth, batch);
  static_cast<ReferenceAgreement&>(e) =
      references ? *references : reference_agreement(words, num_topics, seed, truth, batch);
  e.map = std::move(zp_labels);
  const std::span<const TopicLabel> zp(e.map.word_labels);
  if (truth) e.colour_of_topic = align_topics(zp, num_topics, truth->word_class, std::max(1, truth->num_classes));
  else if (batch) e.colour_of_topic = align_topics(zp, num_topics, *batch, num_topics);
  return e;
}

std::vector<TopicLabel> batch_reference_labels(const std::shared_ptr<const CellWords>& words,
                                               const TopicModelParams& params, const BatchOptions& options,
                                               std::uint64_t seed, const std::string& cache_dir) {
  // The key covers everything the labels depend on.
  std::vector<unsigned char> key_bytes;
  const auto vocab = words->vocab();
  for (VocabId v : vocab) append_u32(key_bytes, v);
  for (CellId c = 0; c <= words->num_cells(); ++c) append_u32(key_bytes, c < words->num_cells() ? words->begin(c) : 0);
  char key[128];
  std::snprintf(key, sizeof key, "%016llx-K%d-a%g-b%g-d%d-%s-%s-s%d-t%g-seed%llu",
                static_cast<unsigned long long>(fnv1a64(key_bytes.data(), key_bytes.size())), params.num_topics,
                params.alpha, params.beta, params.delta, to_string(params.shape).c_str(),
                to_string(params.initialisation).c_str(), options.max_sweeps, options.tolerance,
                static_cast<unsigned long long>(seed));
  const std::string path = cache_dir.empty() ? "" : cache_dir + "/zb-" + key + ".labels";
  if (!path.empty() && std::filesystem::exists(path)) {
    try {
      const CheckedFile f = load_checked_file(path, "curio-batch-labels", 1, words->num_words() * 2);
      if (f.payload.size() == words->num_words() * 2) {
        std::vector<TopicLabel> labels(words->num_words());
        for (std::size_t i = 0; i < labels.size(); ++i)
          labels[i] = read_u16(f.payload.data() + 2 * i);
        return labels;
      }
    } catch (const DataFileError&) {
      // A damaged cache entry is recomputed below and overwritten.
    }
  }
  TopicModel model(words, params, seed);
  learn_batch(model, options);
  std::vector<TopicLabel> labels(model.labels().begin(), model.labels().end());
  if (!path.empty()) {
    std::filesystem::create_directories(cache_dir);
    CheckedFile f;
    f.kind = "curio-batch-labels";
    f.fields = {{"words", std::to_string(labels.size())}, {"key", key}};
    for (TopicLabel z : labels) append_u16(f.payload, z);
    save_checked_file(path, f);
  }
  return labels;
}

}  // namespace curio
