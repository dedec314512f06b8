// Reading just enough of a PNG, JPEG or TIFF header to know its format and
// size before decoding, so an oversized or malformed file is refused before
// any pixel buffer is allocated.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace curio {

enum class ImageFormat { kPng, kJpeg, kTiff };
std::string to_string(ImageFormat f);

struct ImageHeader {
  ImageFormat format = ImageFormat::kPng;
  std::uint32_t width = 0, height = 0;
};

// Returns the header, or nullopt with `problem` set to a human-readable reason
// (unknown format, header cut short, zero size, ...).
std::optional<ImageHeader> read_image_header(std::span<const unsigned char> bytes, std::string& problem);

// Whether a JPEG stream ends with its end-of-image marker (a truncated file does not).
bool jpeg_has_end_marker(std::span<const unsigned char> bytes);

}  // namespace curio
