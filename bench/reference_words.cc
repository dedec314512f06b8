#include "bench/reference_words.h"

#include <algorithm>
#include <opencv2/features2d.hpp>

#include "core/features/texton_filter_bank.h"
#include "core/features/word_extractor.h"

namespace curio::bench {
namespace {

constexpr int kBandRows = 256;  // as the extractor's bands

std::vector<int> nearest(const cv::Mat& queries, const cv::Mat& centres, int norm) {
  cv::BFMatcher matcher(norm);
  std::vector<cv::DMatch> matches;
  matcher.match(queries, centres, matches);
  std::vector<int> out(matches.size());
  for (const cv::DMatch& m : matches) out[m.queryIdx] = m.trainIdx;
  return out;
}

cv::Mat rows_of(const std::vector<features::OrbDescriptor>& d) {
  return cv::Mat(static_cast<int>(d.size()), 32, CV_8U, const_cast<features::OrbDescriptor*>(d.data())).clone();
}

}  // namespace

std::vector<int> reference_nearest_l2(const cv::Mat& points, const cv::Mat& centres) {
  return nearest(points, centres, cv::NORM_L2);
}

std::vector<int> reference_nearest_hamming(const cv::Mat& descriptors, const cv::Mat& centres) {
  return nearest(descriptors, centres, cv::NORM_HAMMING);
}

std::vector<int> reference_extract_words(const cv::Mat& bgr, const features::TextonDictionary& textons,
                                         const features::OrbDictionary& orb, int orb_keypoints) {
  std::vector<int> words = reference_nearest_hamming(rows_of(features::orb_descriptors(bgr, orb_keypoints)),
                                                     rows_of(orb.centres));
  const cv::Mat centres(textons.size(), textons.dims, CV_32F, const_cast<float*>(textons.centres.data()));
  features::TextonWorkspace ws;
  for (int y0 = 0; y0 < bgr.rows; y0 += kBandRows) {
    const int y1 = std::min(bgr.rows, y0 + kBandRows);
    const auto& planes = features::texton_responses(bgr, y0, y1, ws);
    cv::Mat points((y1 - y0) * bgr.cols, textons.dims, CV_32F);
    for (int y = y0; y < y1; ++y)
      for (int d = 0; d < textons.dims; ++d) {
        const float* row = planes[d].ptr<float>(y - y0);
        for (int x = 0; x < bgr.cols; ++x)
          points.at<float>((y - y0) * bgr.cols + x, d) = (row[x] - textons.mean[d]) * textons.inv_std[d];
      }
    const std::vector<int> ids = reference_nearest_l2(points, centres);
    words.insert(words.end(), ids.begin(), ids.end());
  }
  return words;
}

}  // namespace curio::bench
