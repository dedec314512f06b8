// Reading GIMP pattern files (.pat): small tileable texture photographs that
// Debian's gimp-data ships, used to build texture mosaics with exact labels.
// Format: big-endian header (header size, version 1, width, height, bytes per
// pixel 1–4, "GPAT", UTF-8 name) followed by the raw pixels.
#pragma once

#include <opencv2/core.hpp>
#include <span>
#include <string>

namespace curio {

// Returns an 8-bit BGR image; throws MapImageError (corrupt) on a bad file.
cv::Mat decode_gimp_pattern(std::span<const unsigned char> bytes);
cv::Mat load_gimp_pattern(const std::string& path);

}  // namespace curio
