#include "core/features/dense_orb.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/features/word_extractor.h"
#include "core/image/map_image.h"
#include "tests/core/test_data.h"

namespace curio::features {
namespace {

cv::Mat grey_photo() {
  cv::Mat grey;
  cv::cvtColor(load_map_image(testing::fetched("photos/coffee.png")).bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

int hamming(const OrbDescriptor& a, const OrbDescriptor& b) {
  int d = 0;
  for (int i = 0; i < 4; ++i) d += std::popcount(a[i] ^ b[i]);
  return d;
}

double angle_gap(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360 - d);
}

TEST(DenseOrb, OneDescriptorPerGridPointAndScaleCoveringTheBorders) {
  const cv::Mat grey = grey_photo()(cv::Rect(0, 0, 301, 203)).clone();
  std::vector<cv::Point> where;
  const auto d = dense_orb_descriptors(grey, {7, 2}, &where);
  const std::size_t per_scale = static_cast<std::size_t>((301 + 6) / 7) * ((203 + 6) / 7);
  ASSERT_EQ(d.size(), 2 * per_scale);
  ASSERT_EQ(where.size(), d.size());
  std::vector<std::pair<int, int>> seen;
  for (const auto& p : where) {
    EXPECT_EQ(p.x % 7, 0);
    EXPECT_EQ(p.y % 7, 0);
    EXPECT_TRUE(p.x >= 0 && p.x < 301 && p.y >= 0 && p.y < 203);
    seen.push_back({p.x, p.y});
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::unique(seen.begin(), seen.end()) - seen.begin(), static_cast<long>(per_scale));
  EXPECT_EQ(d, dense_orb_descriptors(grey, {7, 2}));  // deterministic
  EXPECT_THROW(dense_orb_descriptors(grey, {0, 1}), std::invalid_argument);
  EXPECT_THROW(dense_orb_descriptors(grey, {4, 5}), std::invalid_argument);
}

// Orientation as ORB's own: on the keypoints ORB detects at full resolution,
// the intensity-centroid angle here agrees with the one ORB gave them.
TEST(DenseOrb, OrientationAgreesWithOrbsOwn) {
  const cv::Mat grey = grey_photo();
  auto orb = cv::ORB::create(2000, 1.2f, 1, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20);
  std::vector<cv::KeyPoint> keypoints;
  orb->detect(grey, keypoints);
  ASSERT_GT(keypoints.size(), 500u);
  const cv::Mat angle = intensity_centroid_angles(grey);
  std::vector<double> gaps;
  for (const auto& k : keypoints) gaps.push_back(angle_gap(angle.at<float>(cvRound(k.pt.y), cvRound(k.pt.x)), k.angle));
  std::sort(gaps.begin(), gaps.end());
  EXPECT_LT(gaps[gaps.size() / 2], 1.0);       // median
  EXPECT_LT(gaps[gaps.size() * 9 / 10], 5.0);  // 90th percentile
}

// Oriented descriptors survive a rotation: a quarter turn of the map moves
// grid point (x, y) to (H−1−y, x), and its descriptor stays close — far closer
// than the ~128 bits between unrelated descriptors.
TEST(DenseOrb, DescriptorsAreRotationInvariant) {
  const cv::Mat grey = grey_photo()(cv::Rect(100, 50, 257, 257)).clone();  // odd size: the grid maps onto itself
  cv::Mat turned;
  cv::rotate(grey, turned, cv::ROTATE_90_CLOCKWISE);
  std::vector<cv::Point> a_at, b_at;
  const auto a = dense_orb_descriptors(grey, {8, 1}, &a_at);
  const auto b = dense_orb_descriptors(turned, {8, 1}, &b_at);
  std::map<std::pair<int, int>, std::size_t> index_b;
  for (std::size_t i = 0; i < b_at.size(); ++i) index_b[{b_at[i].x, b_at[i].y}] = i;
  std::vector<int> same_point, other_point;
  for (std::size_t i = 0; i < a_at.size(); ++i) {
    const auto it = index_b.find({256 - a_at[i].y, a_at[i].x});
    ASSERT_NE(it, index_b.end());
    // Interior points only: at the border the mirrored padding does not turn with the map.
    if (a_at[i].x < 32 || a_at[i].y < 32 || a_at[i].x > 224 || a_at[i].y > 224) continue;
    same_point.push_back(hamming(a[i], b[it->second]));
    other_point.push_back(hamming(a[i], b[(it->second + 97) % b.size()]));
  }
  std::sort(same_point.begin(), same_point.end());
  std::sort(other_point.begin(), other_point.end());
  EXPECT_LT(same_point[same_point.size() / 2], 30);
  EXPECT_GT(other_point[other_point.size() / 2], 80);
}

TEST(DenseOrb, ExtractorAddsGridWordsToTheFastOnes) {
  const cv::Mat bgr = load_map_image(testing::fetched("photos/coffee.png")).bgr;
  const OrbDictionary orb = load_orb_dictionary(testing::orb_dictionary());
  WordExtractorConfig config;
  config.textons = false;
  const auto sparse = extract_words(bgr, {nullptr, &orb}, config);
  config.orb_dense_step = 5;
  const auto dense = extract_words(bgr, {nullptr, &orb}, config);
  const std::size_t grid = static_cast<std::size_t>((bgr.cols + 4) / 5) * ((bgr.rows + 4) / 5);
  EXPECT_EQ(dense.words.size(), sparse.words.size() + grid);
  EXPECT_EQ(dense.layout.size(), sparse.layout.size());  // same ORB vocabulary
  for (const auto& w : dense.words) EXPECT_LT(w.vocab, 5000u);
  config.orb_dense_step = -1;
  EXPECT_THROW(extract_words(bgr, {nullptr, &orb}, config), std::invalid_argument);
}

}  // namespace
}  // namespace curio::features
