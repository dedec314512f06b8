#include "core/features/dense_orb.h"

#include <cstring>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace curio::features {
namespace {

constexpr int kPatch = 31, kHalfPatch = kPatch / 2;
constexpr int kOrbBandRows = 256;  // grid rows per band are those whose y falls in one band of pixels

// First moments of a disc, as correlation kernels: Σ u·I and Σ v·I around a pixel.
std::pair<cv::Mat, cv::Mat> moment_kernels() {
  cv::Mat mu(kPatch, kPatch, CV_32F, cv::Scalar(0)), mv(kPatch, kPatch, CV_32F, cv::Scalar(0));
  for (int v = -kHalfPatch; v <= kHalfPatch; ++v)
    for (int u = -kHalfPatch; u <= kHalfPatch; ++u)
      if (u * u + v * v <= kHalfPatch * kHalfPatch + kHalfPatch) {  // the disc ORB's u_max table traces
        mu.at<float>(v + kHalfPatch, u + kHalfPatch) = static_cast<float>(u);
        mv.at<float>(v + kHalfPatch, u + kHalfPatch) = static_cast<float>(v);
      }
  return {mu, mv};
}

cv::Mat angles_of(const cv::Mat& grey) {
  static const auto kernels = moment_kernels();
  cv::Mat image, m10, m01;
  grey.convertTo(image, CV_32F);
  cv::filter2D(image, m10, CV_32F, kernels.first, {-1, -1}, 0, cv::BORDER_REFLECT_101);
  cv::filter2D(image, m01, CV_32F, kernels.second, {-1, -1}, 0, cv::BORDER_REFLECT_101);
  cv::Mat angle(grey.size(), CV_32F);
  for (int y = 0; y < grey.rows; ++y) {
    const float *a = m10.ptr<float>(y), *b = m01.ptr<float>(y);
    float* out = angle.ptr<float>(y);
    for (int x = 0; x < grey.cols; ++x) out[x] = cv::fastAtan2(b[x], a[x]);
  }
  return angle;
}

}  // namespace

cv::Mat intensity_centroid_angles(const cv::Mat& grey) {
  if (grey.empty() || grey.type() != CV_8UC1) throw std::invalid_argument("intensity_centroid_angles needs 8-bit grey");
  return angles_of(grey);
}

std::vector<OrbDescriptor> dense_orb_descriptors(const cv::Mat& grey, const DenseOrbGrid& grid,
                                                 std::vector<cv::Point>* where) {
  if (grey.empty() || grey.type() != CV_8UC1) throw std::invalid_argument("dense ORB needs an 8-bit grey image");
  if (grid.step < 1 || grid.step > 256)
    throw std::invalid_argument("the dense ORB step must be in [1, 256] px, got " + std::to_string(grid.step));
  if (grid.scales < 1 || grid.scales > 4)
    throw std::invalid_argument("dense ORB scales must be in [1, 4], got " + std::to_string(grid.scales));
  const int coarsest = 1 << (grid.scales - 1);
  // Enough mirrored margin for a rotated, blurred 31 px patch at the coarsest
  // scale, a multiple of it so halving stays aligned with the grid.
  const int margin = 32 * coarsest;
  cv::Mat padded;
  cv::copyMakeBorder(grey, padded, margin, margin, margin, margin, cv::BORDER_REFLECT_101);
  // ORB on single-level images: each scale is its own image, made here.
  auto orb = cv::ORB::create(1, 2.0f, 1, kPatch, 0, 2, cv::ORB::HARRIS_SCORE, kPatch, 20);

  std::vector<OrbDescriptor> out;
  if (where) where->clear();
  const int band = (kOrbBandRows / coarsest) * coarsest;
  for (int y0 = 0; y0 < grey.rows; y0 += band) {
    const int y1 = std::min(grey.rows, y0 + band);
    const int first_row = (y0 + grid.step - 1) / grid.step * grid.step;
    if (first_row >= y1) continue;
    // Padded rows [y0, y1 + 2·margin) hold the band and its margins.
    const cv::Mat crop = padded.rowRange(y0, y1 + 2 * margin);
    for (int scale = 1; scale <= coarsest; scale *= 2) {
      cv::Mat level;
      if (scale == 1)
        level = crop;
      else
        cv::resize(crop, level, {crop.cols / scale, crop.rows / scale}, 0, 0, cv::INTER_AREA);
      const cv::Mat angle = angles_of(level);
      std::vector<cv::KeyPoint> keypoints;
      std::vector<cv::Point> points;
      for (int y = first_row; y < y1; y += grid.step)
        for (int x = 0; x < grey.cols; x += grid.step) {
          const float lx = static_cast<float>(x + margin) / scale, ly = static_cast<float>(y - y0 + margin) / scale;
          const float a = angle.at<float>(cvRound(ly), cvRound(lx));
          keypoints.emplace_back(cv::Point2f(lx, ly), static_cast<float>(kPatch), a, 0.0f, 0,
                                 static_cast<int>(points.size()));
          points.push_back({x, y});
        }
      cv::Mat descriptors;
      orb->compute(level, keypoints, descriptors);
      if (static_cast<std::size_t>(descriptors.rows) != points.size())
        throw std::logic_error("dense ORB lost grid points at the border: the margin is too small");
      for (std::size_t i = 0; i < keypoints.size(); ++i) {
        OrbDescriptor d;
        std::memcpy(d.data(), descriptors.ptr(static_cast<int>(i)), sizeof d);
        out.push_back(d);
        if (where) where->push_back(points[keypoints[i].class_id]);
      }
    }
  }
  return out;
}

}  // namespace curio::features
