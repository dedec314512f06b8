#include "core/image/image_header.h"

#include <algorithm>
#include <cstring>

#include "core/image/byte_order.h"

namespace curio {
namespace {

std::optional<ImageHeader> png_header(std::span<const unsigned char> b, std::string& problem) {
  if (b.size() < 24 || std::memcmp(b.data() + 12, "IHDR", 4) != 0) {
    problem = "PNG header is cut short or has no IHDR chunk";
    return std::nullopt;
  }
  return ImageHeader{ImageFormat::kPng, big_endian32(b.data() + 16), big_endian32(b.data() + 20)};
}

std::optional<ImageHeader> jpeg_header(std::span<const unsigned char> b, std::string& problem) {
  std::size_t i = 2;
  while (i + 4 <= b.size()) {
    if (b[i] != 0xFF) {
      problem = "JPEG marker structure is corrupt";
      return std::nullopt;
    }
    const unsigned char marker = b[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {
      i += 2;
      continue;
    }
    const std::uint32_t length = big_endian16(b.data() + i + 2);
    if (length < 2) break;
    const bool start_of_frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (start_of_frame) {
      if (i + 9 > b.size()) break;
      return ImageHeader{ImageFormat::kJpeg, big_endian16(b.data() + i + 7), big_endian16(b.data() + i + 5)};
    }
    if (marker == 0xDA || marker == 0xD9) break;  // scan data before any frame header
    i += 2 + length;
  }
  problem = "JPEG has no frame header (file cut short or corrupt)";
  return std::nullopt;
}

std::optional<ImageHeader> tiff_header(std::span<const unsigned char> b, std::string& problem) {
  const bool little = b[0] == 'I';
  const auto u16 = [&](std::size_t at) -> std::uint32_t {
    return little ? (static_cast<std::uint32_t>(b[at + 1]) << 8 | b[at]) : big_endian16(b.data() + at);
  };
  const auto u32 = [&](std::size_t at) -> std::uint32_t {
    return little ? (u16(at + 2) << 16 | u16(at)) : big_endian32(b.data() + at);
  };
  if (b.size() < 8) {
    problem = "TIFF header is cut short";
    return std::nullopt;
  }
  const std::uint32_t ifd = u32(4);
  if (ifd < 8 || static_cast<std::size_t>(ifd) + 2 > b.size()) {
    problem = "TIFF directory offset points outside the file (truncated or corrupt)";
    return std::nullopt;
  }
  const std::uint32_t entries = u16(ifd);
  if (static_cast<std::size_t>(ifd) + 2 + 12ull * entries > b.size()) {
    problem = "TIFF directory runs past the end of the file (truncated)";
    return std::nullopt;
  }
  ImageHeader h{ImageFormat::kTiff, 0, 0};
  for (std::uint32_t e = 0; e < entries; ++e) {
    const std::size_t at = ifd + 2 + 12 * e;
    const std::uint32_t tag = u16(at), type = u16(at + 2);
    const std::uint32_t value = type == 3 ? u16(at + 8) : u32(at + 8);  // SHORT or LONG
    if (tag == 256) h.width = value;
    if (tag == 257) h.height = value;
  }
  return h;
}

}  // namespace

std::string to_string(ImageFormat f) {
  switch (f) {
    case ImageFormat::kPng: return "PNG";
    case ImageFormat::kJpeg: return "JPEG";
    case ImageFormat::kTiff: return "TIFF";
  }
  return "?";
}

std::optional<ImageHeader> read_image_header(std::span<const unsigned char> b, std::string& problem) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::optional<ImageHeader> h;
  if (b.size() >= 8 && std::memcmp(b.data(), kPng, 8) == 0) {
    h = png_header(b, problem);
  } else if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) {
    h = jpeg_header(b, problem);
  } else if (b.size() >= 4 && ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) ||
                               (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42))) {
    h = tiff_header(b, problem);
  } else {
    problem = "not a PNG, JPEG or TIFF file (unrecognised signature)";
    return std::nullopt;
  }
  if (h && (h->width == 0 || h->height == 0)) {
    problem = to_string(h->format) + " header declares a zero-sized image";
    return std::nullopt;
  }
  return h;
}

bool jpeg_has_end_marker(std::span<const unsigned char> b) {
  // Allow trailing padding after EOI, as some writers add.
  const std::size_t window = std::min<std::size_t>(b.size(), 4096);
  for (std::size_t i = b.size() - window; i + 1 < b.size(); ++i)
    if (b[i] == 0xFF && b[i + 1] == 0xD9) return true;
  return false;
}

std::string image_extent_problem(const ImageHeader& header, std::uint64_t file_bytes,
                                 std::span<const unsigned char> tail) {
  // 16-bit RGBA without compression is the most any pixel takes; metadata
  // (profiles, EXIF) gets a generous allowance on top.
  constexpr std::uint64_t kMetadataAllowance = std::uint64_t{4} << 20;
  const std::uint64_t most = std::uint64_t{header.width} * header.height * 8 + kMetadataAllowance;
  if (file_bytes > most)
    return "the file is " + std::to_string(file_bytes) + " bytes, more than a " + std::to_string(header.width) + "x" +
           std::to_string(header.height) + " image can hold (at most " + std::to_string(most) +
           "): it carries data beyond the image; upload the image file alone";
  if (header.format == ImageFormat::kPng) {
    static constexpr unsigned char kIend[] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    if (tail.size() < sizeof kIend || !std::equal(std::begin(kIend), std::end(kIend), tail.end() - sizeof kIend))
      return "the PNG does not end with its IEND chunk: the file is truncated or has data after the image; upload "
             "the complete file";
  }
  if (header.format == ImageFormat::kJpeg && !jpeg_has_end_marker(tail))
    return "the JPEG has no end-of-image marker: the file is truncated; upload the complete file";
  return "";
}

}  // namespace curio
