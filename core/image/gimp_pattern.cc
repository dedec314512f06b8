#include "core/image/gimp_pattern.h"

#include <cstring>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/image/byte_order.h"
#include "core/image/map_image.h"

namespace curio {
namespace {

[[noreturn]] void bad(const std::string& why) {
  throw MapImageError(MapImageError::Kind::kCorrupt, "GIMP pattern: " + why);
}

}  // namespace

cv::Mat decode_gimp_pattern(std::span<const unsigned char> b) {
  if (b.size() < 24 || std::memcmp(b.data() + 20, "GPAT", 4) != 0) bad("missing GPAT magic");
  const std::uint32_t header = big_endian32(b.data()), version = big_endian32(b.data() + 4);
  const std::uint32_t w = big_endian32(b.data() + 8), h = big_endian32(b.data() + 12), bpp = big_endian32(b.data() + 16);
  if (version != 1) bad("unsupported version " + std::to_string(version));
  if (w == 0 || h == 0 || w > 8192 || h > 8192) bad("implausible size");
  if (bpp < 1 || bpp > 4) bad("bytes per pixel must be 1–4");
  if (header < 24 || header > b.size() || b.size() - header < static_cast<std::size_t>(w) * h * bpp)
    bad("pixel data is truncated");
  const int types[] = {CV_8UC1, CV_8UC2, CV_8UC3, CV_8UC4};
  const cv::Mat raw(static_cast<int>(h), static_cast<int>(w), types[bpp - 1], const_cast<unsigned char*>(b.data() + header));
  cv::Mat bgr;
  switch (bpp) {
    case 1: cv::cvtColor(raw, bgr, cv::COLOR_GRAY2BGR); break;
    case 2: {  // grey + alpha
      cv::Mat grey;
      cv::extractChannel(raw, grey, 0);
      cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
      break;
    }
    case 3: cv::cvtColor(raw, bgr, cv::COLOR_RGB2BGR); break;
    default: cv::cvtColor(raw, bgr, cv::COLOR_RGBA2BGR); break;
  }
  return bgr;
}

cv::Mat load_gimp_pattern(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapImageError(MapImageError::Kind::kUnreadable, "cannot open GIMP pattern '" + path + "'");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_gimp_pattern(bytes);
}

}  // namespace curio
