// The 17-filter texton bank of Winn, Criminisi & Minka (2005) on the Lab image,
// so colour is part of the texture: Gaussians (σ = 1, 2, 4) on L, a and b;
// Laplacians of Gaussian (σ = 1, 2, 4, 8) on L; x and y derivatives of
// Gaussians (σ = 2, 4) on L.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace curio::features {

inline constexpr int kTextonDims = 17;
// Rows of context a band needs above and below so banded filtering equals
// filtering the whole image (the widest kernel's radius plus the derivative's).
inline constexpr int kTextonMargin = 36;

// Buffers reused from band to band: allocating them afresh for every band
// costs more in page faults than the filtering itself.
struct TextonWorkspace {
  cv::Mat band, lab, channels[3], smooth, scratch;
  cv::Mat full[kTextonDims];        // band-with-margin responses
  std::vector<cv::Mat> responses;   // views of the kept rows
};

// Responses for rows [y0, y1) of a BGR 8-bit image, one CV_32F plane per filter,
// each (y1 − y0) × width; views into the workspace, valid until its next use.
// Bands give the same values as the whole image.
const std::vector<cv::Mat>& texton_responses(const cv::Mat& bgr, int y0, int y1, TextonWorkspace& ws);

}  // namespace curio::features
