// Words on a real texture mosaic: different textures give clearly different
// word histograms, and the topic model in batch recovers the regions.
#include "core/world/texture_mosaic.h"

#include <gtest/gtest.h>

#include "core/eval/mutual_information.h"
#include "core/features/word_extractor.h"
#include "core/image/gimp_pattern.h"
#include "core/model/batch_learning.h"
#include "tests/core/test_data.h"

namespace curio {
namespace {

TextureMosaic mosaic(std::uint64_t seed) {
  std::vector<cv::Mat> textures;
  for (const char* name : {"Plant_leaves", "Wood_walnut", "Stone_granite1", "Water_ice"})
    textures.push_back(load_gimp_pattern(testing::fetched(std::string("textures/") + name + ".pat")));
  WorldParams p;
  p.cols = p.rows = 48;
  p.cell_px = 16;
  p.alpha = 0.01;
  return make_texture_mosaic(textures, p, seed);
}

struct MosaicWords {
  TextureMosaic map;
  std::shared_ptr<CellWords> words;
  std::vector<TopicLabel> truth;  // per word
};

MosaicWords mosaic_words(std::uint64_t seed) {
  static const auto textons = features::load_texton_dictionary(testing::texton_dictionary());
  static const auto orb = features::load_orb_dictionary(testing::orb_dictionary());
  MosaicWords m{mosaic(seed), nullptr, {}};
  const auto extracted = features::extract_words(m.map.image, {&textons, &orb}, {});
  m.words = std::make_shared<CellWords>(m.map.grid, extracted.words, extracted.layout.size());
  for (std::uint32_t i = 0; i < m.words->num_words(); ++i)
    m.truth.push_back(m.map.labels.at<std::uint8_t>(m.words->y(i), m.words->x(i)));
  return m;
}

TEST(TextureMosaic, LabelsAreExactAndEveryTextureAppears) {
  const TextureMosaic m = mosaic(1);
  EXPECT_EQ(m.image.size(), cv::Size(768, 768));
  std::vector<int> seen(4, 0);
  for (CellId c = 0; c < m.grid.num_cells(); ++c) {
    const CellCoord at = m.grid.coord(c);
    EXPECT_EQ(m.labels.at<std::uint8_t>(at.row * 16 + 5, at.col * 16 + 9), m.cell_labels[c]);
    ++seen[m.cell_labels[c]];
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(seen[k], 0) << "texture " << k;
}

TEST(TextureMosaic, DifferentTexturesHaveClearlyDifferentWordHistograms) {
  const MosaicWords m = mosaic_words(2);
  const std::size_t V = m.words->vocab_size();
  // Mean normalised word histogram of each texture's cells, and each cell's L1
  // distance to its own texture's mean versus the nearest other texture's.
  std::vector<std::vector<double>> mean(4, std::vector<double>(V, 0.0));
  std::vector<int> cells(4, 0);
  const auto histogram = [&](CellId c) {
    std::vector<double> h(V, 0.0);
    for (VocabId v : m.words->vocab_of(c)) h[v] += 1.0 / m.words->count(c);
    return h;
  };
  for (CellId c = 0; c < m.words->num_cells(); ++c) {
    const auto h = histogram(c);
    const int k = m.map.cell_labels[c];
    ++cells[k];
    for (std::size_t v = 0; v < V; ++v) mean[k][v] += h[v];
  }
  for (int k = 0; k < 4; ++k)
    for (auto& x : mean[k]) x /= std::max(1, cells[k]);
  int closer_to_own = 0, total = 0;
  for (CellId c = 0; c < m.words->num_cells(); c += 3) {
    const auto h = histogram(c);
    std::vector<double> l1(4, 0.0);
    for (int k = 0; k < 4; ++k)
      for (std::size_t v = 0; v < V; ++v) l1[k] += std::abs(h[v] - mean[k][v]);
    const int own = m.map.cell_labels[c];
    double other = 1e9;
    for (int k = 0; k < 4; ++k)
      if (k != own) other = std::min(other, l1[k]);
    closer_to_own += l1[own] < other;
    ++total;
  }
  EXPECT_GT(static_cast<double>(closer_to_own) / total, 0.9);
}

// Five topics for four textures: filter responses that straddle a border
// between two textures form a word distribution of their own, and a spare topic
// keeps it from forcing two small textures to share one.
TEST(TextureMosaic, BatchTopicModelRecoversTheRegions) {
  for (std::uint64_t seed : {3u, 4u, 5u}) {
    const MosaicWords m = mosaic_words(seed);
    TopicModelParams params;
    params.num_topics = 5;
    // This checks the words, so it keeps the labelling start it was written
    // with. On these mosaics uniform initial labels do worse in batch (seeds
    // 3, 4, 5: NMI 0.45, 0.63, 0.63 and MI 0.79, 1.11, 1.22 bits, against
    // 0.63, 0.68, 0.71 and 1.00, 1.20, 1.28 sequential): docs/reproduction.md.
    params.initialisation = Initialisation::kSequential;
    TopicModel model(m.words, params, seed);
    BatchOptions options;
    options.max_sweeps = 100;
    options.tolerance = 0;
    learn_batch(model, options);
    const auto agreement = compare_labellings(model.labels(), std::span<const TopicLabel>(m.truth));
    EXPECT_GE(agreement.nmi, 0.6) << "seed " << seed;
  }
}

}  // namespace
}  // namespace curio
