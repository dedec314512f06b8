#include "tools/curio/label_image.h"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/model/frozen_labeler.h"
#include "core/render/palette.h"

namespace curio::cli {
namespace {

void write_png(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw std::runtime_error("could not write image '" + path + "'");
}

}  // namespace

void write_cell_colour_png(const std::string& path, const CellGrid& grid, std::span<const TopicLabel> cell_labels,
                           const std::vector<int>& colour_of) {
  cv::Mat image(grid.height_px(), grid.width_px(), CV_8UC3);
  for (int y = 0; y < grid.height_px(); ++y) {
    auto* row = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < grid.width_px(); ++x) {
      const TopicLabel z = cell_labels[grid.cell_of_pixel(x, y)];
      int colour = z == kNoLabel ? -1 : z;
      if (colour >= 0 && !colour_of.empty() && colour_of[colour] >= 0) colour = colour_of[colour];
      const Rgb c = label_colour(colour);
      row[x] = cv::Vec3b(c.b, c.g, c.r);
    }
  }
  write_png(path, image);
}

void write_cell_label_png(const std::string& path, const CellGrid& grid, std::span<const TopicLabel> cell_labels) {
  cv::Mat image(grid.height_px(), grid.width_px(), CV_8UC1);
  for (int y = 0; y < grid.height_px(); ++y) {
    auto* row = image.ptr<std::uint8_t>(y);
    for (int x = 0; x < grid.width_px(); ++x)
      row[x] = static_cast<std::uint8_t>(std::min<int>(cell_labels[grid.cell_of_pixel(x, y)], 255));
  }
  write_png(path, image);
}

}  // namespace curio::cli
