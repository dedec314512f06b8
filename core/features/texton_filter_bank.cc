#include "core/features/texton_filter_bank.h"

#include <mutex>
#include <opencv2/imgproc.hpp>

namespace curio::features {
namespace {

// Odd kernel size covering ±4σ.
int kernel_size(double sigma) { return 2 * static_cast<int>(std::ceil(4 * sigma)) + 1; }

void blur(const cv::Mat& plane, cv::Mat& out, double sigma) {
  const int k = kernel_size(sigma);
  cv::GaussianBlur(plane, out, cv::Size(k, k), sigma, sigma, cv::BORDER_REFLECT_101);
}

// OpenCV 4.6 builds its BGR->Lab tables on the first conversion behind a plain
// bool, not a lock: two threads converting for the first time at once both build
// them, one set is lost (LeakSanitizer: 4.7 MB in 9 allocations, in a program of
// OpenCV calls alone), and a third thread can read tables still being written.
// One conversion under std::call_once builds them before any other can start.
void build_lab_tables_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    const cv::Mat pixel(1, 1, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
    cv::Mat lab;
    cv::cvtColor(pixel, lab, cv::COLOR_BGR2Lab);
  });
}

}  // namespace

const std::vector<cv::Mat>& texton_responses(const cv::Mat& bgr, int y0, int y1, TextonWorkspace& ws) {
  CV_Assert(bgr.type() == CV_8UC3 && y0 >= 0 && y1 <= bgr.rows && y0 < y1);
  // Work on the band plus margin; reflecting at a band edge that is not the
  // image edge never reaches the kept rows because the margin covers every kernel.
  const int top = std::max(0, y0 - kTextonMargin), bottom = std::min(bgr.rows, y1 + kTextonMargin);
  bgr.rowRange(top, bottom).convertTo(ws.band, CV_32F, 1.0 / 255.0);
  build_lab_tables_once();
  cv::cvtColor(ws.band, ws.lab, cv::COLOR_BGR2Lab);
  cv::split(ws.lab, ws.channels);

  int f = 0;
  for (double sigma : {1.0, 2.0, 4.0})
    for (const cv::Mat& c : ws.channels) blur(c, ws.full[f++], sigma);
  for (double sigma : {1.0, 2.0, 4.0, 8.0}) {
    blur(ws.channels[0], ws.smooth, sigma);
    cv::Laplacian(ws.smooth, ws.full[f++], CV_32F, 3, 1.0, 0.0, cv::BORDER_REFLECT_101);
  }
  for (double sigma : {2.0, 4.0}) {
    blur(ws.channels[0], ws.smooth, sigma);
    cv::Sobel(ws.smooth, ws.full[f++], CV_32F, 1, 0, 3, 1.0, 0.0, cv::BORDER_REFLECT_101);
    cv::Sobel(ws.smooth, ws.full[f++], CV_32F, 0, 1, 3, 1.0, 0.0, cv::BORDER_REFLECT_101);
  }
  const cv::Range keep(y0 - top, y1 - top);
  ws.responses.resize(kTextonDims);
  for (int d = 0; d < kTextonDims; ++d) ws.responses[d] = ws.full[d].rowRange(keep);
  return ws.responses;
}

}  // namespace curio::features
