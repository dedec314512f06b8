// A baseline for the visual-word benchmarks: the same ORB detector and texton
// filter bank as Curio, with each descriptor mapped to its exact nearest
// centre by OpenCV's brute-force matcher (cv::BFMatcher) — what a ROST-style
// pipeline gets from OpenCV without kernels of its own (ROST itself matches
// with FLANN, which is approximate). Used only as the same-run denominator
// of the search and extraction speeds.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/features/dictionaries.h"

namespace curio::bench {

// Nearest centre of each point (rows of points, CV_32F) among centres (rows, CV_32F) by L2.
std::vector<int> reference_nearest_l2(const cv::Mat& points, const cv::Mat& centres);
// Nearest centre of each descriptor (rows of 32 bytes) among centres by Hamming distance.
std::vector<int> reference_nearest_hamming(const cv::Mat& descriptors, const cv::Mat& centres);

// The word ids of a whole map — ORB words then texton words at every pixel —
// as Curio's extractor computes them, with the baseline's searches.
std::vector<int> reference_extract_words(const cv::Mat& bgr, const features::TextonDictionary& textons,
                                         const features::OrbDictionary& orb, int orb_keypoints);

}  // namespace curio::bench
