#include "core/features/word_extractor.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgproc.hpp>

#include "core/features/nearest_centre.h"
#include "core/features/texton_filter_bank.h"
#include "core/features/vocabulary_training.h"
#include "core/image/gimp_pattern.h"
#include "core/image/map_image.h"
#include "core/io/checked_file.h"
#include "core/world/texture_mosaic.h"
#include "tests/core/test_data.h"

namespace curio::features {
namespace {

struct Dicts {
  TextonDictionary textons = load_texton_dictionary(testing::texton_dictionary());
  OrbDictionary orb = load_orb_dictionary(testing::orb_dictionary());
  Dictionaries view() const { return {&textons, &orb}; }
};

const Dicts& dicts() {
  static const Dicts d;
  return d;
}

cv::Mat photo() { return load_map_image(testing::fetched("photos/coffee.png")).bgr; }

TEST(Dictionaries, CommittedDictionariesHaveThePapersSizes) {
  EXPECT_EQ(dicts().textons.size(), 1000);
  EXPECT_EQ(dicts().textons.dims, kTextonDims);
  EXPECT_EQ(dicts().orb.size(), 5000);
  EXPECT_NE(dicts().textons.provenance.find("astronaut.png"), std::string::npos);
}

TEST(Dictionaries, RoundTripAndRejectCorruption) {
  const std::string path = ::testing::TempDir() + "/t.dict";
  save_texton_dictionary(path, dicts().textons);
  const TextonDictionary back = load_texton_dictionary(path);
  EXPECT_EQ(back.centres, dicts().textons.centres);
  EXPECT_EQ(back.mean, dicts().textons.mean);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(400);
    f.put('\x7f');
  }
  EXPECT_THROW(load_texton_dictionary(path), DataFileError);
  EXPECT_THROW(load_orb_dictionary(path), DataFileError);  // wrong kind
}

TEST(WordExtractor, LayoutGivesEachExtractorItsOwnIds) {
  WordExtractorConfig config;
  config.hue = config.intensity = true;
  const VocabularyLayout layout = vocabulary_layout(config, dicts().view());
  ASSERT_EQ(layout.blocks.size(), 4u);
  EXPECT_EQ(layout.find("orb")->begin, 0u);
  EXPECT_EQ(layout.find("texton")->begin, 5000u);
  EXPECT_EQ(layout.find("hue")->begin, 6000u);
  EXPECT_EQ(layout.find("intensity")->begin, 6036u);
  EXPECT_EQ(layout.size(), 6052u);
  const cv::Mat img = photo()(cv::Rect(0, 0, 160, 120)).clone();
  const auto words = extract_words(img, dicts().view(), config);
  std::vector<std::size_t> per_block(4, 0);
  for (const Word& w : words.words) {
    ASSERT_LT(w.vocab, layout.size());
    ASSERT_GE(w.x, 0);
    ASSERT_LT(w.x, img.cols);
    ASSERT_LT(w.y, img.rows);
    for (std::size_t b = 0; b < 4; ++b)
      if (w.vocab >= layout.blocks[b].begin && w.vocab < layout.blocks[b].begin + layout.blocks[b].size) ++per_block[b];
  }
  for (std::size_t b = 0; b < 4; ++b) EXPECT_GT(per_block[b], 0u) << layout.blocks[b].name;
  EXPECT_EQ(per_block[1], 160u * 120u);  // a texton word at every pixel
}

TEST(WordExtractor, EachExtractorCanBeTurnedOff) {
  const cv::Mat img = photo()(cv::Rect(0, 0, 128, 96)).clone();
  WordExtractorConfig config;
  config.orb = false;
  config.texton_stride = 2;
  const auto words = extract_words(img, {&dicts().textons, nullptr}, config);
  EXPECT_EQ(words.layout.size(), 1000u);
  EXPECT_EQ(words.words.size(), 64u * 48u);
  config.textons = false;
  EXPECT_THROW(extract_words(img, dicts().view(), config), std::invalid_argument);  // nothing enabled
  config.orb = true;
  EXPECT_THROW(extract_words(img, {&dicts().textons, nullptr}, config), std::invalid_argument);  // no ORB dictionary
}

TEST(WordExtractor, WordsAreDeterministic) {
  const cv::Mat img = photo();
  const auto a = extract_words(img, dicts().view(), {});
  const auto b = extract_words(img, dicts().view(), {});
  ASSERT_EQ(a.words.size(), b.words.size());
  for (std::size_t i = 0; i < a.words.size(); ++i) {
    ASSERT_EQ(a.words[i].vocab, b.words[i].vocab) << i;
    ASSERT_EQ(a.words[i].x, b.words[i].x);
    ASSERT_EQ(a.words[i].y, b.words[i].y);
  }
}

TEST(TextonFilterBank, BandsEqualTheWholeImage) {
  const cv::Mat img = photo()(cv::Rect(0, 0, 200, 300)).clone();
  TextonWorkspace whole_ws, band_ws;
  const auto whole = texton_responses(img, 0, img.rows, whole_ws);
  const auto band = texton_responses(img, 100, 180, band_ws);
  for (int d = 0; d < kTextonDims; ++d) {
    cv::Mat diff;
    cv::absdiff(whole[d].rowRange(100, 180), band[d], diff);
    double max = 0;
    cv::minMaxLoc(diff, nullptr, &max);
    EXPECT_EQ(max, 0.0) << "filter " << d;
  }
}

TEST(NearestCentre, VectorAndPortableSearchesAgree) {
  if (!vector_search_available()) GTEST_SKIP() << "no AVX-512";
  const auto samples = texton_samples(photo()(cv::Rect(0, 0, 64, 40)).clone(), 1);
  std::vector<std::vector<float>> norm(kTextonDims);
  std::vector<const float*> ptrs;
  const auto& t = dicts().textons;
  for (int d = 0; d < kTextonDims; ++d) {
    for (float v : samples[d]) norm[d].push_back((v - t.mean[d]) * t.inv_std[d]);
    ptrs.push_back(norm[d].data());
  }
  const auto search = t.search();
  std::vector<std::uint16_t> fast(norm[0].size()), slow(norm[0].size());
  nearest_euclidean(search.view(), ptrs.data(), fast.size(), fast.data());
  nearest_euclidean_portable(search.view(), ptrs.data(), slow.size(), slow.data());
  EXPECT_EQ(fast, slow);
  // And both are the true nearest centre (checked in double precision where not a near tie).
  int checked = 0;
  for (std::size_t i = 0; i < fast.size(); i += 37, ++checked) {
    double best = 1e300, second = 1e300;
    int arg = -1;
    for (int j = 0; j < t.size(); ++j) {
      double s = 0;
      for (int d = 0; d < kTextonDims; ++d) {
        const double diff = norm[d][i] - t.centres[j * kTextonDims + d];
        s += diff * diff;
      }
      if (s < best) {
        second = best;
        best = s;
        arg = j;
      } else if (s < second) {
        second = s;
      }
    }
    if (second - best > 1e-3 * (1 + best)) {
      EXPECT_EQ(fast[i], arg) << "point " << i;
    }
  }
  EXPECT_GT(checked, 10);

  const auto desc = orb_descriptors(photo(), 300);
  std::vector<std::uint16_t> h_fast(desc.size()), h_slow(desc.size());
  nearest_hamming(dicts().orb.centres.front().data(), 5000, desc.front().data(), desc.size(), h_fast.data());
  nearest_hamming_portable(dicts().orb.centres.front().data(), 5000, desc.front().data(), desc.size(), h_slow.data());
  EXPECT_EQ(h_fast, h_slow);
}

TEST(VocabularyTraining, IsReproducibleFromItsSeed) {
  const std::vector<cv::Mat> images = {photo()(cv::Rect(0, 0, 120, 100)).clone()};
  TextonTraining t;
  t.centres = 16;
  t.iterations = 5;
  t.max_samples = 4000;
  const auto a = train_texton_dictionary(images, t);
  const auto b = train_texton_dictionary(images, t);
  t.seed = 2;
  const auto c = train_texton_dictionary(images, t);
  EXPECT_EQ(a.centres, b.centres);
  EXPECT_NE(a.centres, c.centres);
  EXPECT_EQ(a.size(), 16);
  OrbTraining o;
  o.centres = 8;
  o.iterations = 3;
  o.keypoints_per_image = 500;
  const auto oa = train_orb_dictionary({photo()}, o), ob = train_orb_dictionary({photo()}, o);
  EXPECT_EQ(oa.centres, ob.centres);
  t.centres = 100000;
  EXPECT_THROW(train_texton_dictionary(images, t), std::invalid_argument);
}

}  // namespace
}  // namespace curio::features
