#include "core/render/palette.h"

#include <array>
#include <cstdio>

namespace curio {

Rgb label_colour(int k) {
  // Kelly's / Glasbey-style distinct colours, chosen to stay apart on white and black.
  static constexpr std::array<Rgb, 20> kBase = {{
      {230, 25, 75},  {60, 180, 75},  {255, 225, 25}, {0, 130, 200},  {245, 130, 48},
      {145, 30, 180}, {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {250, 190, 212},
      {0, 128, 128},  {220, 190, 255}, {170, 110, 40}, {255, 250, 200}, {128, 0, 0},
      {170, 255, 195}, {128, 128, 0}, {255, 215, 180}, {0, 0, 128},   {128, 128, 128},
  }};
  if (k < 0) return {0, 0, 0};
  const Rgb base = kBase[k % kBase.size()];
  const int round = k / static_cast<int>(kBase.size());
  if (round == 0) return base;
  // Later rounds: blend towards black or white alternately.
  const int target = (round % 2) ? 0 : 255;
  const double t = 0.35 + 0.1 * ((round - 1) / 2 % 4);
  const auto mix = [&](std::uint8_t c) { return static_cast<std::uint8_t>(c + (target - c) * t); };
  return {mix(base.r), mix(base.g), mix(base.b)};
}

int aligned_colour_index(int topic, const std::vector<int>& colour_of_topic) {
  if (topic < 0) return -1;
  if (static_cast<std::size_t>(topic) < colour_of_topic.size() && colour_of_topic[topic] >= 0)
    return colour_of_topic[topic];
  return static_cast<int>(colour_of_topic.size()) + topic;
}

std::string hex(Rgb c) {
  char out[8];
  std::snprintf(out, sizeof out, "#%02x%02x%02x", c.r, c.g, c.b);
  return out;
}

}  // namespace curio
