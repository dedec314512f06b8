#include "core/features/word_extractor.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "core/features/nearest_centre.h"
#include "core/features/texton_filter_bank.h"
#include "core/features/vocabulary_training.h"
#include "core/image/gimp_pattern.h"
#include "core/image/map_image.h"
#include "core/io/checked_file.h"
#include "core/world/texture_mosaic.h"
#include "tests/core/test_data.h"
#include "tests/core/test_kernels.h"
#include "tests/lib/test_folder.h"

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
  const testing::TestFolder dir("dictionary");
  const std::string path = dir / "t.dict";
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

// Two extractions starting at once (two map uploads) are the process's first Lab
// conversions (CTest runs each test in a process of its own): OpenCV builds its
// tables then without a lock. Both must give the serial responses; under
// scripts/sanitize.sh, LeakSanitizer failed this test before the tables were
// built once (4.7 MB of lost tables; Hardening.UploadsInFlightAreCapped found it).
TEST(TextonFilterBank, FirstResponsesInTwoThreadsAtOnceAreTheSerialOnes) {
  const cv::Mat img = photo()(cv::Rect(0, 0, 120, 90)).clone();
  TextonWorkspace ws[2];
  std::vector<cv::Mat> parallel[2];
  {
    std::vector<std::thread> threads;
    for (int t = 0; t < 2; ++t)
      threads.emplace_back([&, t] { parallel[t] = texton_responses(img, 0, img.rows, ws[t]); });
    for (auto& th : threads) th.join();
  }
  TextonWorkspace serial_ws;
  const auto serial = texton_responses(img, 0, img.rows, serial_ws);
  for (int t = 0; t < 2; ++t)
    for (int d = 0; d < kTextonDims; ++d) {
      cv::Mat diff;
      cv::absdiff(parallel[t][d], serial[d], diff);
      double max = 0;
      cv::minMaxLoc(diff, nullptr, &max);
      EXPECT_EQ(max, 0.0) << "thread " << t << ", filter " << d;
    }
}

// Every vector kernel finds exactly the portable kernel's centres, and those
// are the true nearest ones.
class NearestCentreKernels : public ::testing::TestWithParam<simd::Kernel> {};

TEST_P(NearestCentreKernels, AgreeWithThePortableSearch) {
  const simd::Kernel kernel = GetParam();
  CURIO_SKIP_UNLESS_SUPPORTED(kernel);
  const auto samples = texton_samples(photo()(cv::Rect(0, 0, 64, 40)).clone(), 1);
  std::vector<std::vector<float>> norm(kTextonDims);
  std::vector<const float*> ptrs;
  const auto& t = dicts().textons;
  for (int d = 0; d < kTextonDims; ++d) {
    for (float v : samples[d]) norm[d].push_back((v - t.mean[d]) * t.inv_std[d]);
    ptrs.push_back(norm[d].data());
  }
  const auto search = t.search();
  const auto euclidean = [&](simd::Kernel k) {
    const simd::ScopedKernel scoped(k);
    std::vector<std::uint16_t> ids(norm[0].size());
    nearest_euclidean(search.view(), ptrs.data(), ids.size(), ids.data());
    return ids;
  };
  const auto fast = euclidean(kernel);
  EXPECT_EQ(fast, euclidean(simd::Kernel::kPortable));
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
  const auto hamming = [&](simd::Kernel k) {
    const simd::ScopedKernel scoped(k);
    std::vector<std::uint16_t> ids(desc.size());
    // 4999 centres: the portable search's last block of centres is partial.
    nearest_hamming(dicts().orb.centres.front().data(), 4999, desc.front().data(), desc.size(), ids.data());
    return ids;
  };
  EXPECT_EQ(hamming(kernel), hamming(simd::Kernel::kPortable));
}

// The whole extraction gives the same word ids on every kernel.
TEST_P(NearestCentreKernels, GiveTheSameWords) {
  const simd::Kernel kernel = GetParam();
  CURIO_SKIP_UNLESS_SUPPORTED(kernel);
  const auto words = [&](simd::Kernel k) {
    const simd::ScopedKernel scoped(k);
    std::vector<VocabId> ids;
    for (const Word& w : extract_words(photo()(cv::Rect(0, 0, 160, 120)).clone(), dicts().view(), {}).words)
      ids.push_back(w.vocab);
    return ids;
  };
  EXPECT_EQ(words(kernel), words(simd::Kernel::kPortable));
}

INSTANTIATE_TEST_SUITE_P(Kernels, NearestCentreKernels, testing::kVectorKernels, testing::kernel_param_name);

// A sum that lands exactly halfway between two floats in double but not in
// exact arithmetic: fmaf rounds it up, rounding the double sum would round it
// down to even. The portable search computes in double where the target has
// no FMA instruction, so it must notice and redo such sums; every kernel must
// then prefer centre 0 (a tie, lower index) over centre 1.
TEST(NearestCentre, HalfwaySumsRoundAsFmaDoes) {
  constexpr int D = 17;
  const float a = 1.0f + 2040 * 0x1p-23f, b = 1.0f - 4079 * 0x1p-24f;
  const float x0 = a * 0x1p-24f;  // x0·b = 2^-24 + 67448·2^-71: above the tie by less than double's half ulp
  std::vector<float> neg2(2 * D, 0.0f), norms = {1.0f + 0x1p-23f, 1.0f};
  neg2[D] = b;  // centre 1: 1 + x0·b rounded once is 1 + 2^-23, equal to centre 0
  ASSERT_EQ(std::fmaf(x0, b, 1.0f), 1.0f + 0x1p-23f);
  ASSERT_EQ(static_cast<float>(static_cast<double>(x0) * b + 1.0), 1.0f);  // double rounding differs
  std::vector<std::vector<float>> dims(D, std::vector<float>(20, 0.0f));
  dims[0].assign(20, x0);
  std::vector<const float*> ptrs;
  for (const auto& d : dims) ptrs.push_back(d.data());
  for (simd::Kernel k : simd::supported_kernels()) {
    const simd::ScopedKernel scoped(k);
    std::vector<std::uint16_t> ids(20, 9);
    nearest_euclidean({2, D, neg2.data(), norms.data()}, ptrs.data(), ids.size(), ids.data());
    EXPECT_EQ(ids, std::vector<std::uint16_t>(20, 0)) << simd::kernel_name(k);
  }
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
