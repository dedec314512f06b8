// Realistic maps with known labels: a terrain layout drawn from the paper's
// generative process (Fig. 2), each region filled with a real texture
// photograph. The label image is exact by construction.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/world/generative_world.h"

namespace curio {

struct TextureMosaic {
  cv::Mat image;   // CV_8UC3
  cv::Mat labels;  // CV_8UC1, texture index per pixel
  std::vector<TopicLabel> cell_labels;
  CellGrid grid;
};

// Layout from sample_world(params) with params.num_topics = textures.size();
// textures are tiled (they are tileable patterns) across their regions.
TextureMosaic make_texture_mosaic(const std::vector<cv::Mat>& textures, WorldParams params, std::uint64_t seed);

}  // namespace curio
