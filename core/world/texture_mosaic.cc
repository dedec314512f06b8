#include "core/world/texture_mosaic.h"

#include <stdexcept>

namespace curio {

TextureMosaic make_texture_mosaic(const std::vector<cv::Mat>& textures, WorldParams params, std::uint64_t seed) {
  if (textures.size() < 2 || textures.size() > 255) throw std::invalid_argument("a mosaic needs 2–255 textures");
  for (const auto& t : textures)
    if (t.empty() || t.type() != CV_8UC3) throw std::invalid_argument("mosaic textures must be non-empty 8-bit BGR");
  params.num_topics = static_cast<int>(textures.size());
  params.words_per_cell = 0;  // only the layout is needed
  params.vocab_size = 1;
  const World layout = sample_world(params, seed);
  TextureMosaic m;
  m.grid = layout.grid;
  m.cell_labels = layout.cell_topic;
  m.image.create(m.grid.height_px(), m.grid.width_px(), CV_8UC3);
  m.labels.create(m.grid.height_px(), m.grid.width_px(), CV_8UC1);
  for (int y = 0; y < m.grid.height_px(); ++y) {
    auto* pixel = m.image.ptr<cv::Vec3b>(y);
    auto* label = m.labels.ptr<std::uint8_t>(y);
    for (int x = 0; x < m.grid.width_px(); ++x) {
      const TopicLabel k = layout.cell_topic[m.grid.cell_of_pixel(x, y)];
      const cv::Mat& t = textures[k];
      pixel[x] = t.at<cv::Vec3b>(y % t.rows, x % t.cols);
      label[x] = static_cast<std::uint8_t>(k);
    }
  }
  return m;
}

}  // namespace curio
